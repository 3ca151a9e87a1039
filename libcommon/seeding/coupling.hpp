#pragma once
/// @brief The seed's FE–SPH coupling: particles fixed to FE nodes around the particle region.
///
/// The paper couples the domains "by fixing particles to the FE nodes". Here an FE node gets
/// a fixed (fe_coupled) particle when it lies outside the particle region and either
///   - is a vertex of an element that holds a fluid particle (the nodes on the region's
///     border, whatever the element size), or
///   - lies within `layer` of a fluid particle, layer = kernel support radius (support
///     factor x h), so that the part of every fluid particle's kernel support that leaves the
///     region is covered by FE-coupled particles rather than left empty.
/// Nodes inside the region are not coupled: there the particles replace the FE solution.
#include <Eigen/Core>

#include <cstdint>
#include <vector>

#include "mesh/tet_mesh.hpp"
#include "seeding/lattice.hpp"

namespace solidus::seeding {

// Which lattice points of an index box became fluid particles: answers "is there a fluid
// particle within r of x" by looking only at the lattice points near x.
class LatticeOccupancy {
 public:
  LatticeOccupancy(const Lattice& lattice, const IndexBox& box);
  void mark(std::int64_t i, std::int64_t j, std::int64_t k);
  bool any_within(const Eigen::Vector3d& x, double r) const;
  const IndexBox& box() const { return box_; }

 private:
  std::int64_t offset(std::int64_t i, std::int64_t j, std::int64_t k) const {
    return ((k - box_.lower[2]) * box_.count(1) + (j - box_.lower[1])) * box_.count(0) + (i - box_.lower[0]);
  }
  const Lattice& lattice_;
  IndexBox box_;
  std::vector<std::uint8_t> occupied_;
};

// The coupled nodes, ascending. `node_in_region[n]` says whether node n is in the region;
// `element_holds_fluid[e]` whether element e holds a fluid particle.
std::vector<mesh::Index> coupled_nodes(const mesh::TetMesh& mesh,
                                       const std::vector<std::uint8_t>& node_in_region,
                                       const std::vector<std::uint8_t>& element_holds_fluid,
                                       const LatticeOccupancy& fluid, double layer);

}  // namespace solidus::seeding
