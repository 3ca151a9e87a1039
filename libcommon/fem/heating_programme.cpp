#include "fem/heating_programme.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "core/error.hpp"
#include "core/units.hpp"

namespace solidus::fem {

HeatingProgramme HeatingProgramme::parse(const std::string& text, double start_temperature_K,
                                         const std::string& option) {
  HeatingProgramme p;
  double time = 0.0, temperature = start_temperature_K;
  std::stringstream all(text);
  std::string item;
  while (std::getline(all, item, ';')) {
    std::istringstream s(item);
    std::string word;
    if (!(s >> word)) continue;
    ProgrammeSegment seg;
    seg.start = time;
    seg.start_temperature = temperature;
    const auto bad = [&](const std::string& why) {
      return InputError(option + ": segment '" + item + "': " + why +
                        " (expected 'ramp RATE_C_per_s TARGET_C', 'hold SECONDS' or 'off SECONDS')");
    };
    if (word == "ramp") {
      double rate_c = 0.0, target_c = 0.0;
      if (!(s >> rate_c >> target_c)) throw bad("needs a rate and a target");
      seg.kind = ProgrammeSegment::Kind::ramp;
      seg.target = units::celsius_to_kelvin(target_c);
      const double span = seg.target - temperature;
      if (!(std::abs(rate_c) > 0.0)) throw bad("rate must be non-zero");
      if (span == 0.0) throw bad("target equals the starting temperature");
      seg.rate = std::copysign(std::abs(rate_c), span);
      seg.duration = span / seg.rate;
      temperature = seg.target;
    } else if (word == "hold" || word == "off") {
      if (!(s >> seg.duration) || !(seg.duration > 0.0)) throw bad("needs a positive duration");
      seg.kind = word == "hold" ? ProgrammeSegment::Kind::hold : ProgrammeSegment::Kind::off;
    } else {
      throw bad("unknown segment kind '" + word + "'");
    }
    std::string extra;
    if (s >> extra) throw bad("unexpected '" + extra + "'");
    time += seg.duration;
    p.segments_.push_back(seg);
  }
  if (p.segments_.empty()) throw InputError(option + ": the programme has no segments");
  return p;
}

double HeatingProgramme::end_time() const { return segments_.back().start + segments_.back().duration; }

std::size_t HeatingProgramme::segment_at(double t) const {
  for (std::size_t i = 0; i < segments_.size(); ++i)
    if (t < segments_[i].start + segments_[i].duration) return i;
  return segments_.size() - 1;
}

double HeatingProgramme::setpoint(double t) const {
  const auto& s = segments_[segment_at(t)];
  switch (s.kind) {
    case ProgrammeSegment::Kind::ramp: {
      const double tau = std::min(std::max(t - s.start, 0.0), s.duration);
      return s.start_temperature + s.rate * tau;
    }
    case ProgrammeSegment::Kind::hold: return s.start_temperature;
    case ProgrammeSegment::Kind::off: return std::numeric_limits<double>::quiet_NaN();
  }
  return 0.0;
}

bool HeatingProgramme::power_on(double t) const {
  return segments_[segment_at(t)].kind != ProgrammeSegment::Kind::off;
}

double HeatingProgramme::next_boundary(double t) const {
  for (const auto& s : segments_) {
    const double end = s.start + s.duration;
    if (end > t * (1 + 1e-12) + 1e-12) return end;
  }
  return end_time();
}

}  // namespace solidus::fem
