#pragma once
// Heat conduction, seed Eq. 8 (Cleary & Monaghan 1999):
//   dH_i/dt = sum_j m_j / (rho_i rho_j) 4 k_i k_j / (k_i + k_j) (T_i - T_j)
//             (r_ij . grad_i W_ij) / (r^2 + eta^2),   eta^2 = 0.01 h^2,
// H the specific enthalpy [J/kg], k the conductivity [W/(m K)]. The harmonic mean of k keeps
// the flux continuous across a jump of conductivity, and each pair's term is antisymmetric
// (m_i dH_i + m_j dH_j = 0: energy is conserved pair by pair). Every particle with k > 0
// gathers from every neighbour (boundary particles exchange heat too), so a list holding this
// piece never lets a wall particle gather from the movers only. Stores HeatRates::dh_dt.
//
// The temperature column holds T minus an offset (PairView::temperature): only differences
// enter, and T ~ 1800 K itself would keep 1.2e-4 K in float.
#include "sph/pair_terms/block.hpp"

namespace solidus::sph {
namespace {

struct HeatConduction {
  const PairView& v;
  HeatRates& out;

  struct Sums {
    VF dh{};
  };
  struct Row {
    const float *m, *rho, *t, *k;
    float rho_i, t_i, four_k_i;
  };
  bool gathers(std::size_t i) const { return v.conductivity[i] > 0.0f; }
  bool allows_subset(std::size_t i) const { return !gathers(i); }
  Row row(std::size_t i, const PairView& src) const {
    return {src.mass.data(), src.rho.data(), src.temperature.data(), src.conductivity.data(),
            v.rho[i], v.temperature[i], 4.0f * v.conductivity[i]};
  }
  [[gnu::always_inline]] void add(const PairBlock& g, std::size_t j, const Row& r, Sums& s) const {
    using simd::load;
    const VF kj = load<VF>(r.k + j);
    // k_i > 0 (else i does not gather), so k_i + k_j > 0 on every lane, padding included.
    const VF k_ij = r.four_k_i * kj / (0.25f * r.four_k_i + kj);
    s.dh += load<VF>(r.m + j) / (r.rho_i * load<VF>(r.rho + j)) * k_ij * (r.t_i - load<VF>(r.t + j)) * g.f_r2;
  }
  void finish(std::size_t i, const Sums& s) const { out.dh_dt[i] = lane_sum(s.dh); }
};

}  // namespace
}  // namespace solidus::sph
