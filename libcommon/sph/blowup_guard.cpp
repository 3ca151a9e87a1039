#include "sph/blowup_guard.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

namespace solidus::sph {

namespace {
std::string fmt(const char* f, double a) {
  char b[64];
  std::snprintf(b, sizeof b, f, a);
  return b;
}
}  // namespace

std::string describe_particle(const ParticleArrays& p, std::size_t i, std::int64_t step, double time) {
  char b[256];
  std::snprintf(b, sizeof b, "particle id %llu (%s) at (%.6g, %.6g, %.6g) m, step %lld, t = %.6g s",
                static_cast<unsigned long long>(p.id[i]), p.kind[i] == Kind::fluid ? "fluid" : p.kind[i] == Kind::boundary ? "boundary" : "fe_coupled",
                p.x[i], p.y[i], p.z[i], static_cast<long long>(step), time);
  return b;
}
namespace {
std::string where(const ParticleArrays& p, std::size_t i, std::int64_t step, double time) {
  return describe_particle(p, i, step, time);
}
}  // namespace

std::optional<BlowUp> check_state(const ParticleArrays& p, const GuardSettings& g, std::int64_t step,
                                  double time) {
  const std::size_t n = p.size();
  // Find the first offender of each kind in parallel (min index: order-independent).
  std::size_t bad_finite = n, bad_density = n, bad_domain = n, bad_temperature = n;
  const bool heat = g.temperature_lo <= g.temperature_hi;
  // The band is each particle's own: solidification gives the solid a reference density of its own.
  const double lo_factor = 1.0 - g.max_density_deviation, hi_factor = 1.0 + g.max_density_deviation;
#pragma omp parallel for schedule(static) reduction(min : bad_finite, bad_density, bad_domain, bad_temperature)
  for (std::size_t i = 0; i < n; ++i) {
    const bool finite = std::isfinite(p.x[i]) && std::isfinite(p.y[i]) && std::isfinite(p.z[i]) &&
                        std::isfinite(p.vx[i]) && std::isfinite(p.vy[i]) &&
                        std::isfinite(p.vz[i]) && std::isfinite(p.rho[i]);
    if (!finite) {
      bad_finite = std::min(bad_finite, i);
      continue;
    }
    if (p.rho[i] < p.rho_ref[i] * lo_factor || p.rho[i] > p.rho_ref[i] * hi_factor) bad_density = std::min(bad_density, i);
    if (!g.domain.contains(p.x[i], p.y[i], p.z[i], g.dim)) bad_domain = std::min(bad_domain, i);
    // Written so that a NaN temperature fails it too.
    if (heat && !(p.temperature[i] >= g.temperature_lo && p.temperature[i] <= g.temperature_hi))
      bad_temperature = std::min(bad_temperature, i);
  }
  if (bad_finite < n)
    return BlowUp{"non-finite state", "blow-up: non-finite position, velocity or density: " +
                                          where(p, bad_finite, step, time)};
  if (bad_density < n)
    return BlowUp{"density runaway",
                  "blow-up: density runaway: " + where(p, bad_density, step, time) + " has density " +
                      fmt("%.6g", p.rho[bad_density]) + " kg/m^3, outside [" +
                      fmt("%.6g", p.rho_ref[bad_density] * lo_factor) + ", " +
                      fmt("%.6g", p.rho_ref[bad_density] * hi_factor) + "] (--max-density-deviation " +
                      fmt("%g", g.max_density_deviation) + ")"};
  if (bad_domain < n)
    return BlowUp{"particle left the domain",
                  "blow-up: particle left the domain box: " + where(p, bad_domain, step, time) +
                      " is outside [" + fmt("%g", g.domain.lo[0]) + ", " + fmt("%g", g.domain.hi[0]) +
                      "] x [" + fmt("%g", g.domain.lo[1]) + ", " + fmt("%g", g.domain.hi[1]) + "]" +
                      (g.dim == 3 ? " x [" + fmt("%g", g.domain.lo[2]) + ", " + fmt("%g", g.domain.hi[2]) + "]"
                                  : std::string()) +
                      " m (--domain)"};
  if (bad_temperature < n)
    return BlowUp{"temperature runaway",
                  "blow-up: temperature runaway: " + where(p, bad_temperature, step, time) + " has temperature " +
                      fmt("%.6g", p.temperature[bad_temperature]) + " K, outside [" + fmt("%.6g", g.temperature_lo) +
                      ", " + fmt("%.6g", g.temperature_hi) +
                      "] K, the initial range widened by 1 % and 1 K (conduction cannot leave it: is "
                      "--thermal-dt-factor too large?)"};
  return std::nullopt;
}

std::optional<BlowUp> check_dt(double dt, const GuardSettings& g, const ParticleArrays& p,
                               std::size_t particle, std::int64_t step, double time,
                               const std::string& binding) {
  if (dt >= g.dt_floor && std::isfinite(dt)) return std::nullopt;
  char b[160];
  std::snprintf(b, sizeof b, "blow-up: time step collapse: dt = %.6g s (%s criterion) below the floor %.6g s (--dt-floor), set by ",
                dt, binding.c_str(), g.dt_floor);
  return BlowUp{"time step collapse", b + describe_particle(p, particle, step, time)};
}

}  // namespace solidus::sph
