#pragma once
/// @brief FE integrals over a region of the mesh: volume, mass ∫ρ(T) dV and enthalpy
/// ∫ρ(T) H(T) dV, with T the P1 nodal field. The reference the lattice sums of the particles
/// are checked against.
///
/// How it stays exact: inside each element T is linear, so the region's planar boundaries
/// (clip planes, the threshold isotherm) and the temperatures where the material tables have
/// breakpoints (table rows, solidus, liquidus) are planes there. Each element is clipped at
/// them (tet_clipping.hpp) into pieces on which ρ(T) is linear and H(T) at most quadratic, so
/// ρH is at most cubic and the degree-5 Grundmann–Möller rule integrates every piece exactly
/// (to round-off). The only approximation is the curved lateral surface of a cylinder region:
/// pieces it crosses are bisected down to `curved_tolerance` and then clipped at the plane
/// through the surface's crossings of their edges (a chord), an error of order
/// (curved_tolerance / radius)^2 in relative volume.
#include <vector>

#include "materials/material.hpp"
#include "mesh/tet_mesh.hpp"
#include "seeding/region.hpp"

namespace solidus::seeding {

struct RegionIntegrals {
  double volume = 0.0;    // m^3
  double mass = 0.0;      // kg
  double enthalpy = 0.0;  // J (mass-weighted specific enthalpy, H(0 K) = 0 as the relation defines)
};

// Temperatures at which ρ(T) or H(T) changes formula (table rows of density and c_p, solidus,
// liquidus), sorted and unique.
std::vector<double> material_breakpoints(const materials::Material& material);

// `curved_tolerance` (m): largest piece edge at which a cylinder's lateral surface is replaced
// by a chord; <= 0 means radius / 20 (volume error ~1e-4, measured in tests).
RegionIntegrals integrate_region(const mesh::TetMesh& mesh, const std::vector<double>& nodal_t,
                                 const Region& region, const materials::Material& material,
                                 const materials::EnthalpyRelation& enthalpy,
                                 double curved_tolerance = 0.0);

}  // namespace solidus::seeding
