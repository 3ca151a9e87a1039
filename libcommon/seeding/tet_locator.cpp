#include "seeding/tet_locator.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace solidus::seeding {

namespace {
// Keeps the index's memory bounded on huge or very elongated meshes (2^24 cells = 128 MiB of offsets).
constexpr std::int64_t max_cells = std::int64_t(1) << 24;
}  // namespace

TetLocator::TetLocator(const mesh::TetMesh& mesh, double cells_per_tet, double tolerance)
    : mesh_(mesh), tolerance_(tolerance) {
  if (mesh.nodes.empty() || mesh.tets.empty()) {
    throw InputError("mesh: point location needs at least one tetrahedron");
  }
  lower_ = upper_ = mesh.nodes.front();
  for (const auto& x : mesh.nodes) {
    lower_ = lower_.cwiseMin(x);
    upper_ = upper_.cwiseMax(x);
  }
  const Eigen::Vector3d extent = (upper_ - lower_).cwiseMax(1e-300);
  const double target = std::clamp(cells_per_tet * double(mesh.tets.size()), 1.0, double(max_cells));
  // Cubic cells whose number is about `target`; a flat extent still gets one cell.
  const double volume = extent.x() * extent.y() * extent.z();
  double size = std::cbrt(volume / target);
  if (!(size > 0.0)) size = extent.maxCoeff();
  for (;;) {
    std::int64_t total = 1;
    for (int a = 0; a < 3; ++a) {
      dims_[a] = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(extent[a] / size)));
      total *= dims_[a];
    }
    if (total <= max_cells) break;
    size *= 1.25;
  }
  for (int a = 0; a < 3; ++a) cell_size_[a] = extent[a] / double(dims_[a]);

  const std::size_t nt = mesh.tets.size();
  maps_.resize(nt);
#pragma omp parallel for schedule(static)
  for (std::int64_t t = 0; t < std::int64_t(nt); ++t) maps_[t] = TetInverseMap::of(mesh, t);

  // Two passes (count, fill) in element order, so each cell lists its elements ascending.
  const std::int64_t ncells = dims_[0] * dims_[1] * dims_[2];
  std::vector<std::array<std::int64_t, 6>> ranges(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    Eigen::Vector3d lo = mesh.nodes[mesh.tets[t][0]], hi = lo;
    for (int v = 1; v < 4; ++v) {
      lo = lo.cwiseMin(mesh.nodes[mesh.tets[t][v]]);
      hi = hi.cwiseMax(mesh.nodes[mesh.tets[t][v]]);
    }
    for (int a = 0; a < 3; ++a) {
      ranges[t][a] = cell_of(lo, a);
      ranges[t][3 + a] = cell_of(hi, a);
    }
  }
  cell_start_.assign(ncells + 1, 0);
  for (std::size_t t = 0; t < nt; ++t) {
    const auto& r = ranges[t];
    for (std::int64_t k = r[2]; k <= r[5]; ++k)
      for (std::int64_t j = r[1]; j <= r[4]; ++j)
        for (std::int64_t i = r[0]; i <= r[3]; ++i) ++cell_start_[(k * dims_[1] + j) * dims_[0] + i + 1];
  }
  for (std::int64_t c = 0; c < ncells; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_tets_.resize(cell_start_[ncells]);
  std::vector<std::int64_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t t = 0; t < nt; ++t) {
    const auto& r = ranges[t];
    for (std::int64_t k = r[2]; k <= r[5]; ++k)
      for (std::int64_t j = r[1]; j <= r[4]; ++j)
        for (std::int64_t i = r[0]; i <= r[3]; ++i)
          cell_tets_[fill[(k * dims_[1] + j) * dims_[0] + i]++] = static_cast<mesh::Index>(t);
  }
}

std::int64_t TetLocator::cell_of(const Eigen::Vector3d& p, int axis) const {
  const double c = std::floor((p[axis] - lower_[axis]) / cell_size_[axis]);
  return std::clamp<std::int64_t>(static_cast<std::int64_t>(c), 0, dims_[axis] - 1);
}

std::optional<Location> TetLocator::locate(const Eigen::Vector3d& p) const {
  // Outside the nodes' bounding box (beyond the tolerance) nothing can hold the point.
  const Eigen::Vector3d slack = (upper_ - lower_) * tolerance_;
  for (int a = 0; a < 3; ++a) {
    if (!(p[a] >= lower_[a] - slack[a] && p[a] <= upper_[a] + slack[a])) return std::nullopt;
  }
  const std::int64_t c = (cell_of(p, 2) * dims_[1] + cell_of(p, 1)) * dims_[0] + cell_of(p, 0);
  std::optional<Location> best;
  double best_min = -tolerance_;
  for (std::int64_t e = cell_start_[c]; e < cell_start_[c + 1]; ++e) {
    const mesh::Index t = cell_tets_[e];
    const Barycentric b = maps_[t].barycentric(p);
    const double m = min_coordinate(b);
    if (m >= 0.0) return Location{t, b};
    if (m >= best_min) {  // NaN (degenerate element) never passes
      if (!best || m > best_min) {
        best = Location{t, b};
        best_min = m;
      }
    }
  }
  return best;
}

double TetLocator::mean_tets_per_cell() const {
  return double(cell_tets_.size()) / double(cell_start_.size() - 1);
}

}  // namespace solidus::seeding
