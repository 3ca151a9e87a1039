#pragma once
// Momentum (seed Eq. 5, with the densities the seed's typesetting lost) with Monaghan's (1992)
// artificial viscosity Pi_ij (viscosity.hpp):
//   dv_i/dt = -sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) grad_i W_ij   (gravity added later),
// for fluid particles only: dynamic boundary particles (Crespo et al. 2007) solve continuity and
// the equation of state, not momentum. Between fluid and boundary particles Pi_ij is scaled by
// the wall factor; `ScaledWalls` false is the factor 1, which then costs neither a load nor a
// multiply. Stores FlowRates::ax, ay, az; the laminar viscosity, listed after it, adds to them.
#include "sph/pair_terms/block.hpp"

namespace solidus::sph {
namespace {

template <bool ScaledWalls>
struct PressureWithArtificialViscosity {
  const PairView& v;
  FlowRates& out;
  const ArtificialViscosity artificial;
  const float h;

  struct Sums {
    VF ax{}, ay{}, az{};
  };
  struct Row {
    const float *m, *rho, *p_over_rho2, *c, *fluid;
    float rho_i, p_over_rho2_i, c_i;
  };
  bool gathers(std::size_t i) const { return v.fluid[i] != 0.0f; }
  bool allows_subset(std::size_t i) const { return !gathers(i); }
  Row row(std::size_t i, const PairView& src) const {
    return {src.mass.data(), src.rho.data(), src.p_over_rho2.data(), src.sound_speed.data(), src.fluid.data(),
            v.rho[i], v.p_over_rho2[i], v.sound_speed[i]};
  }
  [[gnu::always_inline]] void add(const PairBlock& g, std::size_t j, const Row& r, Sums& s) const {
    using simd::load;
    const VF rhoj = load<VF>(r.rho + j);
    const VF mu = ArtificialViscosity::mu(g.vr, h * g.inv_r2eta2);
    VF pi_ij = artificial.pi(mu, 0.5f * (r.c_i + load<VF>(r.c + j)), 0.5f * (r.rho_i + rhoj));
    if constexpr (ScaledWalls) {
      const VF fluid_j = load<VF>(r.fluid + j);
      pi_ij *= fluid_j + (1.0f - fluid_j) * artificial.wall_factor;
    }
    const VF fp = -load<VF>(r.m + j) * (r.p_over_rho2_i + load<VF>(r.p_over_rho2 + j) + pi_ij) * g.f;
    s.ax += fp * g.dx;
    s.ay += fp * g.dy;
    s.az += fp * g.dz;
  }
  void finish(std::size_t i, const Sums& s) const {
    out.ax[i] = lane_sum(s.ax);
    out.ay[i] = lane_sum(s.ay);
    out.az[i] = lane_sum(s.az);
  }
};

}  // namespace
}  // namespace solidus::sph
