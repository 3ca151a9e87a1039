#include "sph/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <limits>

#include "core/error.hpp"

namespace solidus::sph {

int up_axis(const std::array<double, 3>& g, int dim) {
  int a = 0;
  for (int k = 1; k < dim; ++k)
    if (std::fabs(g[k]) > std::fabs(g[a])) a = k;
  if (g[a] == 0.0) return dim - 1;
  return a;
}

namespace {

// More particles than this would not fit in the machine's memory (about 250 B each with the
// solver's arrays): refused before anything is allocated.
constexpr double max_particles = 5e7;

// The volume two boxes share (0 when they only touch).
double shared_volume(const Box& a, const Box& b, int dim) {
  double v = 1.0;
  for (int k = 0; k < dim; ++k) v *= std::max(0.0, std::min(a.hi[k], b.hi[k]) - std::max(a.lo[k], b.lo[k]));
  return v;
}

std::array<long, 3> lattice_count(const Box& b, double dp, int dim, const char* what) {
  std::array<long, 3> n{1, 1, 1};
  for (int a = 0; a < dim; ++a) {
    const double len = b.hi[a] - b.lo[a];
    n[a] = std::lround(len / dp);
    if (!(len > 0.0) || n[a] < 1)
      throw InputError(std::string(what) + ": box extent along axis " + std::to_string(a) +
                       " must be at least --dp (expected lo < hi)");
  }
  return n;
}

// Scene particles are of the scene's one fluid: its reference density, and the temperature
// the scene gives their body (the material's viscosity is set by the stage).
void add(ParticleArrays& p, double x, double y, double z, double m, double rho, Kind kind, std::int32_t motion,
         double temperature, double rho_ref) {
  p.push_back(x, y, z, m, rho, kind);
  const std::size_t i = p.size() - 1;
  p.motion[i] = motion;
  p.temperature[i] = temperature;
  p.rho_ref[i] = rho_ref;
}

}  // namespace

ParticleArrays build_scene(const SceneSpec& spec, double h, const TaitEos& eos,
                           const std::array<double, 3>& gravity, std::vector<PrescribedMotion>& motions) {
  const int dim = spec.dim;
  const double dp = spec.dp;
  const double volume = dim == 2 ? dp * dp : dp * dp * dp;
  const double mass = eos.rho_ref * volume;
  const int up = up_axis(gravity, dim);
  const double g = std::fabs(gravity[up]);
  const int layers = spec.wall_layers > 0 ? spec.wall_layers : int(std::ceil(2.0 * h / dp - 1e-9));
  ParticleArrays p;
  if (spec.fluid_blocks.empty()) throw InputError("--fluid-block: at least one fluid block is needed");
  // The scene is built against gravity: its tanks open upwards, hydrostatic depth counts down.
  if (gravity[up] > 0.0)
    throw InputError("--gravity: a scene needs gravity along -x, -y" + std::string(dim == 3 ? " or -z" : "") +
                     " (its largest component negative)");

  // Bodies that overlap would put particles on top of one another. A tank's walls fill the
  // box `layers` lattice layers around its inner box, less the inner box, open at the top.
  struct Body {
    Box box;
    std::string name;
  };
  std::vector<Body> solids;  // fluid blocks and plates
  for (std::size_t q = 0; q < spec.fluid_blocks.size(); ++q) {
    Box b = spec.fluid_blocks[q];
    b.lo[up] += spec.drop_height;
    b.hi[up] += spec.drop_height;
    solids.push_back({b, "--fluid-block " + std::to_string(q)});
  }
  for (std::size_t q = 0; q < spec.boundary_plates.size(); ++q)
    solids.push_back({spec.boundary_plates[q], "--boundary-plate " + std::to_string(q)});
  const double tolerance = 1e-6 * std::pow(dp, dim);
  for (std::size_t a = 0; a < solids.size(); ++a)
    for (std::size_t b = a + 1; b < solids.size(); ++b)
      if (shared_volume(solids[a].box, solids[b].box, dim) > tolerance)
        throw InputError(solids[b].name + " overlaps " + solids[a].name + " (their particles would coincide)");
  double count = 0.0;
  for (const Body& s : solids) {
    double n = 1.0;
    for (int k = 0; k < dim; ++k) n *= std::max(1.0, std::round((s.box.hi[k] - s.box.lo[k]) / dp));
    count += n;
  }
  std::vector<Box> tank_outer;  // each tank's walls fill its outer box less its inner one
  for (std::size_t t = 0; t < spec.boundary_tanks.size(); ++t) {
    Box outer = spec.boundary_tanks[t];
    for (int k = 0; k < dim; ++k) {
      outer.lo[k] -= layers * dp;
      if (k != up) outer.hi[k] += layers * dp;
    }
    // The walls of two tanks share (outer_a \ inner_a) ∩ (outer_b \ inner_b); each inner box
    // lies in its outer one, so inclusion-exclusion gives that volume from four boxes.
    for (std::size_t u = 0; u < t; ++u) {
      const Box& inner_t = spec.boundary_tanks[t];
      const Box& inner_u = spec.boundary_tanks[u];
      const double walls_shared = shared_volume(outer, tank_outer[u], dim) - shared_volume(inner_t, tank_outer[u], dim) -
                                  shared_volume(outer, inner_u, dim) + shared_volume(inner_t, inner_u, dim);
      if (walls_shared > tolerance)
        throw InputError("--boundary-tank " + std::to_string(t) + ": its walls overlap those of --boundary-tank " +
                         std::to_string(u) + " (their particles would coincide)");
    }
    tank_outer.push_back(outer);
    double n = 1.0;
    for (int k = 0; k < dim; ++k) n *= std::round((outer.hi[k] - outer.lo[k]) / dp);
    count += n;
    for (const Body& s : solids)
      if (shared_volume(s.box, outer, dim) - shared_volume(s.box, spec.boundary_tanks[t], dim) > tolerance)
        throw InputError(s.name + " overlaps the walls of --boundary-tank " + std::to_string(t) +
                         " (its inner box is what the fluid may fill)");
  }
  if (count > max_particles) {
    char b[160];
    std::snprintf(b, sizeof b, "--dp %g: the scene would have %.3g particles, more than the %.0e that fit in memory",
                  dp, count, max_particles);
    throw InputError(b);
  }

  if (!spec.block_temperatures.empty() && spec.block_temperatures.size() != spec.fluid_blocks.size())
    throw InputError("--block-temperature-C: " + std::to_string(spec.block_temperatures.size()) + " given for " +
                     std::to_string(spec.fluid_blocks.size()) + " --fluid-block (one each, in their order)");
  const double wall_temperature = spec.wall_temperature.value_or(spec.temperature);
  for (std::size_t q = 0; q < spec.fluid_blocks.size(); ++q) {
    const Box& b = spec.fluid_blocks[q];
    const double temperature = spec.block_temperatures.empty() ? spec.temperature : spec.block_temperatures[q];
    const auto n = lattice_count(b, dp, dim, "--fluid-block");
    const double top = b.lo[up] + double(n[up]) * dp;
    for (long k = 0; k < n[2]; ++k)
      for (long j = 0; j < n[1]; ++j)
        for (long i = 0; i < n[0]; ++i) {
          std::array<double, 3> r{b.lo[0] + (double(i) + 0.5) * dp, b.lo[1] + (double(j) + 0.5) * dp,
                                  dim == 3 ? b.lo[2] + (double(k) + 0.5) * dp : 0.0};
          // Hydrostatic start: p = rho_ref g depth below the block's top, rho from Tait.
          const double rho = spec.hydrostatic ? eos.density(eos.rho_ref * g * (top - r[up])) : eos.rho_ref;
          r[up] += spec.drop_height;
          add(p, r[0], r[1], r[2], mass, rho, Kind::fluid, -1, temperature, eos.rho_ref);
          const std::size_t last = p.size() - 1;
          p.vx[last] = p.vx_prev[last] = spec.velocity[0];
          p.vy[last] = p.vy_prev[last] = spec.velocity[1];
          p.vz[last] = p.vz_prev[last] = dim == 3 ? spec.velocity[2] : 0.0;
        }
  }

  // Hydrostatic walls: a tank particle beside or under a fluid block starts at the pressure of
  // the fluid column above it, so the fluid does not first fall into walls at p = 0 and then
  // bounce on them for seconds (an undamped vertical mode of the whole column).
  auto wall_density = [&](double x, double y, double z) {
    if (!spec.hydrostatic) return eos.rho_ref;
    const double r[3] = {x, y, z};
    double top = -std::numeric_limits<double>::infinity();
    for (const Box& b : spec.fluid_blocks) {
      bool beside = true;
      for (int a = 0; a < dim; ++a)
        if (a != up && (r[a] < b.lo[a] - (layers + 0.5) * dp || r[a] > b.hi[a] + (layers + 0.5) * dp)) beside = false;
      if (beside) top = std::max(top, b.lo[up] + std::round((b.hi[up] - b.lo[up]) / dp) * dp);
    }
    return r[up] < top ? eos.density(eos.rho_ref * g * (top - r[up])) : eos.rho_ref;
  };
  for (const Box& b : spec.boundary_tanks) {
    const auto n = lattice_count(b, dp, dim, "--boundary-tank");
    std::array<long, 3> lo{-layers, -layers, dim == 3 ? -layers : 0};
    std::array<long, 3> hi{n[0] + layers, n[1] + layers, dim == 3 ? n[2] + layers : 1};
    hi[up] = n[up];  // open top
    for (long k = lo[2]; k < hi[2]; ++k)
      for (long j = lo[1]; j < hi[1]; ++j)
        for (long i = lo[0]; i < hi[0]; ++i) {
          const bool inside = i >= 0 && i < n[0] && j >= 0 && j < n[1] && (dim == 2 || (k >= 0 && k < n[2]));
          if (inside) continue;
          const double x = b.lo[0] + (double(i) + 0.5) * dp, y = b.lo[1] + (double(j) + 0.5) * dp,
                       z = dim == 3 ? b.lo[2] + (double(k) + 0.5) * dp : 0.0;
          add(p, x, y, z, mass, wall_density(x, y, z), Kind::boundary, -1, wall_temperature, eos.rho_ref);
        }
  }

  motions.clear();
  std::vector<int> plate_motion(spec.boundary_plates.size(), -1);
  for (const PlateMotion& pm : spec.plate_motions) {
    if (pm.plate < 0 || std::size_t(pm.plate) >= spec.boundary_plates.size())
      throw InputError("--plate-motion: plate index " + std::to_string(pm.plate) + " does not name a --boundary-plate (0.." +
                       std::to_string(int(spec.boundary_plates.size()) - 1) + ")");
    plate_motion[std::size_t(pm.plate)] = int(motions.size());
    motions.push_back(pm.motion);
  }
  for (std::size_t q = 0; q < spec.boundary_plates.size(); ++q) {
    const Box& b = spec.boundary_plates[q];
    const auto n = lattice_count(b, dp, dim, "--boundary-plate");
    for (long k = 0; k < n[2]; ++k)
      for (long j = 0; j < n[1]; ++j)
        for (long i = 0; i < n[0]; ++i)
          add(p, b.lo[0] + (double(i) + 0.5) * dp, b.lo[1] + (double(j) + 0.5) * dp,
              dim == 3 ? b.lo[2] + (double(k) + 0.5) * dp : 0.0, mass, eos.rho_ref, Kind::boundary,
              plate_motion[q], wall_temperature, eos.rho_ref);
  }
  move_boundaries(p, motions, 0.0);
  return p;
}

double lattice_spacing(const ParticleArrays& p, int dim) {
  std::vector<double> volumes;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::fluid) volumes.push_back(p.mass[i] / p.rho[i]);
  std::nth_element(volumes.begin(), volumes.begin() + std::ptrdiff_t(volumes.size() / 2), volumes.end());
  const double v = volumes[volumes.size() / 2];
  return dim == 3 ? std::cbrt(v) : dim == 2 ? std::sqrt(v) : v;  // correctly rounded, where pow(v, 1/3) is not
}

Box bounding_box(const ParticleArrays& p, int dim, double margin) {
  Box b;
  for (int a = 0; a < 3; ++a) {
    b.lo[a] = std::numeric_limits<double>::infinity();
    b.hi[a] = -std::numeric_limits<double>::infinity();
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r[3] = {p.x[i], p.y[i], p.z[i]};
    for (int a = 0; a < 3; ++a) {
      b.lo[a] = std::min(b.lo[a], r[a]);
      b.hi[a] = std::max(b.hi[a], r[a]);
    }
  }
  for (int a = 0; a < 3; ++a) {
    if (a == 2 && dim == 2) {
      b.lo[a] = b.hi[a] = 0.0;
      continue;
    }
    b.lo[a] -= margin;
    b.hi[a] += margin;
  }
  return b;
}

}  // namespace solidus::sph
