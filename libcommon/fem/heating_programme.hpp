#pragma once
// A thermal programme for the control thermocouple, as a Gleeble runs it: segments executed in
// order from the starting temperature,
//   ramp RATE TARGET   heat (or cool) at RATE °C/s to TARGET °C
//   hold SECONDS       keep the temperature
//   off SECONDS        power off: free cooling (no setpoint)
// written as text, segments separated by ';', e.g. "ramp 20 1350; ramp 1 1430; hold 30".
// Internally SI: K and s.
#include <string>
#include <vector>

namespace solidus::fem {

struct ProgrammeSegment {
  enum class Kind { ramp, hold, off } kind = Kind::ramp;
  double rate = 0.0;      // K/s (ramp, signed from start to target)
  double target = 0.0;    // K (ramp)
  double start = 0.0;     // s, programme time where the segment begins
  double duration = 0.0;  // s
  double start_temperature = 0.0;  // K, setpoint at the start
};

class HeatingProgramme {
 public:
  // InputError naming `option` on bad syntax, zero rate or non-positive duration.
  static HeatingProgramme parse(const std::string& text, double start_temperature_K,
                                const std::string& option = "--programme");

  double end_time() const;
  const std::vector<ProgrammeSegment>& segments() const { return segments_; }
  // Index of the segment active at time t (the last one beyond the end).
  std::size_t segment_at(double t) const;
  // Setpoint at time t, K; NaN during an "off" segment.
  double setpoint(double t) const;
  bool power_on(double t) const;
  // The next segment boundary strictly after t (end_time() at most), for landing steps on it.
  double next_boundary(double t) const;

 private:
  std::vector<ProgrammeSegment> segments_;
};

}  // namespace solidus::fem
