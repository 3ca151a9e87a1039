#pragma once
/// @brief Detects a blown-up SPH run so it stops itself with a diagnosis instead of writing
/// garbage: a non-finite position, velocity or density; a density outside a band around the
/// reference (weakly compressible flow keeps |rho/rho_ref - 1| near 1 %, so a large excursion
/// means the time step or the sound speed is wrong); a particle leaving the domain box; the
/// time step collapsing below a floor; with heat, a temperature leaving the band of the initial
/// temperatures (conduction alone keeps every temperature within them: the maximum principle,
/// which an explicit enthalpy step past its stability limit breaks first).
#include <cstdint>
#include <optional>
#include <string>

#include "sph/particles.hpp"

namespace solidus::sph {

struct GuardSettings {
  double max_density_deviation = 0.3;  // |rho/rho_ref - 1| allowed
  double dt_floor = 1e-9;              // s
  Box domain;
  int dim = 3;
  // Heat on: [lo, hi] K, the initial temperatures' range widened by 1 % of it and 1 K (rounding,
  // and the enthalpy method's latent step); lo > hi: not checked.
  double temperature_lo = 1.0, temperature_hi = 0.0;
};

struct BlowUp {
  std::string criterion;  // "non-finite state", "density runaway", "particle left the domain", "time step collapse", "temperature runaway"
  std::string message;    // one line: criterion, particle id, position, step, time
};

/// Checks the state after a step; the first offending particle in memory order is reported.
/// The density band is around each particle's reference density.
std::optional<BlowUp> check_state(const ParticleArrays& p, const GuardSettings& g, std::int64_t step, double time);
/// Checks a time step before it is taken; `particle` is the one whose criterion binds.
std::optional<BlowUp> check_dt(double dt, const GuardSettings& g, const ParticleArrays& p,
                               std::size_t particle, std::int64_t step, double time,
                               const std::string& binding);
/// "particle id 12 (fluid) at (x, y, z) m, step 40, t = 0.01 s"
std::string describe_particle(const ParticleArrays& p, std::size_t i, std::int64_t step, double time);

}  // namespace solidus::sph
