#include "sph/particles.hpp"

#include <algorithm>
#include <type_traits>

namespace solidus::sph {

void ParticleArrays::resize(std::size_t n) {
  const std::size_t old = size();
  for_each_field(*this, [n](const FieldInfo&, auto& a) { a.resize(n); });
  for (std::size_t i = old; i < n; ++i) {
    motion[i] = -1;
    node_id[i] = -1;
    kind[i] = Kind::fluid;
  }
}

void ParticleArrays::push_back(double px, double py, double pz, double m, double density, Kind k) {
  const std::size_t i = size();
  resize(i + 1);
  x[i] = x_ref[i] = px;
  y[i] = y_ref[i] = py;
  z[i] = z_ref[i] = pz;
  rho[i] = rho_prev[i] = density;
  mass[i] = m;
  kind[i] = k;
  id[i] = i;
}

void ParticleArrays::permute(const std::vector<std::uint32_t>& order) {
  for_each_field(*this, [&order](const FieldInfo&, auto& a) {
    std::remove_reference_t<decltype(a)> scratch(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) scratch[k] = a[order[k]];
    a.swap(scratch);
  });
}

void ParticleArrays::start_history() {
  vx_prev = vx;
  vy_prev = vy;
  vz_prev = vz;
  rho_prev = rho;
  x_ref = x;
  y_ref = y;
  z_ref = z;
}

std::size_t ParticleArrays::fluid_count() const {
  return std::size_t(std::count(kind.begin(), kind.end(), Kind::fluid));
}

}  // namespace solidus::sph
