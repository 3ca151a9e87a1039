#pragma once
/// @brief How the hybrid stage splits a specimen between the particles and the FE mesh, and the
/// pieces that couple them. An element belongs to the particles when all four of its nodes are
/// in the seed's particle region (so every point of it is: T is linear in an element), and the
/// particles are exactly the lattice points in those elements: the two parts tile the specimen
/// without overlap (the seed's fluid particles in other elements go to the FE part).
///
/// Around them, on the same lattice, sit the FE-coupled ("ghost") particles: every lattice point
/// outside the particle elements, inside the mesh, within the kernel support 2h of a fluid
/// particle, each with the element and shape-function weights that hold it (its node_id: the
/// element's node of the largest weight). Their temperature
/// is the FE solution's there, T = sum_a N_a T_a; the heat the fluid gives each one (Eq. 8 pair
/// by pair) crosses the interface between the two parts, so it enters the FE there: at the point
/// of the interface nearest to the ghost, spread over that face's three nodes in its linear
/// weights (weights summing to 1: the interface conserves energy exactly). Heat put where the
/// ghost sits instead, up to 2h inside the FE part, skips the FE nodes on the interface: on a
/// hot spot split at 0.5 mm elements that left them 25 K too cold and the particles 20 K.
/// The fluid near the interface sees a full kernel neighbourhood of its own material. Boundary faces of particle elements lose
/// their heat (radiation, contact) from the particles: each face is cut into sub-triangles
/// no wider than dp, whose centres read the particles' temperature (Shepard sum) and take the
/// loss from them in the same weights.
#include <Eigen/Core>

#include <cstdint>
#include <vector>

#include "fem/boundary_losses.hpp"
#include "materials/material.hpp"
#include "mesh/tet_mesh.hpp"
#include "seeding/tet_locator.hpp"
#include "sph/particles.hpp"

namespace solidus::hybrid {

/// A point of a boundary face of the particle elements that loses heat by `loss`.
struct SurfacePoint {
  Eigen::Vector3d x;
  double area = 0.0;      // m^2
  std::size_t loss = 0;   // index into the losses given to split_particle_region
};

struct ParticleRegion {
  std::vector<std::uint8_t> elements;  // per tet: 1 = the particles'
  std::vector<std::uint8_t> faces;     // per boundary face: 1 = a face of such an element
  std::vector<seeding::Location> ghost_of_id;  // per particle id: tet -1 for fluid particles
  // per particle id (ghosts only): the FE nodes its heat enters by, and their shares (sum 1)
  std::vector<std::vector<std::pair<mesh::Index, double>>> sink_of_id;
  std::vector<SurfacePoint> surface;
  std::size_t fluid = 0, ghosts = 0;
  std::size_t seeded_fluid_to_fe = 0;  // seed fluid particles outside the particle elements
  double dp = 0.0;                     // m, the lattice spacing
};

/// Splits `seeded` (a seed checkpoint's particles on a simple cubic lattice of spacing dp, with
/// node `in_region` flags and the nodal temperature `nodal_t` [K]) into fluid particles in the
/// particle elements and the ghost layer (support 2h); the seed's own FE-coupled particles are
/// replaced by it. The new particles copy the first fluid particle's material state but for
/// position, temperature, enthalpy (`enthalpy`), density and mass (rho(T) dp^3). Ids 0..n-1:
/// fluid in the seed's order, then ghosts in lattice order. InputError (naming `file`) if the
/// particles are not on one simple cubic lattice or no element is wholly in the region.
ParticleRegion split_particle_region(const mesh::TetMesh& mesh, const seeding::TetLocator& locator,
                                     const std::vector<double>& nodal_t, const std::vector<double>& in_region,
                                     const materials::Material& material, const materials::EnthalpyRelation& enthalpy,
                                     double dp, double h, const std::vector<fem::SurfaceLoss>& losses,
                                     sph::ParticleArrays& particles, const std::string& file);

/// Fluid particles binned in cubes of side 2h (the kernel's reach), for point queries.
class ParticleBins {
 public:
  ParticleBins(const sph::ParticleArrays& p, double reach);
  /// Calls f(i) for every fluid particle within `reach` of x.
  template <class F>
  void for_each_near(const Eigen::Vector3d& x, F&& f) const;

 private:
  std::int64_t key(std::int64_t i, std::int64_t j, std::int64_t k) const;
  const sph::ParticleArrays& p_;
  double reach_;
  Eigen::Vector3d lower_;
  std::array<std::int64_t, 3> dims_{};
  std::vector<std::int64_t> start_;   // CSR over bins
  std::vector<std::uint32_t> index_;  // particle indices, bin by bin
};

template <class F>
void ParticleBins::for_each_near(const Eigen::Vector3d& x, F&& f) const {
  std::array<std::int64_t, 3> c;
  for (int a = 0; a < 3; ++a) c[a] = std::int64_t(std::floor((x[a] - lower_[a]) / reach_));
  const double r2 = reach_ * reach_;
  for (std::int64_t k = c[2] - 1; k <= c[2] + 1; ++k)
    for (std::int64_t j = c[1] - 1; j <= c[1] + 1; ++j)
      for (std::int64_t i = c[0] - 1; i <= c[0] + 1; ++i) {
        if (i < 0 || j < 0 || k < 0 || i >= dims_[0] || j >= dims_[1] || k >= dims_[2]) continue;
        const std::int64_t b = key(i, j, k);
        for (std::int64_t q = start_[b]; q < start_[b + 1]; ++q) {
          const std::uint32_t m = index_[q];
          const double dx = p_.x[m] - x[0], dy = p_.y[m] - x[1], dz = p_.z[m] - x[2];
          if (dx * dx + dy * dy + dz * dz < r2) f(m);
        }
      }
}

}  // namespace solidus::hybrid
