#pragma once
// Heat conduction, seed Eq. 8 (Cleary & Monaghan 1999):
//   dH_i/dt = sum_j m_j / (rho_i rho_j) 4 k_i k_j / (k_i + k_j) (T_i - T_j)
//             (r_ij . grad_i W_ij) / (r^2 + eta^2),   eta^2 = 0.01 h^2,
// H the specific enthalpy [J/kg], k the conductivity [W/(m K)]. The harmonic mean of k keeps
// the flux continuous across a jump of conductivity, and each pair's term is antisymmetric
// (m_i dH_i + m_j dH_j = 0: energy is conserved pair by pair). Every particle with k > 0
// gathers from every neighbour (boundary particles exchange heat too), so a list holding this
// piece lets no wall particle gather from the movers only; unless `at_rest_from_movers`: then
// the particles at rest (walls, rigid solids) take only their pairs with the movers, as the flow
// terms do, and the solver conducts between them apart (HeatSettings::wall_conduction_interval).
// Stores HeatRates::dh_dt.
//
// The temperature column holds T minus an offset (PairView::temperature): only differences
// enter, and T ~ 1800 K itself would keep 1.2e-4 K in float.
#include "sph/pair_terms/block.hpp"

namespace solidus::sph {
namespace {

struct HeatConduction {
  const PairView& v;
  HeatRates& out;
  bool at_rest_from_movers = false;

  struct Sums {
    VF dh{};
  };
  struct Row {
    const float *m, *rho, *t, *k;
    float t_i, k_i, four_k_over_rho_i;
  };
  // At rest from the movers: only where the flow's mark finds a mover within reach (PairView::gathers).
  bool gathers(std::size_t i) const { return v.conductivity[i] > 0.0f && (!at_rest_from_movers || v.gathers[i]); }
  bool allows_subset(std::size_t i) const { return at_rest_from_movers ? !v.moves(i) : !gathers(i); }
  Row row(std::size_t i, const PairView& src) const {
    return {src.mass.data(),   src.rho.data(),      src.temperature.data(), src.conductivity.data(),
            v.temperature[i], v.conductivity[i], 4.0f * v.conductivity[i] / v.rho[i]};
  }
  // m_j k_j (T_i - T_j) F r^2 / (rho_j (k_i + k_j) (r^2 + eta^2)) times 4 k_i / rho_i: one
  // division per pair, not three. k_i > 0 (else i does not gather), so the denominator is
  // positive on every lane, padding included.
  [[gnu::always_inline]] void add(const PairBlock& g, std::size_t j, const Row& r, Sums& s) const {
    using simd::load;
    const VF kj = load<VF>(r.k + j);
    const VF num = load<VF>(r.m + j) * kj * (r.t_i - load<VF>(r.t + j)) * (g.f * g.r2);
    const VF den = load<VF>(r.rho + j) * (r.k_i + kj) * g.r2eta2;
    s.dh += r.four_k_over_rho_i * (num / den);
  }
  void finish(std::size_t i, const Sums& s) const { out.dh_dt[i] = lane_sum(s.dh); }
};

}  // namespace
}  // namespace solidus::sph
