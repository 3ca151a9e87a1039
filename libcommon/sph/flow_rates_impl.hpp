#pragma once
// The flow terms and their dispatch over dimension, kernel and options, included by
// flow_rates.cpp (baseline instruction set, 4 lanes), flow_rates_avx2.cpp (AVX2 + FMA, 8 lanes)
// and flow_rates_avx512.cpp (AVX-512, 16 lanes). Everything here has internal linkage, so the
// compilations cannot be mixed by the linker; and whatever it calls from other headers must be
// inlined, not emitted as a shared (weak) copy the linker might keep for the whole program
// (which would then run AVX-512 code everywhere): the test SphBuild.InstructionSetObjectsShareNoCode
// checks the AVX2 and AVX-512 objects for weak symbols. Errors are thrown in flow_rates.cpp.
#include <cmath>

#include "sph/flow_rates.hpp"
#include "sph/pair_loop.hpp"
#include "sph/simd.hpp"

namespace solidus::sph {

// The entry points of the AVX2 and AVX-512 builds (flow_rates_avx2.cpp, flow_rates_avx512.cpp),
// called by compute_flow_rates() in flow_rates.cpp.
void compute_flow_rates_avx2(const FlowTermsConfig&, const CellList&, const PairView&, const Movers&, FlowRates&);
void compute_flow_rates_avx512(const FlowTermsConfig&, const CellList&, const PairView&, const Movers&, FlowRates&);

namespace {

// Lanes per block of the pair loop: each translation unit that includes this file defines
// SOLIDUS_SPH_LANES for its instruction set (16 floats for AVX-512, 8 for AVX2, 4 for SSE2).
#ifndef SOLIDUS_SPH_LANES
#error "define SOLIDUS_SPH_LANES before including flow_rates_impl.hpp"
#endif
constexpr int lanes = SOLIDUS_SPH_LANES;
// `lanes` floats (and 32-bit integers) per value: simd.hpp.
using VF = float __attribute__((vector_size(4 * lanes)));
using VI = std::int32_t __attribute__((vector_size(4 * lanes)));

// Terms of the flow equations for the pair loop. Fluid particles gather continuity, momentum
// and the optional terms; boundary particles gather continuity only, and those at rest only
// from the movers (flow_rates.hpp).
//
// A row of cells [b, e) holds about 53 candidates in 3D with cells of side 2h (11 with cells of
// side h): a vector loop with a scalar remainder would spend much of its time in the remainder.
// So the row is taken in blocks of exactly `lanes` candidates, one vector each (simd.hpp), the
// last block reaching past e into the next particles of the cell order (PairView is padded at
// its end) with those lanes masked off.
// Each lane keeps its own partial sums across all rows of a particle, added in lane order at
// the end: the summation order depends only on the cell order, never on the thread count.
template <int Dim, class Kernel, bool Laminar, DensityDiffusion Diffusion>
struct FlowTerms {
  const Kernel kernel;
  const FlowTermsConfig& cfg;
  const PairView& v;
  const PairView& movers;
  FlowRates& out;
  const float h, eta2, support2;
  VI lane;  // 0, 1, ..., lanes - 1

  struct Sums {
    VF ax{}, ay{}, az{}, drho{}, vmax{};
    VI count{};
  };

  FlowTerms(const FlowTermsConfig& c, const PairView& view, const PairView& mover_view, FlowRates& rates)
      : kernel(c.h), cfg(c), v(view), movers(mover_view), out(rates), h(float(c.h)), eta2(float(0.01 * c.h * c.h)),
        support2(float(4.0 * c.h * c.h)) {
    for (int l = 0; l < lanes; ++l) lane[l] = l;
  }

  bool gathers(std::size_t i) const { return v.gathers[i] != 0; }
  // A wall particle at rest: its terms with every other particle at rest vanish.
  bool from_subset(std::size_t i) const { return !v.moves(i); }
  Sums begin(std::size_t) const { return {}; }

  void row(std::size_t i, std::uint32_t b, std::uint32_t e, float xi, float yi, float zi, bool subset,
           Sums& s) const {
    // The walls' viscosity factor is the same for every pair: chosen once per row, so that at
    // the usual factor 1 the loop carries neither its branch nor its multiply.
    if (cfg.artificial.wall_factor == 1.0f)
      row_of<false>(i, b, e, xi, yi, zi, subset, s);
    else
      row_of<true>(i, b, e, xi, yi, zi, subset, s);
  }

  template <bool ScaledWalls>
  void row_of(std::size_t i, std::uint32_t b, std::uint32_t e, float xi, float yi, float zi, bool subset,
              Sums& s) const {
    using simd::load;
    const PairView& src = subset ? movers : v;  // where the row's particles j are
    const float* X = src.x.data();
    const float* Y = src.y.data();
    const float* Z = src.z.data();
    const float* VX = src.vx.data();
    const float* VY = src.vy.data();
    const float* VZ = src.vz.data();
    const float* RHO = src.rho.data();
    const float* P = src.p_over_rho2.data();
    const float* M = src.mass.data();
    const float* C = src.sound_speed.data();
    const float* FL = src.fluid.data();
    const float vxi = v.vx[i], vyi = v.vy[i], vzi = Dim == 3 ? v.vz[i] : 0.0f;
    const float rhoi = v.rho[i], pi_i = v.p_over_rho2[i], ci = v.sound_speed[i];
    const bool fluid_i = v.fluid[i] != 0.0f;
    const float wall_factor = cfg.artificial.wall_factor;
    for (std::size_t j = b; j < e; j += lanes) {
      const VF dx = xi - load<VF>(X + j), dy = yi - load<VF>(Y + j);
      const VF dz = Dim == 3 ? zi - load<VF>(Z + j) : VF{};
      const VF r2 = dx * dx + dy * dy + dz * dz;
      const VI inside = (lane < int(e - j)) & (r2 < support2) & (r2 > 0.0f);
      const VF f = inside ? kernel.gradient_factor(simd::sqrt(r2)) : VF{};
      const VF dvx = vxi - load<VF>(VX + j), dvy = vyi - load<VF>(VY + j);
      const VF dvz = Dim == 3 ? vzi - load<VF>(VZ + j) : VF{};
      const VF vr = dvx * dx + dvy * dy + dvz * dz;
      const VF inv_r2eta2 = 1.0f / (r2 + eta2);
      const VF mj = load<VF>(M + j);
      s.drho += mj * f * vr;
      s.count -= inside;  // a true lane is -1
      const VF m = inside ? simd::abs(h * vr * inv_r2eta2) : VF{};
      s.vmax = m > s.vmax ? m : s.vmax;
      if (!fluid_i) continue;  // dynamic boundary particles: continuity only
      const VF rhoj = load<VF>(RHO + j);
      const VF mu = ArtificialViscosity::mu(vr, h * inv_r2eta2);
      VF pi_ij = cfg.artificial.pi(mu, 0.5f * (ci + load<VF>(C + j)), 0.5f * (rhoi + rhoj));
      if constexpr (ScaledWalls) {
        const VF fluid_j = load<VF>(FL + j);
        pi_ij *= fluid_j + (1.0f - fluid_j) * wall_factor;
      }
      const VF fp = -mj * (pi_i + load<VF>(P + j) + pi_ij) * f;
      VF fx = fp * dx, fy = fp * dy, fz = fp * dz;
      const VF f_r2 = f * r2 * inv_r2eta2;
      if constexpr (Laminar) {
        const VF lf = cfg.laminar.factor(mj, rhoi, rhoj, f_r2);
        fx += lf * dvx;
        fy += lf * dvy;
        fz += lf * dvz;
      }
      s.ax += fx;
      s.ay += fy;
      s.az += fz;
      if constexpr (Diffusion != DensityDiffusion::none) {
        VF drho_ji = rhoj - rhoi;
        if constexpr (Diffusion == DensityDiffusion::fourtakas)
          drho_ji -= cfg.diffusion_term.hydrostatic_difference(dx, dy, dz);
        // Selected, not multiplied by f = 0: the power law can be NaN for a masked lane.
        const VF dd = load<VF>(FL + j) * cfg.diffusion_term.rate(drho_ji, mj / rhoj, f_r2);
        s.drho += inside ? dd : VF{};
      }
    }
  }

  void finish(std::size_t i, const Sums& s) {
    float ax = 0, ay = 0, az = 0, drho = 0, vmax = 0;
    std::int32_t count = 0;
    for (int l = 0; l < lanes; ++l) {
      ax += s.ax[l];
      ay += s.ay[l];
      az += s.az[l];
      drho += s.drho[l];
      vmax = s.vmax[l] > vmax ? s.vmax[l] : vmax;
      count += s.count[l];
    }
    out.ax[i] = ax;
    out.ay[i] = ay;
    out.az[i] = az;
    out.drho[i] = drho;
    out.visc_max[i] = vmax;
    out.neighbours[i] = count;
  }
};

template <int Dim, class Kernel, bool Laminar, DensityDiffusion Diffusion>
void run(const FlowTermsConfig& c, const CellList& cells, const PairView& v, const Movers& mv,
         FlowRates& r) {
  FlowTerms<Dim, Kernel, Laminar, Diffusion> terms(c, v, mv.view, r);
  gather_pairs<Dim>(cells, mv.start.data(), c.cells_per_support, v.x.data(), v.y.data(), v.z.data(), terms);
}

template <int Dim, class Kernel, bool Laminar>
void by_diffusion(const FlowTermsConfig& c, const CellList& cells, const PairView& v, const Movers& mv,
                  FlowRates& r) {
  switch (c.diffusion) {
    case DensityDiffusion::none: return run<Dim, Kernel, Laminar, DensityDiffusion::none>(c, cells, v, mv, r);
    case DensityDiffusion::molteni_colagrossi:
      return run<Dim, Kernel, Laminar, DensityDiffusion::molteni_colagrossi>(c, cells, v, mv, r);
    case DensityDiffusion::fourtakas:
      return run<Dim, Kernel, Laminar, DensityDiffusion::fourtakas>(c, cells, v, mv, r);
  }
}

template <int Dim, class Kernel>
void by_viscosity(const FlowTermsConfig& c, const CellList& cells, const PairView& v, const Movers& mv,
                  FlowRates& r) {
  if (c.laminar.nu > 0.0f)
    by_diffusion<Dim, Kernel, true>(c, cells, v, mv, r);
  else
    by_diffusion<Dim, Kernel, false>(c, cells, v, mv, r);
}

template <int Dim>
void by_kernel(const FlowTermsConfig& c, const CellList& cells, const PairView& v, const Movers& mv,
               FlowRates& r) {
  if (c.kernel == KernelType::wendland_c2)
    by_viscosity<Dim, WendlandC2<Dim>>(c, cells, v, mv, r);
  else
    by_viscosity<Dim, CubicSpline<Dim>>(c, cells, v, mv, r);
}

// The entry point of this build: dispatch over dimension, kernel and options.
void compute_in_this_build(const FlowTermsConfig& c, const CellList& cells, const PairView& v, const Movers& mv,
                           FlowRates& r) {
  if (c.dim == 2)
    by_kernel<2>(c, cells, v, mv, r);
  else
    by_kernel<3>(c, cells, v, mv, r);
}

}  // namespace

}  // namespace solidus::sph
