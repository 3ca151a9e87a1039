#include "pores/envelope.hpp"

#include <algorithm>
#include <cmath>

namespace solidus::pores {

namespace {

// Larger than any squared distance inside a box (dims below ~10^5 per axis).
constexpr double far_away = 1e30;

// 1-D lower envelope of parabolas: d[q] = min_p (q - p)^2 + f[p] (Felzenszwalb & Huttenlocher,
// "Distance transforms of sampled functions", Theory of Computing 8 (2012) 415).
void distance_1d(const std::vector<double>& f, std::vector<double>& d, std::vector<int>& v,
                 std::vector<double>& z, int n) {
  int k = 0;
  int first = -1;
  for (int q = 0; q < n; ++q)
    if (f[q] < far_away) { first = q; break; }
  if (first < 0) {
    std::fill(d.begin(), d.begin() + n, far_away);
    return;
  }
  v[0] = first;
  z[0] = -1e300;
  z[1] = 1e300;
  for (int q = first + 1; q < n; ++q) {
    if (!(f[q] < far_away)) continue;
    double s;
    for (;;) {
      const int p = v[k];
      s = ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * (q - p));
      if (s <= z[k] && k > 0) { --k; continue; }
      break;
    }
    if (s <= z[k]) {  // k == 0 and the new parabola dominates everywhere
      v[0] = q;
      z[0] = -1e300;
      z[1] = 1e300;
      continue;
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = 1e300;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double dq = double(q - v[k]);
    d[q] = dq * dq + f[v[k]];
  }
}

// One separable pass along axis `axis` of the squared distance array.
void pass(const VoxelBox& box, std::vector<double>& g, int axis) {
  const std::int64_t nx = box.dims[0], ny = box.dims[1], nz = box.dims[2];
  const std::int64_t n = box.dims[axis];
  const std::int64_t stride = axis == 0 ? 1 : axis == 1 ? nx : nx * ny;
  // Lines: all (a, b) of the two other axes.
  const std::int64_t na = axis == 0 ? ny : nx, nb = axis == 2 ? ny : nz;
#pragma omp parallel
  {
    std::vector<double> f(n), d(n), z(n + 1);
    std::vector<int> v(n);
#pragma omp for schedule(static)
    for (std::int64_t b = 0; b < nb; ++b) {
      for (std::int64_t a = 0; a < na; ++a) {
        std::int64_t start;
        if (axis == 0) start = (b * ny + a) * nx;
        else if (axis == 1) start = b * nx * ny + a;
        else start = b * nx + a;
        for (std::int64_t q = 0; q < n; ++q) f[q] = g[start + q * stride];
        distance_1d(f, d, v, z, int(n));
        for (std::int64_t q = 0; q < n; ++q) g[start + q * stride] = d[q];
      }
    }
  }
}

}  // namespace

std::vector<double> squared_distance_to(const VoxelBox& box, const VoxelMask& target) {
  std::vector<double> g(box.count());
  for (std::size_t c = 0; c < g.size(); ++c) g[c] = target[c] ? 0.0 : far_away;
  for (int axis = 0; axis < 3; ++axis) pass(box, g, axis);
  return g;
}

VoxelMask exterior_of(const VoxelBox& box, const VoxelMask& barrier) {
  const std::int64_t nx = box.dims[0], ny = box.dims[1], nz = box.dims[2];
  VoxelMask outside(box.count(), 0);
  std::vector<std::size_t> stack;
  auto seed = [&](std::int64_t i, std::int64_t j, std::int64_t k) {
    const std::size_t c = box.index(i, j, k);
    if (!barrier[c] && !outside[c]) {
      outside[c] = 1;
      stack.push_back(c);
    }
  };
  for (std::int64_t k = 0; k < nz; ++k)
    for (std::int64_t j = 0; j < ny; ++j)
      for (std::int64_t i = 0; i < nx; ++i)
        if (i == 0 || j == 0 || k == 0 || i == nx - 1 || j == ny - 1 || k == nz - 1) seed(i, j, k);
  while (!stack.empty()) {
    const std::size_t c = stack.back();
    stack.pop_back();
    const auto [i, j, k] = box.local(c);
    if (i > 0) seed(i - 1, j, k);
    if (i < nx - 1) seed(i + 1, j, k);
    if (j > 0) seed(i, j - 1, k);
    if (j < ny - 1) seed(i, j + 1, k);
    if (k > 0) seed(i, j, k - 1);
    if (k < nz - 1) seed(i, j, k + 1);
  }
  return outside;
}

VoxelMask closed_envelope(const VoxelBox& box, const VoxelMask& solid, double radius_voxels) {
  const double r2 = radius_voxels * radius_voxels;
  // Dilation: within the closing radius of a solid voxel.
  const std::vector<double> to_solid = squared_distance_to(box, solid);
  VoxelMask dilated(box.count());
  for (std::size_t c = 0; c < dilated.size(); ++c) dilated[c] = to_solid[c] <= r2 ? 1 : 0;
  // Fill: whatever the outside cannot reach through the dilated set.
  const VoxelMask outside = exterior_of(box, dilated);
  // Erosion of the filled set: farther than the radius from the outside.
  const std::vector<double> to_outside = squared_distance_to(box, outside);
  VoxelMask envelope(box.count());
  for (std::size_t c = 0; c < envelope.size(); ++c)
    envelope[c] = (to_outside[c] > r2 || solid[c]) ? 1 : 0;
  return envelope;
}

}  // namespace solidus::pores
