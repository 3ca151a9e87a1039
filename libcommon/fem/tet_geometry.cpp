#include "fem/tet_geometry.hpp"

#include <Eigen/Dense>
#include <cstdio>

#include "core/error.hpp"

namespace solidus::fem {

TetGeometry TetGeometry::of(const mesh::TetMesh& mesh, const std::string& mesh_name) {
  TetGeometry g;
  const std::size_t nt = mesh.tet_count();
  g.volume.resize(nt);
  g.grad.resize(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    const auto& e = mesh.tets[t];
    Eigen::Matrix3d j;  // columns: edges from node 0
    for (int c = 0; c < 3; ++c) j.col(c) = mesh.nodes[e[c + 1]] - mesh.nodes[e[0]];
    const double det = j.determinant();
    if (!(det > 0.0))
    {
      char volume[32];
      std::snprintf(volume, sizeof volume, "%g", det / 6.0);
      throw InputError(mesh_name + ": /mesh/tetrahedra: tetrahedron " + std::to_string(t) +
                       " is not positively oriented (volume " + volume + " m^3)");
    }
    g.volume[t] = det / 6.0;
    // grad N_{1..3} are the rows of J^{-1}; grad N_0 = -(sum of the others).
    const Eigen::Matrix3d inv = j.inverse();
    for (int a = 0; a < 3; ++a) g.grad[t].row(a + 1) = inv.row(a);
    g.grad[t].row(0) = -(inv.row(0) + inv.row(1) + inv.row(2));
  }
  g.nodal_volume = mesh::lumped_nodal_volume(mesh);
  return g;
}

}  // namespace solidus::fem
