#pragma once
// The shared part of every pair term, for one instruction-set build (pair_terms/README in
// compose.hpp): the lane count, the vector types, and the geometry of one block of `lanes`
// candidates j against particle i, computed once per block and read by every piece.
// Everything here has internal linkage: each build unit compiles its own copy for its own
// instruction set (see compose.hpp, and tests/sph/isa_objects_share_no_code.sh).
#include <cstdint>

#include "sph/flow_rates.hpp"
#include "sph/simd.hpp"

#ifndef SOLIDUS_SPH_LANES
#error "define SOLIDUS_SPH_LANES (the build unit's lanes per block) before including pair_terms/block.hpp"
#endif

namespace solidus::sph {
namespace {

// Lanes per block: 16 floats for AVX-512, 8 for AVX2, 4 for SSE2 (set by the build unit).
constexpr int lanes = SOLIDUS_SPH_LANES;
// `lanes` floats (and 32-bit integers) per value: simd.hpp.
using VF = float __attribute__((vector_size(4 * lanes)));
using VI = std::int32_t __attribute__((vector_size(4 * lanes)));

/// Particle i's own values that the geometry needs: position and velocity.
struct PairOrigin {
  float x, y, z, vx, vy, vz;
};

/// One block of candidates j = j0 .. j0 + lanes - 1 seen from particle i: what every piece may
/// read. Fields no listed piece reads are never computed (the compiler drops them).
///  - r_ij = (dx, dy, dz), r2 = |r_ij|^2;
///  - inside: -1 where j is a real candidate of the row, within the support and not i itself;
///  - f: the kernel's F(r) with grad_i W_ij = F r_ij (0 outside);
///  - inv_r2eta2 = 1 / (r^2 + eta^2), eta^2 = 0.01 h^2;
///  - f_r2 = F r^2 / (r^2 + eta^2) = (r_ij . grad_i W_ij) / (r^2 + eta^2), the factor of every
///    Laplacian-type term (Morris viscosity, density diffusion, heat conduction);
///  - v_ij = (dvx, dvy, dvz) and vr = v_ij . r_ij.
struct PairBlock {
  VF dx, dy, dz, r2;
  VI inside;
  VF f, inv_r2eta2, f_r2;
  VF dvx, dvy, dvz, vr;
};

/// The kernel and the constants of the geometry, and the block's computation.
template <int Dim, class Kernel>
struct PairGeometry {
  const Kernel kernel;
  const float h, eta2, support2;
  VI lane;  // 0, 1, ..., lanes - 1

  explicit PairGeometry(double h_)
      : kernel(h_), h(float(h_)), eta2(float(0.01 * h_ * h_)), support2(float(4.0 * h_ * h_)) {
    for (int l = 0; l < lanes; ++l) lane[l] = l;
  }

  static PairOrigin origin(const PairView& v, std::size_t i, float xi, float yi, float zi) {
    return {xi, yi, zi, v.vx[i], v.vy[i], Dim == 3 ? v.vz[i] : 0.0f};
  }

  /// The block at j of the row [b, e) of `src` (lanes past e are masked off: `inside` is 0).
  [[gnu::always_inline]] PairBlock block(const PairOrigin& o, const PairView& src, std::size_t j,
                                         std::uint32_t e) const {
    using simd::load;
    PairBlock g;
    g.dx = o.x - load<VF>(src.x.data() + j);
    g.dy = o.y - load<VF>(src.y.data() + j);
    g.dz = Dim == 3 ? o.z - load<VF>(src.z.data() + j) : VF{};
    g.r2 = g.dx * g.dx + g.dy * g.dy + g.dz * g.dz;
    g.inside = (lane < int(e - j)) & (g.r2 < support2) & (g.r2 > 0.0f);
    g.f = g.inside ? kernel.gradient_factor(simd::sqrt(g.r2)) : VF{};
    g.dvx = o.vx - load<VF>(src.vx.data() + j);
    g.dvy = o.vy - load<VF>(src.vy.data() + j);
    g.dvz = Dim == 3 ? o.vz - load<VF>(src.vz.data() + j) : VF{};
    g.vr = g.dvx * g.dx + g.dvy * g.dy + g.dvz * g.dz;
    g.inv_r2eta2 = 1.0f / (g.r2 + eta2);
    g.f_r2 = g.f * g.r2 * g.inv_r2eta2;
    return g;
  }
};

/// The sum of a vector's lanes in lane order (the same order for any thread count).
[[gnu::always_inline]] inline float lane_sum(VF s) {
  float t = 0.0f;
  for (int l = 0; l < lanes; ++l) t += s[l];
  return t;
}

}  // namespace
}  // namespace solidus::sph
