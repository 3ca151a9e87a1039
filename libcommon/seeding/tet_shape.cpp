#include "seeding/tet_shape.hpp"

#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace solidus::seeding {

TetInverseMap TetInverseMap::of(const Eigen::Vector3d& x0, const Eigen::Vector3d& x1,
                                const Eigen::Vector3d& x2, const Eigen::Vector3d& x3) {
  Eigen::Matrix3d a;
  a.col(0) = x1 - x0;
  a.col(1) = x2 - x0;
  a.col(2) = x3 - x0;
  TetInverseMap m;
  m.origin = x0;
  // A degenerate (zero-volume) element cannot contain a point: give it an inverse that puts
  // every point outside rather than dividing by zero.
  const double det = a.determinant();
  if (det == 0.0 || !std::isfinite(det)) {
    m.inverse.setZero();
    m.origin.setConstant(std::numeric_limits<double>::quiet_NaN());
    return m;
  }
  m.inverse = a.inverse();
  return m;
}

TetInverseMap TetInverseMap::of(const mesh::TetMesh& mesh, std::size_t tet) {
  const auto& t = mesh.tets[tet];
  return of(mesh.nodes[t[0]], mesh.nodes[t[1]], mesh.nodes[t[2]], mesh.nodes[t[3]]);
}

}  // namespace solidus::seeding
