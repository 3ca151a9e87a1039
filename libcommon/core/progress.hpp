#pragma once
// Progress lines on stderr during long work, at most one per `interval_s` of wall time,
// silenced by --quiet. Each tool formats its own line (simulated time, step, residual...).
#include <chrono>
#include <string>

namespace solidus {

class Progress {
 public:
  explicit Progress(bool quiet, double interval_s = 1.0);
  // True when a line is due (first call, or `interval_s` since the last line).
  bool due() const;
  // Prints `line` (prefixed by the tool name set with set_prefix) if due() or `force`.
  void report(const std::string& line, bool force = false);
  void set_prefix(std::string prefix) { prefix_ = std::move(prefix); }
  bool quiet() const { return quiet_; }

 private:
  bool quiet_;
  double interval_s_;
  bool printed_ = false;
  std::chrono::steady_clock::time_point last_;
  std::string prefix_;
};

}  // namespace solidus
