#include "sph/boundaries.hpp"

namespace solidus::sph {

void move_boundaries(ParticleArrays& p, const std::vector<PrescribedMotion>& motions, double t) {
  if (motions.empty()) return;
  const std::size_t n = p.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const int m = p.motion[i];
    if (m < 0) continue;
    const PrescribedMotion& mo = motions[std::size_t(m)];
    p.x[i] = p.x_ref[i] + mo.displacement(0, t);
    p.y[i] = p.y_ref[i] + mo.displacement(1, t);
    p.z[i] = p.z_ref[i] + mo.displacement(2, t);
    p.vx[i] = mo.speed(0, t);
    p.vy[i] = mo.speed(1, t);
    p.vz[i] = mo.speed(2, t);
  }
}

void clamp_boundary_density(ParticleArrays& p, double rho_ref) {
  const std::size_t n = p.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    if (p.kind[i] != kind_fluid && p.rho[i] < rho_ref) p.rho[i] = rho_ref;
}

}  // namespace solidus::sph
