#pragma once
// Continuity (seed Eq. 4): drho_i/dt = sum_j m_j v_ij . grad_i W_ij, for every particle (dynamic
// boundary particles, Crespo et al. 2007, solve it too). Stores FlowRates::drho; density
// diffusion, listed after it, adds to it.
#include "sph/pair_terms/block.hpp"

namespace solidus::sph {
namespace {

struct Continuity {
  // Where the flow's mark leaves i out, v_ij = 0 with every neighbour: its terms are exactly 0.
  static constexpr bool zero_unless_gathering = true;
  const PairView& v;
  FlowRates& out;

  struct Sums {
    VF drho{};
  };
  struct Row {
    const float* m;
  };
  // Every particle the flow's mark leaves gathering (PairView::gathers: the others' terms are
  // exactly zero); a wall particle at rest has nonzero terms only with particles that move.
  bool gathers(std::size_t i) const { return v.gathers[i] != 0; }
  bool allows_subset(std::size_t i) const { return !v.moves(i); }
  Row row(std::size_t, const PairView& src) const { return {src.mass.data()}; }
  [[gnu::always_inline]] void add(const PairBlock& g, std::size_t j, const Row& r, Sums& s) const {
    s.drho += simd::load<VF>(r.m + j) * g.f * g.vr;
  }
  void finish(std::size_t i, const Sums& s) const { out.drho[i] = lane_sum(s.drho); }
};

}  // namespace
}  // namespace solidus::sph
