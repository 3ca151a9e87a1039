#pragma once
// Shared scenes and readers for the SPH tests: small 2D problems that run in seconds.
#include <filesystem>
#include <string>
#include <vector>

#include "io/checkpoint.hpp"
#include "sph/sph_stage.hpp"

namespace solidus::sph::sphtest {

inline cli::ToolContext quiet_context() {
  cli::ToolContext c;
  c.tool = "solidus-sph";
  c.config = "test";
  c.quiet = true;
  return c;
}

/// 2D dam break: column a x 2a against the left wall of a tank 5a long (a = 0.1 m).
inline SphOptions dam_break_2d(double dp, const std::filesystem::path& out) {
  SphOptions o;
  o.dimension = 2;
  o.dp = dp;
  o.h_factor = 1.3;
  o.fluid_blocks = {"0 0 0.1 0.2"};
  o.boundary_tanks = {"0 0 0.5 0.3"};
  o.rho_ref = 1000.0;
  o.sound_speed = 20.0;
  o.alpha = 0.1;
  o.output = out;
  o.threads = 1;
  return o;
}

/// The largest x of the fluid particles in each snapshot: (time, front).
inline std::vector<std::pair<double, double>> surge_front(const std::filesystem::path& file,
                                                          const std::string& species = "fluid") {
  io::CheckpointReader r(file, {io::Stage::sph});
  std::vector<std::pair<double, double>> out;
  for (const auto& s : r.steps()) {
    const auto p = r.read_particles(s.step, species);
    double front = -1e300;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.kind[i] == 0) front = std::max(front, p.x[i]);
    out.emplace_back(s.time, front);
  }
  return out;
}

/// Linear interpolation in a (t, value) table sorted by t.
inline double interpolate(const std::vector<std::pair<double, double>>& table, double t) {
  for (std::size_t i = 1; i < table.size(); ++i)
    if (table[i].first >= t) {
      const auto& [t0, v0] = table[i - 1];
      const auto& [t1, v1] = table[i];
      return v0 + (v1 - v0) * (t - t0) / (t1 - t0);
    }
  return table.back().second;
}

}  // namespace solidus::sph::sphtest
