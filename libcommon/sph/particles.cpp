#include "sph/particles.hpp"

#include <algorithm>

namespace solidus::sph {

void ParticleArrays::resize(std::size_t n) {
  for (auto* a : {&x, &y, &z, &vx, &vy, &vz, &rho, &vx_prev, &vy_prev, &vz_prev, &rho_prev, &mass,
                  &x_ref, &y_ref, &z_ref, &temperature, &enthalpy})
    a->resize(n, 0.0);
  motion.resize(n, -1);
  kind.resize(n, kind_fluid);
  id.resize(n, 0);
  node_id.resize(n, -1);
}

namespace {
template <class T>
void apply(std::vector<T>& a, const std::vector<std::uint32_t>& order, std::vector<T>& scratch) {
  scratch.resize(a.size());
  for (std::size_t k = 0; k < order.size(); ++k) scratch[k] = a[order[k]];
  a.swap(scratch);
}
}  // namespace

void ParticleArrays::permute(const std::vector<std::uint32_t>& order) {
  std::vector<double> sd;
  for (auto* a : {&x, &y, &z, &vx, &vy, &vz, &rho, &vx_prev, &vy_prev, &vz_prev, &rho_prev, &mass,
                  &x_ref, &y_ref, &z_ref, &temperature, &enthalpy})
    apply(*a, order, sd);
  std::vector<std::int32_t> s32;
  apply(motion, order, s32);
  std::vector<std::int8_t> s8;
  apply(kind, order, s8);
  std::vector<std::uint64_t> su;
  apply(id, order, su);
  std::vector<std::int64_t> s64;
  apply(node_id, order, s64);
}

std::size_t ParticleArrays::fluid_count() const {
  return std::size_t(std::count(kind.begin(), kind.end(), kind_fluid));
}

}  // namespace solidus::sph
