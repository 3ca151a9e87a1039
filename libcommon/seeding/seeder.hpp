#pragma once
/// @brief Seeding: SPH particles on a lattice inside (a region of) a tetrahedral FE mesh, each
/// with the temperature interpolated from the FE nodal result by the shape functions of the
/// element that holds it, mass ρ(T) x lattice volume and enthalpy H(T); plus the particles
/// fixed to FE nodes around the region (coupling.hpp).
///
/// Particle order is deterministic whatever the thread count: fluid particles in lattice
/// order (k, then j, then i ascending), then FE-coupled particles by node number; ids 0..n-1.
#include <cstdint>
#include <vector>

#include "materials/material.hpp"
#include "particles/particle_set.hpp"
#include "seeding/lattice.hpp"
#include "seeding/region.hpp"
#include "seeding/tet_locator.hpp"

namespace solidus::seeding {

struct SeedSpec {
  LatticeType lattice = LatticeType::simple_cubic;
  double spacing = 0.0;         // dp, m
  double h_factor = 1.3;        // h = h_factor * dp
  double support_factor = 2.0;  // kernel support radius / h (2 for the cubic spline and Wendland kernels)
  bool couple_to_fe = true;     // add the FE-coupled layer around the region
  RegionSpec region;
};

struct SeedResult {
  particles::ParticleSet particles;
  std::size_t fluid = 0, coupled = 0;
  double volume_per_point = 0.0;   // m^3
  double smoothing_length = 0.0;   // m
  double layer_thickness = 0.0;    // m, the coupled layer's reach
  std::int64_t lattice_points_tested = 0;
  std::vector<mesh::Index> fluid_tets;        // element holding each fluid particle
  std::vector<std::uint8_t> node_in_region;   // per FE node
};

// `nodal_t` in K, one value per mesh node. InputError naming the option for impossible
// settings (spacing, factors, more lattice points than the index can hold).
SeedResult seed_particles(const TetLocator& locator, const std::vector<double>& nodal_t,
                          const materials::Material& material,
                          const materials::EnthalpyRelation& enthalpy, const SeedSpec& spec);

}  // namespace solidus::seeding
