// The pair loop (every build this processor runs: baseline SSE2, AVX2, AVX-512) against a
// direct double-precision sum over all particle pairs of the equations as written in
// flow_rates.hpp, viscosity.hpp and density_diffusion.hpp: continuity (seed Eq. 4), momentum
// with Monaghan's artificial viscosity (Eq. 5), the Morris laminar term with a uniform or a
// per-particle viscosity (mu = rho nu varying 1000-fold), Molteni-Colagrossi and Fourtakas
// density diffusion; with the kernels' gradients written out from their
// definitions here (not taken from kernels.hpp). Jittered lattice, random velocities and
// densities, a layer of boundary particles (continuity only), 2D and 3D, both kernels.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <tuple>

#include "sph/eos.hpp"
#include "sph/flow_rates.hpp"

using namespace solidus::sph;

namespace {

struct Reference {
  std::vector<double> ax, ay, az, drho, visc_max;
  std::vector<double> scale_a, scale_d;  // sum of |terms|: the size of the rounding error
  std::vector<int> neighbours;
};

double gradient_factor(KernelType k, int dim, double r, double h) {
  const double q = r / h, pi = std::numbers::pi;
  if (q >= 2.0) return 0.0;
  if (k == KernelType::wendland_c2) {
    // W = a (1 - q/2)^4 (2q + 1): dW/dr = -5 a q (1 - q/2)^3 / h, divided by r.
    const double a = dim == 2 ? 7.0 / (4.0 * pi * h * h) : 21.0 / (16.0 * pi * h * h * h);
    return -5.0 * a * std::pow(1.0 - 0.5 * q, 3) / (h * h);
  }
  // W = a (1 - 1.5 q^2 + 0.75 q^3), a (2 - q)^3 / 4.
  const double a = dim == 2 ? 10.0 / (7.0 * pi * h * h) : 1.0 / (pi * h * h * h);
  const double dwdq = q < 1.0 ? a * (-3.0 * q + 2.25 * q * q) : -0.75 * a * (2.0 - q) * (2.0 - q);
  return dwdq / (h * r);
}

struct Scene {
  int dim = 3;
  std::size_t n = 0;
  std::vector<double> x, y, z, vx, vy, vz, rho, p, c, m, nu;
  std::vector<bool> fluid;
};

enum class Laminar { off, uniform, varying };

// nu: 1e-2 m^2/s (large enough to matter against the pressure term), or that times 10^(+-1.5).
Scene make_scene(int dim, double dp, unsigned seed, const TaitEos& eos, Laminar laminar) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Scene s;
  s.dim = dim;
  const int nx = dim == 3 ? 12 : 30, nz = dim == 3 ? 12 : 1;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < nx; ++j)
      for (int i = 0; i < nx; ++i) {
        // A float-exact value for every input: the loop and the reference see the same numbers.
        auto f = [](double v) { return double(float(v)); };
        s.x.push_back(f((i + 0.5 + 0.2 * u(gen)) * dp));
        s.y.push_back(f((j + 0.5 + 0.2 * u(gen)) * dp));
        s.z.push_back(dim == 3 ? f((k + 0.5 + 0.2 * u(gen)) * dp) : 0.0);
        // The bottom two layers are boundary particles, at rest but for a moving strip (i < 4,
        // as a wall under prescribed motion): walls at rest gather from the fluid and the strip
        // only, whose terms with other walls at rest vanish; the reference sums over all.
        const bool fluid = j >= 2, moving = !fluid && i < 4;
        s.fluid.push_back(fluid);
        s.vx.push_back(fluid || moving ? f(u(gen)) : 0.0);
        s.vy.push_back(fluid || moving ? f(u(gen)) : 0.0);
        s.vz.push_back((fluid || moving) && dim == 3 ? f(u(gen)) : 0.0);
        const double rho = f(eos.rho_ref * (1.0 + 0.01 * u(gen)));
        s.rho.push_back(rho);
        s.p.push_back(f(eos.pressure(rho) / (rho * rho)));
        s.c.push_back(f(eos.sound_speed(rho)));
        s.m.push_back(f(eos.rho_ref * std::pow(dp, dim)));
        const double spread = laminar == Laminar::varying ? std::pow(10.0, 1.5 * u(gen)) : 1.0;
        s.nu.push_back(laminar == Laminar::off ? 0.0 : f(1.0e-2 * spread));
      }
  s.n = s.x.size();
  return s;
}

Reference reference(const Scene& s, const FlowTermsConfig& cfg, const TaitEos& eos) {
  const double h = cfg.h, eta2 = 0.01 * h * h, alpha = cfg.artificial.alpha;
  Reference r;
  for (auto* v : {&r.ax, &r.ay, &r.az, &r.drho, &r.visc_max, &r.scale_a, &r.scale_d}) v->assign(s.n, 0.0);
  r.neighbours.assign(s.n, 0);
  for (std::size_t i = 0; i < s.n; ++i)
    for (std::size_t j = 0; j < s.n; ++j) {
      const double dx = s.x[i] - s.x[j], dy = s.y[i] - s.y[j], dz = s.z[i] - s.z[j];
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (i == j || r2 >= 4.0 * h * h) continue;
      const double F = gradient_factor(cfg.kernel, s.dim, std::sqrt(r2), h);
      const double dvx = s.vx[i] - s.vx[j], dvy = s.vy[i] - s.vy[j], dvz = s.vz[i] - s.vz[j];
      const double vr = dvx * dx + dvy * dy + dvz * dz;
      // Counted as the loop gathers them: a wall particle at rest skips the others at rest.
      const auto at_rest = [&](std::size_t k) { return !s.fluid[k] && s.vx[k] == 0.0 && s.vy[k] == 0.0 && s.vz[k] == 0.0; };
      if (!(at_rest(i) && at_rest(j))) ++r.neighbours[i];
      r.visc_max[i] = std::max(r.visc_max[i], std::fabs(h * vr / (r2 + eta2)));
      double d = s.m[j] * vr * F;  // continuity, Eq. 4
      r.scale_d[i] += std::fabs(d);
      if (s.fluid[i]) {
        const double mu = vr < 0.0 ? h * vr / (r2 + eta2) : 0.0;
        const double pi_ij = -alpha * 0.5 * (s.c[i] + s.c[j]) * mu / (0.5 * (s.rho[i] + s.rho[j])) *
                             (s.fluid[j] ? 1.0 : double(cfg.artificial.wall_factor));
        const double fp = -s.m[j] * (s.p[i] + s.p[j] + pi_ij) * F;  // momentum, Eq. 5
        double fx = fp * dx, fy = fp * dy, fz = fp * dz;
        if (s.nu[i] > 0.0 || s.nu[j] > 0.0) {  // Morris et al. (1997), mu = rho nu
          const double mu_i = s.rho[i] * s.nu[i], mu_j = s.rho[j] * s.nu[j];
          const double l = s.m[j] * (mu_i + mu_j) / (s.rho[i] * s.rho[j]) * F * r2 / (r2 + eta2);
          fx += l * dvx, fy += l * dvy, fz += l * dvz;
        }
        r.ax[i] += fx, r.ay[i] += fy, r.az[i] += fz;
        r.scale_a[i] += std::fabs(fx) + std::fabs(fy) + std::fabs(fz);
        if (cfg.diffusion != DensityDiffusion::none && s.fluid[j]) {
          double drho_ji = s.rho[j] - s.rho[i];
          if (cfg.diffusion == DensityDiffusion::fourtakas) {
            const double g_dot_rji = -(cfg.diffusion_term.gx * dx + cfg.diffusion_term.gy * dy + cfg.diffusion_term.gz * dz);
            drho_ji -= eos.rho_ref * (std::pow(1.0 + eos.rho_ref / eos.b() * g_dot_rji, 1.0 / 7.0) - 1.0);
          }
          // 2 delta h c0 (rho_j - rho_i) (r_ji . grad_i W) / (r^2 + eta^2) m_j / rho_j, r_ji . grad_i W = -F r^2.
          const double dd = double(cfg.diffusion_term.coefficient) * drho_ji * (-F * r2) / (r2 + eta2) * s.m[j] / s.rho[j];
          d += dd;
          r.scale_d[i] += std::fabs(dd);
        }
      }
      r.drho[i] += d;
    }
  return r;
}

using Case = std::tuple<int, KernelType, DensityDiffusion, Laminar>;  // dim, kernel, diffusion, laminar

class SphFlowRates : public ::testing::TestWithParam<Case> {};

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  const int dim = std::get<0>(info.param);
  const KernelType kernel = std::get<1>(info.param);
  const DensityDiffusion diffusion = std::get<2>(info.param);
  return std::to_string(dim) + "d_" + (kernel == KernelType::wendland_c2 ? "wendland" : "cubic") + "_" +
         (diffusion == DensityDiffusion::none ? "nodiffusion" : to_string(diffusion)) +
         (std::get<3>(info.param) == Laminar::uniform   ? "_laminar"
          : std::get<3>(info.param) == Laminar::varying ? "_laminarvarying"
                                                        : "");
}

TEST_P(SphFlowRates, EveryBuildMatchesTheDirectSum) {
  const auto [dim, kernel, diffusion, laminar] = GetParam();
  const double dp = 0.01, h = 1.3 * dp;
  TaitEos eos;
  eos.rho_ref = 1000.0;
  eos.c0 = 20.0;
  const Scene s = make_scene(dim, dp, 11, eos, laminar);
  FlowTermsConfig cfg;
  cfg.dim = dim;
  cfg.kernel = kernel;
  cfg.h = h;
  cfg.artificial.alpha = 0.1f;
  cfg.diffusion = diffusion;
  cfg.diffusion_term.coefficient = float(2.0 * 0.1 * h * eos.c0);
  const double g[3] = {0.0, dim == 2 ? -9.81 : 0.0, dim == 3 ? -9.81 : 0.0};
  cfg.diffusion_term.set_hydrostatic(eos.rho_ref, eos.b(), eos.gamma, g, 2.0 * h);
  // The laminar cases also scale the artificial viscosity with the walls, so that both of the
  // loop's paths (factor 1, and any other) meet the direct sum.
  if (laminar != Laminar::off) cfg.artificial.wall_factor = 0.25f;
  const Reference ref = reference(s, cfg, eos);

  ParticleArrays p;
  p.resize(s.n);
  for (std::size_t i = 0; i < s.n; ++i) p.x[i] = s.x[i], p.y[i] = s.y[i], p.z[i] = s.z[i];
  Box domain;
  domain.lo = {-0.05, -0.05, dim == 3 ? -0.05 : 0.0};
  domain.hi = {0.4, 0.4, dim == 3 ? 0.2 : 0.0};
  const CellGrid grid(domain, 2.0 * h / cfg.cells_per_support, dim);
  CellList cells;
  cells.build(p, grid);
  PairView view;
  view.resize(s.n);
  for (std::size_t k = 0; k < s.n; ++k) {
    const std::uint32_t i = cells.order[k];
    view.x[k] = float(s.x[i] - domain.lo[0]);
    view.y[k] = float(s.y[i] - domain.lo[1]);
    view.z[k] = float(s.z[i] - domain.lo[2]);
    view.vx[k] = float(s.vx[i]), view.vy[k] = float(s.vy[i]), view.vz[k] = float(s.vz[i]);
    view.rho[k] = float(s.rho[i]), view.p_over_rho2[k] = float(s.p[i]);
    view.sound_speed[k] = float(s.c[i]), view.mass[k] = float(s.m[i]);
    view.fluid[k] = s.fluid[i] ? 1.0f : 0.0f;
    view.nu[k] = float(s.nu[i]);
  }
  Movers movers;
  int builds = 0;
  double worst = 0.0;  // largest error as a fraction of its bound
  for (const PairLoopBuild b : {PairLoopBuild::baseline, PairLoopBuild::avx2, PairLoopBuild::avx512}) {
    if (!pair_loop_build_supported(b)) continue;
    ++builds;
    FlowRates rates;
    cfg.build = b;
    compute_flow_rates(cfg, cells, view, rates, movers);
    int count_mismatches = 0;
    for (std::size_t k = 0; k < s.n; ++k) {
      const std::uint32_t i = cells.order[k];
      SCOPED_TRACE("build " + to_string(b) + ", particle " + std::to_string(i));
      // Float terms and sums: each term carries a few float epsilons (1.2e-7) of rounding,
      // amplified near the support's edge where (1 - q/2) cancels; the bound is 1e-5 of the
      // sum of |terms| (measured worst: see RecordProperty). A wrong or missing term is off by
      // 1e-2 of it or more.
      const double ta = 1e-5 * ref.scale_a[i] + 1e-12, td = 1e-5 * ref.scale_d[i] + 1e-12;
      if (s.fluid[i])
        worst = std::max({worst, std::fabs(rates.ax[k] - ref.ax[i]) / ta, std::fabs(rates.ay[k] - ref.ay[i]) / ta,
                          std::fabs(rates.az[k] - ref.az[i]) / ta});
      worst = std::max(worst, std::fabs(rates.drho[k] - ref.drho[i]) / td);
      if (s.fluid[i]) {
        ASSERT_NEAR(rates.ax[k], ref.ax[i], ta);
        ASSERT_NEAR(rates.ay[k], ref.ay[i], ta);
        ASSERT_NEAR(rates.az[k], ref.az[i], ta);
      } else {
        ASSERT_EQ(rates.ax[k], 0.0f);
        ASSERT_EQ(rates.ay[k], 0.0f);
        ASSERT_EQ(rates.az[k], 0.0f);
      }
      ASSERT_NEAR(rates.drho[k], ref.drho[i], td);
      ASSERT_NEAR(rates.visc_max[k], ref.visc_max[i], 1e-5 * ref.visc_max[i] + 1e-9);
      // A pair at r = 2h within float rounding may be counted differently.
      ASSERT_LE(std::abs(rates.neighbours[k] - ref.neighbours[i]), 1);
      count_mismatches += rates.neighbours[k] != ref.neighbours[i];
    }
    EXPECT_LE(count_mismatches, 3);
  }
  EXPECT_GE(builds, 1);
  RecordProperty("builds", builds);
  RecordProperty("worst_error_over_bound", std::to_string(worst));
  std::printf("worst error: %.3f of the bound\n", worst);
}

INSTANTIATE_TEST_SUITE_P(
    Terms, SphFlowRates,
    ::testing::Values(Case{3, KernelType::wendland_c2, DensityDiffusion::none, Laminar::off},
                      Case{3, KernelType::cubic_spline, DensityDiffusion::none, Laminar::off},
                      Case{2, KernelType::wendland_c2, DensityDiffusion::none, Laminar::off},
                      Case{2, KernelType::cubic_spline, DensityDiffusion::none, Laminar::off},
                      Case{3, KernelType::wendland_c2, DensityDiffusion::molteni_colagrossi, Laminar::uniform},
                      Case{2, KernelType::wendland_c2, DensityDiffusion::fourtakas, Laminar::uniform},
                      Case{3, KernelType::cubic_spline, DensityDiffusion::fourtakas, Laminar::off},
                      Case{3, KernelType::wendland_c2, DensityDiffusion::none, Laminar::varying},
                      Case{2, KernelType::cubic_spline, DensityDiffusion::molteni_colagrossi, Laminar::varying}),
    case_name);

// Fourtakas et al.'s hydrostatic density difference rho0 [(1 + rho0 g . r_ji / B)^(1/gamma) - 1]:
// the truncated series (small |x|, the usual case) and std::pow (large |x|) against double pow.
TEST(SphDensityDiffusion, HydrostaticDifferenceMatchesPow) {
  struct Setting { double c0, h; bool series; };
  for (const Setting st : {Setting{20.0, 0.013, true}, Setting{80.0, 0.0013, true}, Setting{3.0, 0.05, false}}) {
    TaitEos eos;
    eos.rho_ref = 1000.0;
    eos.c0 = st.c0;
    const double g[3] = {0.0, 0.0, -9.81};
    DensityDiffusionTerm term;
    term.set_hydrostatic(eos.rho_ref, eos.b(), eos.gamma, g, 2.0 * st.h);
    EXPECT_EQ(term.use_series, st.series) << "c0 " << st.c0 << ", h " << st.h;
    for (int k = -20; k <= 20; ++k) {
      const double dz = 2.0 * st.h * k / 20.0;  // r_ij along gravity, over the kernel's support
      const double x = eos.rho_ref / eos.b() * (9.81 * dz);  // rho0 g . r_ji / B, r_ji = -r_ij
      const double exact = eos.rho_ref * (std::pow(1.0 + x, 1.0 / eos.gamma) - 1.0);
      const float got = term.hydrostatic_difference(0.0f, 0.0f, float(dz));
      // std::pow of the float 1 + x loses x's last bits: 1e-7 rho0, float's resolution of rho itself.
      const double tolerance = 2e-6 * std::fabs(exact) + (st.series ? 1e-9 : 1e-7 * eos.rho_ref);
      EXPECT_NEAR(got, exact, tolerance) << "c0 " << st.c0 << ", dz " << dz;
    }
  }
}

}  // namespace
