#pragma once
// Per pore, the time its wall finished solidifying, from each particle's solidus crossing
// (solidification/solidification_history.hpp).
#include <vector>

#include "particles/particle_set.hpp"
#include "pores/porosity.hpp"

namespace solidus::pores {

// Closure time of each pore: the latest solidus crossing among the particles whose kernel
// support reaches one of the pore's voxels (its wall), positions of `p` (the analysed
// snapshot). Left NaN for a pore with a wall particle that never crossed.
void assign_closure_times(PorosityResult& result, const particles::ParticleSet& p,
                          const std::vector<double>& crossing_time);

}  // namespace solidus::pores
