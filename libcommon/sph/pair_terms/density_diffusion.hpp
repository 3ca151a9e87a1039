#pragma once
// Density diffusion of fluid particles from fluid neighbours (density_diffusion.hpp: Molteni &
// Colagrossi 2009, or Fourtakas et al. 2019 with the hydrostatic part removed). Adds to
// FlowRates::drho: listed after the continuity piece.
#include "sph/pair_terms/block.hpp"

namespace solidus::sph {
namespace {

template <DensityDiffusion Kind>
struct DensityDiffusionRate {
  const PairView& v;
  FlowRates& out;
  const DensityDiffusionTerm term;

  struct Sums {
    VF drho{};
  };
  struct Row {
    const float *m, *rho, *fluid;
    float rho_i;
  };
  bool gathers(std::size_t i) const { return v.fluid[i] != 0.0f; }
  bool allows_subset(std::size_t i) const { return !gathers(i); }
  Row row(std::size_t i, const PairView& src) const {
    return {src.mass.data(), src.rho.data(), src.fluid.data(), v.rho[i]};
  }
  [[gnu::always_inline]] void add(const PairBlock& g, std::size_t j, const Row& r, Sums& s) const {
    using simd::load;
    const VF rhoj = load<VF>(r.rho + j);
    VF drho_ji = rhoj - r.rho_i;
    if constexpr (Kind == DensityDiffusion::fourtakas) drho_ji -= term.hydrostatic_difference(g.dx, g.dy, g.dz);
    // Selected, not multiplied by f = 0: the power law can be NaN for a masked lane.
    const VF dd = load<VF>(r.fluid + j) * term.rate(drho_ji, load<VF>(r.m + j) / rhoj, g.f_r2);
    s.drho += g.inside ? dd : VF{};
  }
  void finish(std::size_t i, const Sums& s) const { out.drho[i] += lane_sum(s.drho); }
};

}  // namespace
}  // namespace solidus::sph
