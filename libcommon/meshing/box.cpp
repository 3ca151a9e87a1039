// Box mesh: a regular grid of cubes, each split into six tetrahedra around its main diagonal
// (Kuhn's subdivision). The split is the same in every cube, so shared faces agree.
#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "meshing/boundary.hpp"
#include "meshing/generators.hpp"

namespace solidus::meshing {

using mesh::Index;

mesh::TetMesh make_box(const BoxSpec& spec) {
  const Eigen::Vector3d size = spec.upper - spec.lower;
  if (!(size.minCoeff() > 0))
    throw InputError("box: the upper corner (--box-upper) must exceed the lower corner (--box-lower) in x, y and z");
  for (int d = 0; d < 3; ++d) {
    require_meshable_length(size[d], "box: --box-upper - --box-lower");
    if (!(std::abs(spec.lower[d]) <= 1e90) || !(std::abs(spec.upper[d]) <= 1e90))
      throw InputError("box: --box-lower and --box-upper must be finite coordinates within 1e90 m");
  }
  require_meshable_length(spec.element_size, "box: --element-size");
  // Cells per axis in double first: a tiny element size must not overflow the int.
  double cells = 1.0;
  std::array<double, 3> nd{};
  for (int d = 0; d < 3; ++d) cells *= nd[d] = std::max(1.0, std::round(size[d] / spec.element_size));
  if (6.0 * cells > 1.2e8)
    throw InputError("box: --element-size " + format_number(spec.element_size) + " m gives " + format_number(6.0 * cells) +
                     " tetrahedra, more than the 1.2e8 allowed");
  std::array<int, 3> n{};
  for (int d = 0; d < 3; ++d) n[d] = static_cast<int>(nd[d]);
  auto id = [&](int i, int j, int k) { return static_cast<Index>((k * (n[1] + 1) + j) * (n[0] + 1) + i); };
  mesh::TetMesh m;
  for (int k = 0; k <= n[2]; ++k)
    for (int j = 0; j <= n[1]; ++j)
      for (int i = 0; i <= n[0]; ++i)
        m.nodes.emplace_back(spec.lower.x() + size.x() * i / n[0], spec.lower.y() + size.y() * j / n[1],
                             spec.lower.z() + size.z() * k / n[2]);
  // The six monotone paths from corner (0,0,0) to (1,1,1), one per axis permutation.
  static constexpr int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
        for (const auto& p : perms) {
          std::array<int, 3> c{i, j, k};
          std::array<Index, 4> tet{};
          tet[0] = id(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) {
            ++c[p[s]];
            tet[s + 1] = id(c[0], c[1], c[2]);
          }
          m.tets.push_back(tet);
        }
  orient_positively(m);
  m.region_names = {"box"};
  m.tet_regions.assign(m.tets.size(), 0);
  const std::vector<std::string> order{"x_low", "x_high", "y_low", "y_high", "z_low", "z_high"};
  const double tol = 1e-9 * size.maxCoeff();
  tag_boundary(m, [&](const std::array<Index, 3>& f) -> std::string {
    for (int d = 0; d < 3; ++d) {
      if (std::abs(m.nodes[f[0]][d] - m.nodes[f[1]][d]) < tol && std::abs(m.nodes[f[0]][d] - m.nodes[f[2]][d]) < tol)
        return order[2 * d + (m.nodes[f[0]][d] > spec.lower[d] + tol ? 1 : 0)];
    }
    throw RunError("box: boundary face not on a box side");
  }, order);
  return m;
}

}  // namespace solidus::meshing
