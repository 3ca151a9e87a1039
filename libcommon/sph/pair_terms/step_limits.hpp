#pragma once
// Two observers of the pair loop: they take every pair the loop visits for a particle and never
// make a particle gather by themselves.
//  - ViscousSpeed: max_j |h v_ij . r_ij / (r^2 + eta^2)|, for the acoustic-viscous time-step
//    criterion (time_stepping.hpp); stores FlowRates::visc_max.
//  - NeighbourCount: the pairs within the support a particle gathered (the run's pair count).
#include "sph/pair_terms/block.hpp"

namespace solidus::sph {
namespace {

struct ViscousSpeed {
  static constexpr bool observer = true;
  std::vector<float>& out;
  const float h;

  struct Sums {
    VF vmax{};
  };
  struct Row {};
  bool gathers(std::size_t) const { return false; }
  bool allows_subset(std::size_t) const { return true; }
  Row row(std::size_t, const PairView&) const { return {}; }
  [[gnu::always_inline]] void add(const PairBlock& g, std::size_t, const Row&, Sums& s) const {
    const VF m = g.inside ? simd::abs(h * g.vr * g.inv_r2eta2) : VF{};
    s.vmax = m > s.vmax ? m : s.vmax;
  }
  void finish(std::size_t i, const Sums& s) const {
    float vmax = 0;
    for (int l = 0; l < lanes; ++l) vmax = s.vmax[l] > vmax ? s.vmax[l] : vmax;
    out[i] = vmax;
  }
};

struct NeighbourCount {
  static constexpr bool observer = true;
  std::vector<std::int32_t>& out;

  struct Sums {
    VI count{};
  };
  struct Row {};
  bool gathers(std::size_t) const { return false; }
  bool allows_subset(std::size_t) const { return true; }
  Row row(std::size_t, const PairView&) const { return {}; }
  [[gnu::always_inline]] void add(const PairBlock& g, std::size_t, const Row&, Sums& s) const {
    s.count -= g.inside;  // a true lane is -1
  }
  void finish(std::size_t i, const Sums& s) const {
    std::int32_t count = 0;
    for (int l = 0; l < lanes; ++l) count += s.count[l];
    out[i] = count;
  }
};

}  // namespace
}  // namespace solidus::sph
