#pragma once
// Geometry of linear tetrahedra, computed once per mesh: volumes, the constant gradients of the
// four shape functions, and the lumped (row-sum) nodal volumes V_e/4 that every energy sum
// in the heating stage uses, so the discrete energy balance closes exactly.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "mesh/tet_mesh.hpp"

namespace solidus::fem {

struct TetGeometry {
  std::vector<double> volume;                        // m^3, per tet
  std::vector<Eigen::Matrix<double, 4, 3>> grad;     // 1/m, row a = grad N_a
  std::vector<double> nodal_volume;                  // m^3, per node: sum over tets of V_e/4

  // Throws InputError, naming `mesh_name` (the mesh's file), if a tetrahedron is not
  // positively oriented.
  static TetGeometry of(const mesh::TetMesh& mesh, const std::string& mesh_name = "mesh");
};

// Mean of the four nodal values of tet t (the one-point quadrature used for k, sigma).
inline double tet_mean(const mesh::TetMesh& mesh, const std::vector<double>& nodal, std::size_t t) {
  const auto& e = mesh.tets[t];
  return 0.25 * (nodal[e[0]] + nodal[e[1]] + nodal[e[2]] + nodal[e[3]]);
}

}  // namespace solidus::fem
