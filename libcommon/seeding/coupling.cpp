#include "seeding/coupling.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace solidus::seeding {

LatticeOccupancy::LatticeOccupancy(const Lattice& lattice, const IndexBox& box)
    : lattice_(lattice), box_(box), occupied_(static_cast<std::size_t>(box.size()), 0) {}

void LatticeOccupancy::mark(std::int64_t i, std::int64_t j, std::int64_t k) {
  occupied_[offset(i, j, k)] = 1;
}

bool LatticeOccupancy::any_within(const Eigen::Vector3d& x, double r) const {
  if (box_.empty()) return false;
  const IndexBox near = lattice_.indices_covering(x - Eigen::Vector3d::Constant(r), x + Eigen::Vector3d::Constant(r));
  std::array<std::int64_t, 3> lo, hi;
  for (int a = 0; a < 3; ++a) {
    lo[a] = std::max(near.lower[a], box_.lower[a]);
    hi[a] = std::min(near.upper[a], box_.upper[a]);
    if (hi[a] < lo[a]) return false;
  }
  const double r2 = r * r;
  for (std::int64_t k = lo[2]; k <= hi[2]; ++k)
    for (std::int64_t j = lo[1]; j <= hi[1]; ++j)
      for (std::int64_t i = lo[0]; i <= hi[0]; ++i) {
        if (occupied_[offset(i, j, k)] && (lattice_.point(i, j, k) - x).squaredNorm() <= r2) return true;
      }
  return false;
}

std::vector<mesh::Index> coupled_nodes(const mesh::TetMesh& mesh,
                                       const std::vector<std::uint8_t>& node_in_region,
                                       const std::vector<std::uint8_t>& element_holds_fluid,
                                       const LatticeOccupancy& fluid, double layer) {
  const std::size_t nn = mesh.nodes.size();
  std::vector<std::uint8_t> coupled(nn, 0);
  for (std::size_t e = 0; e < mesh.tets.size(); ++e) {
    if (!element_holds_fluid[e]) continue;
    for (const mesh::Index n : mesh.tets[e]) {
      if (!node_in_region[n]) coupled[n] = 1;
    }
  }
#pragma omp parallel for schedule(dynamic, 1024)
  for (std::int64_t n = 0; n < std::int64_t(nn); ++n) {
    if (node_in_region[n] || coupled[n]) continue;
    if (fluid.any_within(mesh.nodes[n], layer)) coupled[n] = 1;
  }
  std::vector<mesh::Index> out;
  for (std::size_t n = 0; n < nn; ++n) {
    if (coupled[n]) out.push_back(static_cast<mesh::Index>(n));
  }
  return out;
}

}  // namespace solidus::seeding
