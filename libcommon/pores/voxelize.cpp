#include "pores/voxelize.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

#include "core/error.hpp"
#include "sph/kernels.hpp"

namespace solidus::pores {

namespace {

// The SPH stage's kernel (libcommon/sph/kernels.hpp), so that the particle volumes are summed
// the way the flow saw them. Its support is 2h.
using Kernel = sph::WendlandC2<3>;

double max_support(const particles::ParticleSet& p) {
  double hmax = 0.0;
  for (double h : p.smoothing_length) hmax = std::max(hmax, h);
  return 2.0 * hmax;
}

}  // namespace

double particle_spacing(const particles::ParticleSet& p) {
  if (p.size() == 0) throw InputError("particle set is empty: no particle spacing");
  std::vector<double> s(p.size());
  for (std::size_t j = 0; j < p.size(); ++j) s[j] = std::cbrt(p.mass[j] / p.density[j]);
  auto mid = s.begin() + static_cast<std::ptrdiff_t>(s.size() / 2);
  std::nth_element(s.begin(), mid, s.end());
  return *mid;
}

VoxelBox box_around(const particles::ParticleSet& p, const VoxelizeOptions& options) {
  if (p.size() == 0) throw InputError("particle set is empty: nothing to voxelise");
  if (!(options.voxel_size > 0.0)) throw InputError("--voxel-size: expected a positive length in m");
  const double r = max_support(p);
  double lo[3] = {p.x[0], p.y[0], p.z[0]}, hi[3] = {p.x[0], p.y[0], p.z[0]};
  for (std::size_t j = 0; j < p.size(); ++j) {
    const double q[3] = {p.x[j], p.y[j], p.z[j]};
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], q[d]);
      hi[d] = std::max(hi[d], q[d]);
    }
  }
  // Every bound in double first: a voxel size or margin far out of range must be refused by the
  // size check below, not overflow the integer cast (undefined behaviour).
  double first[3], last[3], total = 1.0, bare = 1.0;
  for (int d = 0; d < 3; ++d) {
    const double a = std::floor((lo[d] - r) / options.voxel_size), b = std::ceil((hi[d] + r) / options.voxel_size);
    first[d] = a - options.margin;
    last[d] = b + options.margin;
    total *= last[d] - first[d] + 1.0;
    bare *= b - a + 1.0;
  }
  const auto gib = [](double voxels) { return voxels * peak_bytes_per_voxel / double(1ull << 30); };
  if (!(bare <= options.max_voxels)) {
    std::ostringstream msg;
    msg.precision(4);
    msg << "--voxel-size " << options.voxel_size << " m: the particles' box (their kernel supports) needs "
        << bare << " voxels, above the limit of " << options.max_voxels << " (about " << gib(options.max_voxels)
        << " GiB); choose a larger voxel size";
    throw InputError(msg.str());
  }
  if (!(total <= options.max_voxels)) {
    std::ostringstream msg;
    msg.precision(4);
    msg << "--closing-radius: its margin of " << options.margin << " voxels (" << options.margin * options.voxel_size
        << " m) around the particles makes a box of "
        << total << " voxels (--voxel-size " << options.voxel_size << " m), above the limit of "
        << options.max_voxels << " (about " << gib(options.max_voxels)
        << " GiB); choose a smaller closing radius";
    throw InputError(msg.str());
  }
  // OpenVDB's voxel coordinates are 32-bit, and voxel (0,0,0) sits at the origin.
  for (int d = 0; d < 3; ++d)
    if (!(first[d] > -2147483648.0 && last[d] < 2147483647.0)) {
      std::ostringstream msg;
      msg << "--voxel-size " << options.voxel_size << " m: the particles lie up to "
          << std::max(-first[d], last[d]) << " voxels from the origin, beyond OpenVDB's 32-bit voxel coordinates";
      throw InputError(msg.str());
    }
  VoxelBox box;
  box.voxel_size = options.voxel_size;
  for (int d = 0; d < 3; ++d) {
    box.origin[d] = static_cast<std::int64_t>(first[d]);
    box.dims[d] = static_cast<std::int64_t>(last[d] - first[d]) + 1;
  }
  return box;
}

KernelFields voxelize(const particles::ParticleSet& p, const std::vector<double>* solid_fraction,
                      const VoxelizeOptions& options, const ParticleScalars* extra) {
  KernelFields out;
  out.box = box_around(p, options);
  const VoxelBox& box = out.box;
  const std::size_t n = p.size();
  const bool with_fs = solid_fraction != nullptr;
  if (with_fs && solid_fraction->size() != n)
    throw InputError("solid_fraction: expected one value per particle");

  // Particles in z order (ties by index): a slab of z-layers then reads one contiguous range,
  // and every voxel meets its particles in this order, whichever thread owns the slab.
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p.z[a] < p.z[b]; });
  std::vector<double> zs(n);
  for (std::size_t k = 0; k < n; ++k) zs[k] = p.z[order[k]];
  const double rmax = max_support(p);

  const std::size_t cells = box.count();
  out.volume_fraction.assign(cells, 0.0f);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  out.temperature.assign(cells, nan);
  out.density.assign(cells, nan);
  if (with_fs) out.solid_fraction.assign(cells, nan);
  std::vector<const std::vector<double>*> extra_in;
  std::vector<std::vector<float>*> extra_out;
  if (extra != nullptr)
    for (const auto& [name, e] : *extra) {
      if (e.values.size() != n) throw InputError(name + ": expected one value per particle");
      auto& o = out.extra[name];
      o.unit = e.unit;
      o.values.assign(cells, nan);
      extra_in.push_back(&e.values);
      extra_out.push_back(&o.values);
    }
  const std::size_t ne = extra_in.size();

  const std::int64_t nx = box.dims[0], ny = box.dims[1], nz = box.dims[2];
  const double vs = box.voxel_size;
  constexpr std::int64_t slab = 4;  // z-layers per work item
  const std::int64_t slabs = (nz + slab - 1) / slab;

#pragma omp parallel for schedule(dynamic, 1)
  for (std::int64_t s = 0; s < slabs; ++s) {
    const std::int64_t k0 = s * slab, k1 = std::min(nz, k0 + slab);
    const std::size_t layer = static_cast<std::size_t>(nx * ny);
    const std::size_t m = layer * static_cast<std::size_t>(k1 - k0);
    std::vector<double> phi(m, 0.0), ft(m, 0.0), fr(m, 0.0), ff(with_fs ? m : 0, 0.0);
    std::vector<double> ew(ne * m, 0.0), ev(ne * m, 0.0);  // per extra: weight and weighted sums
    const double zc0 = double(box.origin[2] + k0) * vs, zc1 = double(box.origin[2] + k1 - 1) * vs;
    auto first = std::lower_bound(zs.begin(), zs.end(), zc0 - rmax) - zs.begin();
    auto last = std::upper_bound(zs.begin(), zs.end(), zc1 + rmax) - zs.begin();
    for (auto q = first; q < last; ++q) {
      const std::size_t j = order[static_cast<std::size_t>(q)];
      const double h = p.smoothing_length[j];
      const Kernel kernel(h);
      const double r = kernel.support(), r2max = r * r;
      const double vol = p.mass[j] / p.density[j];
      const double px = p.x[j], py = p.y[j], pz = p.z[j];
      const auto lo = [&](double c, int d) {
        return std::max<std::int64_t>(0, std::int64_t(std::ceil((c - r) / vs)) - box.origin[d]);
      };
      const auto hi = [&](double c, int d, std::int64_t cap) {
        return std::min<std::int64_t>(cap - 1, std::int64_t(std::floor((c + r) / vs)) - box.origin[d]);
      };
      const std::int64_t i0 = lo(px, 0), i1 = hi(px, 0, nx);
      const std::int64_t j0 = lo(py, 1), j1 = hi(py, 1, ny);
      const std::int64_t kk0 = std::max(k0, lo(pz, 2)), kk1 = std::min(k1 - 1, hi(pz, 2, nz));
      const double tj = p.temperature[j], rj = p.density[j];
      const double fj = with_fs ? (*solid_fraction)[j] : 0.0;
      for (std::int64_t k = kk0; k <= kk1; ++k) {
        const double dz = double(box.origin[2] + k) * vs - pz;
        for (std::int64_t jj = j0; jj <= j1; ++jj) {
          const double dy = double(box.origin[1] + jj) * vs - py;
          const double d2yz = dy * dy + dz * dz;
          if (d2yz >= r2max) continue;
          const std::size_t row = static_cast<std::size_t>(((k - k0) * ny + jj) * nx);
          // Only the chord of the support sphere on this row of voxels.
          const double half = std::sqrt(r2max - d2yz);
          const std::int64_t ia = std::max(i0, std::int64_t(std::ceil((px - half) / vs)) - box.origin[0]);
          const std::int64_t ib = std::min(i1, std::int64_t(std::floor((px + half) / vs)) - box.origin[0]);
          for (std::int64_t i = ia; i <= ib; ++i) {
            const double dx = double(box.origin[0] + i) * vs - px;
            const double r2 = dx * dx + d2yz;
            if (r2 >= r2max) continue;
            const double w = vol * double(kernel.value(float(std::sqrt(r2))));
            const std::size_t c = row + static_cast<std::size_t>(i);
            phi[c] += w;
            ft[c] += w * tj;
            fr[c] += w * rj;
            if (with_fs) ff[c] += w * fj;
            for (std::size_t e = 0; e < ne; ++e) {
              const double v = (*extra_in[e])[j];
              if (std::isnan(v)) continue;
              ew[e * m + c] += w;
              ev[e * m + c] += w * v;
            }
          }
        }
      }
    }
    const std::size_t base = layer * static_cast<std::size_t>(k0);
    for (std::size_t c = 0; c < m; ++c) {
      if (phi[c] <= 0.0) continue;
      out.volume_fraction[base + c] = float(phi[c]);
      out.temperature[base + c] = float(ft[c] / phi[c]);
      out.density[base + c] = float(fr[c] / phi[c]);
      if (with_fs) out.solid_fraction[base + c] = float(ff[c] / phi[c]);
      for (std::size_t e = 0; e < ne; ++e)
        if (ew[e * m + c] > 0.0) (*extra_out[e])[base + c] = float(ev[e * m + c] / ew[e * m + c]);
    }
  }
  return out;
}

}  // namespace solidus::pores
