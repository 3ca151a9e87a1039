#pragma once
/// @brief The SPH solver's particles to and from checkpoints, each by walking
/// ParticleArrays::for_each_field (particles.hpp): a snapshot's particle set, the resume state
/// /state/sph, and the particles of a seed (or SPH) checkpoint's snapshot.
#include <filesystem>

#include "io/checkpoint.hpp"
#include "particles/particle_set.hpp"
#include "sph/eos.hpp"
#include "sph/phase_change.hpp"
#include "sph/particles.hpp"

namespace solidus::sph {

/// The snapshot of the particles: the fields that have a record, in id order (so that a
/// snapshot does not depend on the solver's memory order), with the smoothing length h and
/// the pressure of each particle's equation of state (eos, at the particle's rho_ref) beside.
/// With solidification (`phase` not null and on), the pressure is the solver's, held at the
/// cavitation pressure, and the solid and void fractions are written beside it too.
particles::ParticleSet snapshot_particles(const ParticleArrays& p, double h, const TaitEos& eos,
                                          const PhaseChangeSettings* phase = nullptr);

/// Every field of the particles, in memory order, into the resume state (floating-point ones
/// under reals/, the others under integers/).
void save_state(const ParticleArrays& p, io::SolverState& state);

/// Every field back from a resume state of n particles. InputError naming `file` when a field
/// is missing or not of length n, or holds what no run holds (a kind, motion, mass, density,
/// position or velocity; an id twice).
ParticleArrays restore_state(const io::SolverState& state, std::size_t n, const std::filesystem::path& file);

/// The particles of a snapshot's particle set, starting from rest history (start_history());
/// only fluid particles keep their velocity. Fields without a record keep their defaults.
ParticleArrays particles_from_set(const particles::ParticleSet& set);

}  // namespace solidus::sph
