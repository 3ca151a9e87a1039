#include "fem/probes.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <limits>
#include <sstream>

#include "cli/tool.hpp"
#include "core/error.hpp"
#include "core/format.hpp"

namespace solidus::fem {

double Probe::read(const mesh::TetMesh& mesh, const std::vector<double>& nodal) const {
  const auto& e = mesh.tets[tet];
  return weights[0] * nodal[e[0]] + weights[1] * nodal[e[1]] + weights[2] * nodal[e[2]] + weights[3] * nodal[e[3]];
}

Probe locate_probe(const mesh::TetMesh& mesh, const std::string& name, const Eigen::Vector3d& x, double tolerance,
                   const std::string& option) {
  Probe p;
  p.name = name;
  p.position = x;
  double best = -std::numeric_limits<double>::infinity();
  std::array<double, 4> best_w{};
  for (std::size_t t = 0; t < mesh.tet_count(); ++t) {
    const auto& e = mesh.tets[t];
    Eigen::Matrix3d j;
    for (int c = 0; c < 3; ++c) j.col(c) = mesh.nodes[e[c + 1]] - mesh.nodes[e[0]];
    const Eigen::Vector3d l = j.partialPivLu().solve(x - mesh.nodes[e[0]]);
    const std::array<double, 4> w{1.0 - l.sum(), l[0], l[1], l[2]};
    const double worst = *std::min_element(w.begin(), w.end());
    if (worst > best) {
      best = worst;
      best_w = w;
      p.tet = t;
    }
    if (worst >= 0.0) break;  // inside (first containing tet in index order: deterministic)
  }
  if (best < 0.0) {
    for (auto& w : best_w) w = std::max(w, 0.0);
    const double s = best_w[0] + best_w[1] + best_w[2] + best_w[3];
    for (auto& w : best_w) w /= s;
    const auto& e = mesh.tets[p.tet];
    Eigen::Vector3d y = Eigen::Vector3d::Zero();
    for (int a = 0; a < 4; ++a) y += best_w[a] * mesh.nodes[e[a]];
    p.outside_distance = (y - x).norm();
    if (p.outside_distance > tolerance)
      throw InputError(option + ": probe '" + name + "' lies " + format_g(p.outside_distance) +
                       " m outside the mesh (more than " + format_g(tolerance) + " m)");
  }
  p.weights = best_w;
  return p;
}

}  // namespace solidus::fem
