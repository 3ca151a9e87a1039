#pragma once
// The flow terms and their dispatch over dimension, kernel and options, included by
// flow_rates.cpp (baseline instruction set) and flow_rates_avx2.cpp (compiled with AVX2 + FMA).
// Everything here has internal linkage, so the two compilations cannot be mixed by the linker.
#include <cmath>

#include "sph/flow_rates.hpp"
#include "sph/pair_loop.hpp"

namespace solidus::sph {
namespace {

// Terms of the flow equations for the pair loop. Fluid particles gather continuity, momentum
// and the optional terms; boundary particles gather continuity only.
template <int Dim, class Kernel, bool Laminar, DensityDiffusion Diffusion>
struct FlowTerms {
  const Kernel kernel;
  const FlowTermsConfig& cfg;
  const PairView& v;
  FlowRates& out;
  const float h, eta2, support2;

  struct Sums {
    float ax = 0, ay = 0, az = 0, drho = 0, visc_max = 0;
    std::int32_t neighbours = 0;
  };

  FlowTerms(const FlowTermsConfig& c, const PairView& view, FlowRates& rates)
      : kernel(c.h), cfg(c), v(view), out(rates), h(float(c.h)), eta2(float(0.01 * c.h * c.h)),
        support2(float(4.0 * c.h * c.h)) {}

  bool gathers(std::size_t i) const { return v.gathers[i] != 0; }
  Sums begin(std::size_t) const { return {}; }

  void row(std::size_t i, std::uint32_t b, std::uint32_t e, float xi, float yi, float zi,
           Sums& s) const {
    const float* __restrict X = v.x.data();
    const float* __restrict Y = v.y.data();
    const float* __restrict Z = v.z.data();
    const float* __restrict VX = v.vx.data();
    const float* __restrict VY = v.vy.data();
    const float* __restrict VZ = v.vz.data();
    const float* __restrict RHO = v.rho.data();
    const float* __restrict P = v.p_over_rho2.data();
    const float* __restrict M = v.mass.data();
    const float* __restrict C = v.sound_speed.data();
    const float* __restrict FL = v.fluid.data();
    const float vxi = VX[i], vyi = VY[i], vzi = Dim == 3 ? VZ[i] : 0.0f;
    const float rhoi = RHO[i], pi_i = P[i], ci = C[i];
    float ax = 0, ay = 0, az = 0, drho = 0, vmax = s.visc_max;
    std::int32_t count = 0;
    if (FL[i] != 0.0f) {
#pragma omp simd reduction(+ : ax, ay, az, drho, count) reduction(max : vmax)
      for (std::uint32_t j = b; j < e; ++j) {
        const float dx = xi - X[j], dy = yi - Y[j], dz = Dim == 3 ? zi - Z[j] : 0.0f;
        const float r2 = dx * dx + dy * dy + dz * dz;
        const float f = kernel.gradient_factor(std::sqrt(r2));  // 0 beyond the support
        const float dvx = vxi - VX[j], dvy = vyi - VY[j], dvz = Dim == 3 ? vzi - VZ[j] : 0.0f;
        const float vr = dvx * dx + dvy * dy + dvz * dz;
        const float inv_r2eta2 = 1.0f / (r2 + eta2);
        const float rhoj = RHO[j], mj = M[j];
        const float mu = ArtificialViscosity::mu(vr, h * inv_r2eta2);
        const float pi_ij = cfg.artificial.pi(mu, 0.5f * (ci + C[j]), 0.5f * (rhoi + rhoj));
        const float fp = -mj * (pi_i + P[j] + pi_ij) * f;
        float fx = fp * dx, fy = fp * dy, fz = fp * dz;
        const float f_r2 = f * r2 * inv_r2eta2;
        if constexpr (Laminar) {
          const float lf = cfg.laminar.factor(mj, rhoi, rhoj, f_r2);
          fx += lf * dvx;
          fy += lf * dvy;
          fz += lf * dvz;
        }
        ax += fx;
        ay += fy;
        az += fz;
        float d = mj * f * vr;
        if constexpr (Diffusion != DensityDiffusion::none) {
          float drho_ji = rhoj - rhoi;
          if constexpr (Diffusion == DensityDiffusion::fourtakas)
            drho_ji -= cfg.diffusion_term.hydrostatic_difference(dx, dy, dz);
          d += FL[j] * cfg.diffusion_term.rate(drho_ji, mj / rhoj, f_r2);
        }
        drho += d;
        const bool inside = r2 < support2 && r2 > 0.0f;
        count += inside ? 1 : 0;
        const float m = inside ? std::fabs(h * vr * inv_r2eta2) : 0.0f;
        vmax = m > vmax ? m : vmax;
      }
    } else {
#pragma omp simd reduction(+ : drho, count) reduction(max : vmax)
      for (std::uint32_t j = b; j < e; ++j) {
        const float dx = xi - X[j], dy = yi - Y[j], dz = Dim == 3 ? zi - Z[j] : 0.0f;
        const float r2 = dx * dx + dy * dy + dz * dz;
        const float f = kernel.gradient_factor(std::sqrt(r2));
        const float dvx = vxi - VX[j], dvy = vyi - VY[j], dvz = Dim == 3 ? vzi - VZ[j] : 0.0f;
        const float vr = dvx * dx + dvy * dy + dvz * dz;
        drho += M[j] * f * vr;
        const bool inside = r2 < support2 && r2 > 0.0f;
        count += inside ? 1 : 0;
        const float m = inside ? std::fabs(h * vr / (r2 + eta2)) : 0.0f;
        vmax = m > vmax ? m : vmax;
      }
    }
    s.ax += ax;
    s.ay += ay;
    s.az += az;
    s.drho += drho;
    s.visc_max = vmax;
    s.neighbours += count;
  }

  void finish(std::size_t i, const Sums& s) {
    out.ax[i] = s.ax;
    out.ay[i] = s.ay;
    out.az[i] = s.az;
    out.drho[i] = s.drho;
    out.visc_max[i] = s.visc_max;
    out.neighbours[i] = s.neighbours;
  }
};

template <int Dim, class Kernel, bool Laminar, DensityDiffusion Diffusion>
void run(const FlowTermsConfig& c, const CellGrid& g, const CellList& cells, const PairView& v,
         FlowRates& r) {
  FlowTerms<Dim, Kernel, Laminar, Diffusion> terms(c, v, r);
  gather_pairs<Dim>(g, cells, c.cells_per_support, v.x.data(), v.y.data(), v.z.data(), terms);
}

template <int Dim, class Kernel, bool Laminar>
void by_diffusion(const FlowTermsConfig& c, const CellGrid& g, const CellList& cells,
                  const PairView& v, FlowRates& r) {
  switch (c.diffusion) {
    case DensityDiffusion::none: return run<Dim, Kernel, Laminar, DensityDiffusion::none>(c, g, cells, v, r);
    case DensityDiffusion::molteni_colagrossi:
      return run<Dim, Kernel, Laminar, DensityDiffusion::molteni_colagrossi>(c, g, cells, v, r);
    case DensityDiffusion::fourtakas:
      return run<Dim, Kernel, Laminar, DensityDiffusion::fourtakas>(c, g, cells, v, r);
  }
}

template <int Dim, class Kernel>
void by_viscosity(const FlowTermsConfig& c, const CellGrid& g, const CellList& cells,
                  const PairView& v, FlowRates& r) {
  if (c.laminar.nu > 0.0f)
    by_diffusion<Dim, Kernel, true>(c, g, cells, v, r);
  else
    by_diffusion<Dim, Kernel, false>(c, g, cells, v, r);
}

template <int Dim>
void by_kernel(const FlowTermsConfig& c, const CellGrid& g, const CellList& cells,
               const PairView& v, FlowRates& r) {
  if (c.kernel == KernelType::wendland_c2)
    by_viscosity<Dim, WendlandC2<Dim>>(c, g, cells, v, r);
  else
    by_viscosity<Dim, CubicSpline<Dim>>(c, g, cells, v, r);
}

}  // namespace

}  // namespace solidus::sph
