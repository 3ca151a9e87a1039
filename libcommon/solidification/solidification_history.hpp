#pragma once
// What a series of particle snapshots says about each particle's solidification: when it
// crossed the solidus, the temperature gradient G and cooling rate Tdot then, and the Niyama
// criterion Ny = G / sqrt(Tdot) (Niyama et al., AFS Int. Cast Met. J. 7 (1982) 52), the
// casting industry's porosity indicator. Physics of the particles alone (no grid, no OpenVDB):
// the pores stage reads it from the SPH series, and a stage that solidifies in time can keep
// it as it steps.
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "particles/particle_set.hpp"

namespace solidus::solidification {

// Unit of Ny in SI, and the factor to the (degC min)^(1/2) / cm that steel data quote.
inline constexpr const char* niyama_unit = "K^0.5 s^0.5 m^-1";
inline constexpr double niyama_si_to_celsius_minute_cm = 0.07745966692414834;  // sqrt(60) / 100

struct SolidusCrossings {
  // Per particle of the tracked set; NaN where it did not cross the solidus downwards between
  // two snapshots of the series (still liquid, or solid from the start).
  std::vector<double> time;          // s, linear in time between the two snapshots
  std::vector<double> gradient;      // K/m, |grad T| interpolated to the crossing
  std::vector<double> cooling_rate;  // K/s, (T_before - T_after) / (t_after - t_before)
  std::vector<double> niyama;        // G / sqrt(Tdot), niyama_unit
};

// Feeds the snapshots in time order; tracks the particles of `tracked` by id. The temperature
// gradient is the renormalised SPH gradient (Bonet & Lok 1999), exact for linear fields, over
// all particles of each snapshot.
class SolidusTracker {
 public:
  SolidusTracker(const particles::ParticleSet& tracked, double solidus);
  void add(double time, const particles::ParticleSet& snapshot);
  const SolidusCrossings& crossings() const { return out_; }

 private:
  double solidus_;
  std::unordered_map<std::uint64_t, std::size_t> slot_;  // particle id -> tracked index
  SolidusCrossings out_;
  bool have_previous_ = false;
  double previous_time_ = 0.0;
  particles::ParticleSet previous_;
};

// Gradient of the temperature at the particles `which` of `p` (renormalised SPH gradient).
std::vector<double> temperature_gradient_norm(const particles::ParticleSet& p,
                                              const std::vector<std::size_t>& which);

}  // namespace solidus::solidification
