#include "pores/pore_closure.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace solidus::pores {

void assign_closure_times(PorosityResult& result, const particles::ParticleSet& p,
                          const std::vector<double>& crossing_time) {
  const VoxelBox& box = result.fields.box;
  const std::vector<std::int32_t>& label = result.pore_label;
  std::vector<double> closure(result.pores.size() + 1, -std::numeric_limits<double>::infinity());
  std::vector<char> unknown(result.pores.size() + 1, 0);
  const double vs = box.voxel_size;
  for (std::size_t j = 0; j < p.size(); ++j) {
    const double r = 2.0 * p.smoothing_length[j], r2 = r * r;
    const double x[3] = {p.x[j], p.y[j], p.z[j]};
    std::int64_t a[3], b[3];
    for (int d = 0; d < 3; ++d) {
      a[d] = std::max<std::int64_t>(0, std::int64_t(std::ceil((x[d] - r) / vs)) - box.origin[d]);
      b[d] = std::min<std::int64_t>(box.dims[d] - 1, std::int64_t(std::floor((x[d] + r) / vs)) - box.origin[d]);
    }
    std::int32_t last = -1;
    for (std::int64_t k = a[2]; k <= b[2]; ++k)
      for (std::int64_t jj = a[1]; jj <= b[1]; ++jj)
        for (std::int64_t i = a[0]; i <= b[0]; ++i) {
          const std::int32_t l = label[box.index(i, jj, k)];
          if (!l || l == last) continue;
          if ((box.centre(i, jj, k) - Eigen::Vector3d(x[0], x[1], x[2])).squaredNorm() >= r2) continue;
          last = l;
          if (std::isnan(crossing_time[j])) unknown[std::size_t(l)] = 1;
          else closure[std::size_t(l)] = std::max(closure[std::size_t(l)], crossing_time[j]);
        }
  }
  for (Pore& pore : result.pores) {
    const auto k = std::size_t(pore.id);
    pore.closure_time =
        (unknown[k] || !std::isfinite(closure[k])) ? std::numeric_limits<double>::quiet_NaN() : closure[k];
  }
}

}  // namespace solidus::pores
