// Mesh quality: smallest dihedral angle and worst aspect ratio (longest edge over
// 2*sqrt(6) times the inradius, which is 1 for a regular tetrahedron).
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "meshing/generators.hpp"

namespace solidus::meshing {

Quality assess(const mesh::TetMesh& m) {
  Quality q;
  q.nodes = m.nodes.size();
  q.tets = m.tets.size();
  q.boundary_faces = m.faces.size();
  q.min_dihedral_deg = 180.0;
  q.max_aspect_ratio = 0.0;
  static constexpr int edges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  static constexpr int faces[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    const auto& tet = m.tets[t];
    std::array<Eigen::Vector3d, 4> x{m.nodes[tet[0]], m.nodes[tet[1]], m.nodes[tet[2]], m.nodes[tet[3]]};
    const double vol = mesh::tet_volume(m, t);
    q.volume += vol;
    std::array<Eigen::Vector3d, 4> n;  // outward face normals (area-weighted)
    double area_sum = 0.0;
    for (int f = 0; f < 4; ++f) {
      n[f] = 0.5 * (x[faces[f][1]] - x[faces[f][0]]).cross(x[faces[f][2]] - x[faces[f][0]]);
      area_sum += n[f].norm();
    }
    double longest = 0.0;
    for (const auto& e : edges) {
      longest = std::max(longest, (x[e[0]] - x[e[1]]).norm());
      // The dihedral angle at edge (i,j) is between the two faces that contain it, i.e. the
      // faces opposite the other two vertices k,l: pi - angle between their outward normals.
      int other[2], c = 0;
      for (int v = 0; v < 4; ++v)
        if (v != e[0] && v != e[1]) other[c++] = v;
      const double cosang = -n[other[0]].dot(n[other[1]]) / (n[other[0]].norm() * n[other[1]].norm());
      const double ang = std::acos(std::clamp(cosang, -1.0, 1.0)) * 180.0 / std::numbers::pi;
      q.min_dihedral_deg = std::min(q.min_dihedral_deg, ang);
    }
    const double inradius = 3.0 * std::abs(vol) / area_sum;
    q.max_aspect_ratio = std::max(q.max_aspect_ratio, longest / (2.0 * std::sqrt(6.0) * inradius));
  }
  if (m.tets.empty()) q.min_dihedral_deg = 0.0;
  return q;
}

}  // namespace solidus::meshing
