#pragma once
/// @brief Point location in a tetrahedral mesh through a uniform grid of buckets.
///
/// Each tetrahedron is registered in every grid cell its bounding box overlaps; a query looks
/// only at the tetrahedra of the one cell holding the point, so locating a point costs a few
/// barycentric evaluations whatever the mesh size (no search over all elements). Reusable by
/// any stage that needs "which element holds this point, and with which shape-function
/// weights" (seeding, and the hybrid SPH stage's FE-particle coupling).
///
/// A point lies in a tetrahedron when its smallest barycentric coordinate is >= -tolerance
/// (default 1e-12, relative to the element); a point on a shared face or edge is given to the
/// lowest-numbered element that holds it strictly (min >= 0), else to the element with the
/// largest smallest coordinate. The answer is deterministic.
#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <vector>

#include "mesh/tet_mesh.hpp"
#include "seeding/tet_shape.hpp"

namespace solidus::seeding {

struct Location {
  mesh::Index tet = -1;
  Barycentric weights{};  // shape-function values N_0..N_3 at the point
};

class TetLocator {
 public:
  // `cells_per_tet`: about how many grid cells to make per tetrahedron (1 keeps a cell near
  // the element size). The mesh must outlive the locator.
  explicit TetLocator(const mesh::TetMesh& mesh, double cells_per_tet = 1.0,
                      double tolerance = 1e-12);

  std::optional<Location> locate(const Eigen::Vector3d& p) const;

  const mesh::TetMesh& mesh() const { return mesh_; }
  const Eigen::Vector3d& lower() const { return lower_; }  // bounding box of the nodes, m
  const Eigen::Vector3d& upper() const { return upper_; }
  const std::array<std::int64_t, 3>& cells() const { return dims_; }
  // Mean number of tetrahedra registered per grid cell (index quality, for reports).
  double mean_tets_per_cell() const;
  const TetInverseMap& inverse_map(std::size_t tet) const { return maps_[tet]; }

 private:
  std::int64_t cell_of(const Eigen::Vector3d& p, int axis) const;

  const mesh::TetMesh& mesh_;
  double tolerance_;
  Eigen::Vector3d lower_, upper_, cell_size_;
  std::array<std::int64_t, 3> dims_{1, 1, 1};
  std::vector<TetInverseMap> maps_;
  std::vector<std::int64_t> cell_start_;  // CSR: tets of cell c are cell_tets_[cell_start_[c] .. cell_start_[c+1])
  std::vector<mesh::Index> cell_tets_;
};

}  // namespace solidus::seeding
