#pragma once
/// @brief Linear (P1) tetrahedron shape functions: barycentric coordinates of a point and
/// interpolation of nodal values, the FE solution's own representation inside an element.
///
/// For a tetrahedron with vertices x0..x3, the shape functions are the barycentric coordinates
/// N_1..N_3 = A^{-1} (x - x0) with A = [x1-x0, x2-x0, x3-x0], and N_0 = 1 - N_1 - N_2 - N_3.
/// A linear field is reproduced exactly (to round-off) by sum_i N_i(x) T_i.
#include <Eigen/Dense>

#include <array>
#include <vector>

#include "mesh/tet_mesh.hpp"

namespace solidus::seeding {

using Barycentric = std::array<double, 4>;

// The inverse affine map of one tetrahedron, precomputed so that evaluating the shape
// functions at a point costs one 3x3 matrix-vector product.
struct TetInverseMap {
  Eigen::Matrix3d inverse;  // A^{-1}, rows are the gradients of N_1..N_3
  Eigen::Vector3d origin;   // x0

  static TetInverseMap of(const Eigen::Vector3d& x0, const Eigen::Vector3d& x1,
                          const Eigen::Vector3d& x2, const Eigen::Vector3d& x3);
  static TetInverseMap of(const mesh::TetMesh& mesh, std::size_t tet);

  Barycentric barycentric(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d l = inverse * (p - origin);
    return {1.0 - l.x() - l.y() - l.z(), l.x(), l.y(), l.z()};
  }
};

inline double min_coordinate(const Barycentric& b) {
  double m = b[0];
  for (int i = 1; i < 4; ++i) m = b[i] < m ? b[i] : m;
  return m;
}

// sum_i N_i T_{node(i)} over the tetrahedron's four nodes.
inline double interpolate(const std::array<mesh::Index, 4>& tet, const Barycentric& b,
                          const std::vector<double>& nodal) {
  return b[0] * nodal[tet[0]] + b[1] * nodal[tet[1]] + b[2] * nodal[tet[2]] + b[3] * nodal[tet[3]];
}

}  // namespace solidus::seeding
