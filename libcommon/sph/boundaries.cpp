#include "sph/boundaries.hpp"

#include <algorithm>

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

void clamp_boundary_density(ParticleArrays& p) {
  const std::size_t n = p.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    if (p.kind[i] != Kind::fluid && p.rho[i] < p.rho_ref[i]) p.rho[i] = p.rho_ref[i];
}

}  // namespace solidus::sph

namespace solidus::sph {

void give_walls_the_fluid_lattice_volume(ParticleArrays& p) {
  std::vector<double> volumes;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::fluid) volumes.push_back(p.mass[i] / p.rho[i]);
  if (volumes.empty()) return;
  std::nth_element(volumes.begin(), volumes.begin() + std::ptrdiff_t(volumes.size() / 2), volumes.end());
  const double volume = volumes[volumes.size() / 2];
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] != Kind::fluid) p.mass[i] = p.rho[i] * volume;
}

}  // namespace solidus::sph
