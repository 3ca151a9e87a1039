#include "solidification/solidification_history.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

#include "sph/kernels.hpp"
#include "sph/neighbour_search.hpp"

namespace solidus::solidification {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// The SPH stage's neighbour search over one snapshot: cells of side at least the largest
// support 2h over the particles' box, so the 3^3 cells around a particle cover its support.
struct SnapshotCells {
  sph::CellGrid grid;
  sph::CellList list;
  explicit SnapshotCells(const particles::ParticleSet& p) {
    double hmax = 0.0;
    for (double h : p.smoothing_length) hmax = std::max(hmax, h);
    sph::ParticleArrays positions;
    positions.x = p.x, positions.y = p.y, positions.z = p.z;
    sph::Box box;
    box.lo = box.hi = {p.x[0], p.y[0], p.z[0]};
    for (std::size_t j = 0; j < p.size(); ++j) {
      const double x[3] = {p.x[j], p.y[j], p.z[j]};
      for (int d = 0; d < 3; ++d) box.lo[d] = std::min(box.lo[d], x[d]), box.hi[d] = std::max(box.hi[d], x[d]);
    }
    grid = sph::CellGrid(box, 2.0 * hmax, 3);
    list.build(positions, grid);
  }
};
}  // namespace

std::vector<double> temperature_gradient_norm(const particles::ParticleSet& p,
                                              const std::vector<std::size_t>& which) {
  std::vector<double> g(which.size(), nan);
  if (p.size() == 0) return g;
  const SnapshotCells cells(p);
  const sph::CellList& list = cells.list;
#pragma omp parallel for schedule(dynamic, 64)
  for (std::size_t w = 0; w < which.size(); ++w) {
    const std::size_t i = which[w];
    const sph::WendlandC2<3> kernel(p.smoothing_length[i]);
    const double r2max = double(kernel.support()) * double(kernel.support());
    const Eigen::Vector3d xi(p.x[i], p.y[i], p.z[i]);
    Eigen::Matrix3d l = Eigen::Matrix3d::Zero();
    Eigen::Vector3d s = Eigen::Vector3d::Zero();
    int ci[3];
    list.coords(list.cell_of(cells.grid, xi.x(), xi.y(), xi.z()), ci[0], ci[1], ci[2]);
    for (int cz = std::max(0, ci[2] - 1); cz <= std::min(list.nz() - 1, ci[2] + 1); ++cz)
      for (int cy = std::max(0, ci[1] - 1); cy <= std::min(list.ny() - 1, ci[1] + 1); ++cy)
        for (int cx = std::max(0, ci[0] - 1); cx <= std::min(list.nx() - 1, ci[0] + 1); ++cx) {
          const std::uint32_t c = list.linear(cx, cy, cz);
          for (std::uint32_t q = list.start[c]; q < list.start[c + 1]; ++q) {
            const std::size_t j = list.order[q];
            if (j == i) continue;
            const Eigen::Vector3d xji = Eigen::Vector3d(p.x[j], p.y[j], p.z[j]) - xi;
            const double r2 = xji.squaredNorm();
            if (r2 >= r2max) continue;
            // grad_i W_ij = F(r) (x_i - x_j)
            const Eigen::Vector3d grad = -double(kernel.gradient_factor(float(std::sqrt(r2)))) * xji;
            const double v = p.mass[j] / p.density[j];
            s += v * (p.temperature[j] - p.temperature[i]) * grad;
            l += v * xji * grad.transpose();
          }
        }
    // Renormalisation: L = sum V_j (x_j - x_i) (grad_i W_ij)^T is the identity for a full
    // kernel; its inverse makes the gradient exact for linear fields at free surfaces too.
    Eigen::FullPivLU<Eigen::Matrix3d> lu(l.transpose());
    g[w] = lu.isInvertible() ? lu.solve(s).norm() : s.norm();
  }
  return g;
}

SolidusTracker::SolidusTracker(const particles::ParticleSet& tracked, double solidus) : solidus_(solidus) {
  for (std::size_t k = 0; k < tracked.size(); ++k) slot_.emplace(tracked.id[k], k);
  out_.time.assign(tracked.size(), nan);
  out_.gradient.assign(tracked.size(), nan);
  out_.cooling_rate.assign(tracked.size(), nan);
  out_.niyama.assign(tracked.size(), nan);
}

void SolidusTracker::add(double time, const particles::ParticleSet& now) {
  if (have_previous_ && time > previous_time_) {
    std::unordered_map<std::uint64_t, std::size_t> before;
    before.reserve(previous_.size());
    for (std::size_t j = 0; j < previous_.size(); ++j) before.emplace(previous_.id[j], j);
    // Tracked particles that went from at or above the solidus to below it in this interval
    // (the first such crossing counts).
    std::vector<std::size_t> in_now, in_before, slots;
    for (std::size_t j = 0; j < now.size(); ++j) {
      const auto s = slot_.find(now.id[j]);
      if (s == slot_.end() || !std::isnan(out_.time[s->second])) continue;
      const auto b = before.find(now.id[j]);
      if (b == before.end()) continue;
      if (previous_.temperature[b->second] >= solidus_ && now.temperature[j] < solidus_) {
        in_now.push_back(j);
        in_before.push_back(b->second);
        slots.push_back(s->second);
      }
    }
    const std::vector<double> g_before = temperature_gradient_norm(previous_, in_before);
    const std::vector<double> g_now = temperature_gradient_norm(now, in_now);
    const double dt = time - previous_time_;
    for (std::size_t k = 0; k < slots.size(); ++k) {
      const double t0 = previous_.temperature[in_before[k]], t1 = now.temperature[in_now[k]];
      const double w = (t0 - solidus_) / (t0 - t1);  // in (0, 1]
      const std::size_t s = slots[k];
      out_.time[s] = previous_time_ + w * dt;
      out_.cooling_rate[s] = (t0 - t1) / dt;
      out_.gradient[s] = (1.0 - w) * g_before[k] + w * g_now[k];
      out_.niyama[s] = out_.gradient[s] / std::sqrt(out_.cooling_rate[s]);
    }
  }
  previous_ = now;
  previous_time_ = time;
  have_previous_ = true;
}

}  // namespace solidus::solidification
