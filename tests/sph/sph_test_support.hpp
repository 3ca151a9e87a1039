#pragma once
// Shared scenes and readers for the SPH tests: small 2D problems that run in seconds.
#include <array>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "io/checkpoint.hpp"
#include "sph/sph_stage.hpp"

namespace solidus::sph::sphtest {

/// The options of a case file (cases/<case>/<name>.ini, as `solidus-sph --config` reads it), with
/// `out` as the output: a test then runs the scene users run, not a copy of it.
inline SphOptions case_options(const std::filesystem::path& ini, const std::filesystem::path& out) {
  SphOptions o;
  CLI::App app;
  app.set_config("--config");
  add_sph_options(app, o);
  const std::string config = ini.string(), output = out.string();
  const char* argv[] = {"solidus-sph", "--config", config.c_str(), "--output", output.c_str()};
  app.parse(5, argv);
  return o;
}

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

/// The hydrostatic tank of cases/hydrostatic-tank (2D): water 0.3 m deep in a tank 0.4 m wide,
/// dp = 0.01 m, c0 = 20 m/s (~10 sqrt(g H)), Fourtakas et al. (2019) density diffusion, which
/// damps the acoustic noise without diffusing the hydrostatic density gradient.
inline SphOptions hydrostatic_tank(double h_factor = 1.3) {
  SphOptions o;
  o.dimension = 2;
  o.dp = 0.01;
  o.h_factor = h_factor;
  o.fluid_blocks = {"0 0 0.4 0.3"};
  o.boundary_tanks = {"0 0 0.4 0.4"};
  o.rho_ref = 1000.0;
  o.sound_speed = 20.0;
  o.density_diffusion = "fourtakas";
  o.threads = 1;
  return o;
}

/// Water filling a closed tank (2D: L x H, size[2] unused; 3D: L x W x H) of dynamic boundary
/// particles: an open tank with a lid plate of as many layers as its walls (the kernel's reach,
/// ceil(2h / dp)), no gravity. setup_from() starts it hydrostatic, that is at rho_ref; a test
/// sets the densities of a uniform pressure itself.
inline SphOptions closed_tank(int dim, std::array<double, 3> size, double dp, double h_factor, double sound_speed) {
  auto s = [](double v) { return std::to_string(v); };
  const double L = size[0], W = size[1], H = dim == 2 ? size[1] : size[2];
  SphOptions o;
  o.dimension = dim;
  o.dp = dp;
  o.h_factor = h_factor;
  o.rho_ref = 1000.0;
  o.sound_speed = sound_speed;
  o.alpha = 0.1;
  o.threads = 1;
  o.wall_layers = int(std::ceil(2.0 * h_factor - 1e-9));  // the tank's default: the kernel's reach
  const double lid = o.wall_layers * dp;
  if (dim == 2) {
    o.fluid_blocks = {"0 0 " + s(L) + " " + s(H)};
    o.boundary_tanks = o.fluid_blocks;
    o.boundary_plates = {s(-lid) + " " + s(H) + " " + s(L + lid) + " " + s(H + lid)};
    o.gravity = "0 0";
  } else {
    o.fluid_blocks = {"0 0 0 " + s(L) + " " + s(W) + " " + s(H)};
    o.boundary_tanks = o.fluid_blocks;
    o.boundary_plates = {s(-lid) + " " + s(-lid) + " " + s(H) + " " + s(L + lid) + " " + s(W + lid) + " " + s(H + lid)};
    o.gravity = "0 0 0";
  }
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
