#include "core/progress.hpp"

#include <iostream>

namespace solidus {

Progress::Progress(bool quiet, double interval_s) : quiet_(quiet), interval_s_(interval_s) {}

bool Progress::due() const {
  if (quiet_) return false;
  if (!printed_) return true;
  const std::chrono::duration<double> since = std::chrono::steady_clock::now() - last_;
  return since.count() >= interval_s_;
}

void Progress::report(const std::string& line, bool force) {
  if (quiet_ || !(force || due())) return;
  if (!prefix_.empty()) std::cerr << prefix_ << ": ";
  std::cerr << line << '\n' << std::flush;
  printed_ = true;
  last_ = std::chrono::steady_clock::now();
}

}  // namespace solidus
