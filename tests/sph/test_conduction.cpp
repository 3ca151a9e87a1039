// Heat conduction in the pair loop (seed Eq. 8, Cleary & Monaghan 1999; the piece
// libcommon/sph/pair_terms/heat_conduction.hpp), in every build this processor runs:
//  - two semi-infinite bodies: two blocks of a bar at 1580 C and 1520 C, integrated in time here
//    with explicit Euler on the loop's dH/dt, against T(x, t) = Tm + (T1 - T2)/2 erf(x / (2 sqrt(alpha t)));
//  - energy: sum_i m_i dH_i/dt = 0 to float round-off on an irregular arrangement with varying
//    k, rho and m, and each rate against a direct double-precision sum of Eq. 8;
//  - the support: a pair beyond 2h exchanges nothing, one within it exchanges equal and opposite
//    amounts, the hotter losing;
//  - the flow and heat in one pass give the rates of the two separate passes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "sph/flow_rates.hpp"
#include "sph/solver.hpp"

using namespace solidus::sph;

namespace {

std::vector<PairLoopBuild> supported_builds() {
  std::vector<PairLoopBuild> b;
  for (const PairLoopBuild x : {PairLoopBuild::baseline, PairLoopBuild::avx2, PairLoopBuild::avx512})
    if (pair_loop_build_supported(x)) b.push_back(x);
  return b;
}

// Particles in double precision, and their cell list and float view (positions relative to the
// domain's lower corner, temperatures relative to their minimum).
struct Conductor {
  int dim = 3;
  double h = 0.0;
  Box domain;
  std::vector<double> x, y, z, t, k, rho, m;

  std::size_t size() const { return x.size(); }
  void add(double px, double py, double pz, double temp, double kk, double density, double mass) {
    x.push_back(px), y.push_back(py), z.push_back(pz), t.push_back(temp), k.push_back(kk);
    rho.push_back(density), m.push_back(mass);
  }
  CellList cells() const {
    ParticleArrays p;
    p.resize(size());
    for (std::size_t i = 0; i < size(); ++i) p.x[i] = x[i], p.y[i] = y[i], p.z[i] = z[i];
    CellList c;
    c.build(p, CellGrid(domain, 2.0 * h, dim));
    return c;
  }
  void fill(const CellList& c, PairView& v) const {
    v.resize(size());
    const double t_min = *std::min_element(t.begin(), t.end());
    for (std::size_t q = 0; q < size(); ++q) {
      const std::uint32_t i = c.order[q];
      v.x[q] = float(x[i] - domain.lo[0]), v.y[q] = float(y[i] - domain.lo[1]);
      v.z[q] = float(z[i] - domain.lo[2]);
      v.temperature[q] = float(t[i] - t_min), v.conductivity[q] = float(k[i]);
      v.rho[q] = float(rho[i]), v.mass[q] = float(m[i]);
    }
  }
  PairLoopConfig config(PairLoopBuild b) const {
    PairLoopConfig c;
    c.dim = dim, c.h = h, c.build = b;
    return c;
  }
};

// Two semi-infinite bodies in contact at x = 0: a bar of 2 x 60 lattice columns along x, its
// cross-section one core row (or column) surrounded by 3 rows each side (> 2h), so that the core
// particles see whole kernel supports. The outer rows are held at the core's temperature of
// their column after every step: the exact solution does not depend on y and z, and this stands
// in for the infinite cross-section. Steel-like constants: rho 7000 kg/m^3, c_p 700 J/(kg K),
// k 30 W/(m K), so alpha = 6.1e-6 m^2/s; dp = 1 mm, h = 1.3 dp; run to sqrt(alpha t) = 10 dp,
// when the profile's tail at the bar's ends (50 dp from the interface) is erfc(2.5) = 4e-4 of the jump.
void two_bodies(int dim) {
  const double dp = 1e-3, rho = 7000.0, cp = 700.0, k = 30.0, alpha = k / (rho * cp);
  const double t_hot = 1580.0 + 273.15, t_cold = 1520.0 + 273.15, t_mean = 0.5 * (t_hot + t_cold);
  const int half = 60, pad = 3, side = 2 * pad + 1;
  Conductor c;
  c.dim = dim;
  c.h = 1.3 * dp;
  c.domain.lo = {-(half + 2) * dp, -2 * dp, dim == 3 ? -2 * dp : 0.0};
  c.domain.hi = {(half + 2) * dp, (side + 2) * dp, dim == 3 ? (side + 2) * dp : 0.0};
  std::vector<int> core_of;  // the core particle of each particle's column
  std::vector<std::size_t> core;
  for (int ix = -half; ix < half; ++ix) {
    const std::size_t first = c.size();
    std::size_t core_index = 0;
    for (int iz = 0; iz < (dim == 3 ? side : 1); ++iz)
      for (int iy = 0; iy < side; ++iy) {
        if (iy == pad && (dim == 2 || iz == pad)) core_index = c.size();
        c.add((ix + 0.5) * dp, (iy + 0.5) * dp, dim == 3 ? (iz + 0.5) * dp : 0.0, ix >= 0 ? t_hot : t_cold, k, rho,
              rho * std::pow(dp, dim));
      }
    core.push_back(core_index);
    for (std::size_t i = first; i < c.size(); ++i) core_of.push_back(int(core_index));
  }
  const double t_end = std::pow(10.0 * dp, 2) / alpha;
  // Explicit Euler is stable below ~0.1 rho c_p h^2 / k for this kernel; half of that keeps the
  // time-discretisation error of the smooth profile (20 dp wide) far under the test's bound.
  const double dt_limit = rho * cp * c.h * c.h / k;
  const int steps = int(std::ceil(t_end / (0.05 * dt_limit)));
  const double dt = t_end / steps;
  const CellList cells = c.cells();
  for (const PairLoopBuild b : supported_builds()) {
    SCOPED_TRACE(std::to_string(dim) + "D, build " + to_string(b));
    Conductor s = c;
    PairView view;
    HeatRates heat;
    for (int n = 0; n < steps; ++n) {
      s.fill(cells, view);
      ASSERT_GT(compute_heat_rates(s.config(b), cells, view, heat), 0);
      for (std::size_t q = 0; q < s.size(); ++q) {
        const std::uint32_t i = cells.order[q];
        s.t[i] += dt * double(heat.dh_dt[q]) / cp;  // H = c_p T
      }
      for (std::size_t i = 0; i < s.size(); ++i) s.t[i] = s.t[std::size_t(core_of[i])];
    }
    // The profile against erf, everywhere along the bar, and the interface at the mean.
    double worst = 0.0;
    for (const std::size_t i : core) {
      const double exact = t_mean + 0.5 * (t_hot - t_cold) * std::erf(s.x[i] / (2.0 * std::sqrt(alpha * t_end)));
      worst = std::max(worst, std::fabs(s.t[i] - exact) / (t_hot - t_cold));
    }
    const double interface = 0.5 * (s.t[core[half - 1]] + s.t[core[half]]);  // x = -dp/2 and dp/2
    EXPECT_NEAR(interface, t_mean, 0.01 * (t_hot - t_cold));
    EXPECT_LT(worst, 0.01);
    // The profile has moved: a particle dp/2 from the interface is ~2 % of the jump from its start.
    EXPECT_LT(s.t[core[half]], t_hot - 0.01 * (t_hot - t_cold));
    ::testing::Test::RecordProperty("worst_profile_error_of_jump_" + std::to_string(dim) + "d_" + to_string(b), std::to_string(worst));
    std::printf("%dD %s: worst profile error %.4f of T1 - T2, interface %.3f K (mean %.3f K), %d steps\n", dim,
                to_string(b).c_str(), worst, interface, t_mean, steps);
  }
}

TEST(SphConduction, TwoSemiInfiniteBodiesFollowErf2D) { two_bodies(2); }
TEST(SphConduction, TwoSemiInfiniteBodiesFollowErf3D) { two_bodies(3); }

// Random positions (no lattice), temperatures 1500-1600 C, k 10-40 W/(m K) and a fifth of the
// particles not conducting (k = 0), densities and masses varying by +-20 %.
Conductor irregular(int dim, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double dp = 1e-3, size = 12 * dp;
  Conductor c;
  c.dim = dim;
  c.h = 1.3 * dp;
  c.domain.lo = {-dp, -dp, dim == 3 ? -dp : 0.0};
  c.domain.hi = {size + dp, size + dp, dim == 3 ? size + dp : 0.0};
  const int n = dim == 3 ? 12 * 12 * 12 : 30 * 30;
  auto f = [](double v) { return double(float(v)); };  // float-exact: the loop sees these numbers
  for (int i = 0; i < n; ++i) {
    const double rho = f(7000.0 * (0.8 + 0.4 * u(gen)));
    c.add(f(size * u(gen)), f(size * u(gen)), dim == 3 ? f(size * u(gen)) : 0.0, f(1773.15 + 100.0 * u(gen)),
          u(gen) < 0.2 ? 0.0 : f(10.0 + 30.0 * u(gen)), rho, f(rho * std::pow(dp, dim) * (0.8 + 0.4 * u(gen))));
  }
  return c;
}

double wendland_gradient_factor(int dim, double r, double h) {
  const double q = r / h, pi = std::numbers::pi;
  if (q >= 2.0) return 0.0;
  const double a = dim == 2 ? 7.0 / (4.0 * pi * h * h) : 21.0 / (16.0 * pi * h * h * h);
  return -5.0 * a * std::pow(1.0 - 0.5 * q, 3) / (h * h);  // dW/dr / r of a (1 - q/2)^4 (2q + 1)
}

TEST(SphConduction, EnergyIsConservedPairByPair) {
  for (const int dim : {2, 3}) {
    const Conductor c = irregular(dim, 5);
    const CellList cells = c.cells();
    PairView view;
    c.fill(cells, view);
    // Eq. 8 summed directly in double over all pairs, and the size of its terms.
    const double eta2 = 0.01 * c.h * c.h;
    std::vector<double> ref(c.size(), 0.0), scale(c.size(), 0.0);
    double energy_scale = 0.0;
    for (std::size_t i = 0; i < c.size(); ++i)
      for (std::size_t j = 0; j < c.size(); ++j) {
        const double dx = c.x[i] - c.x[j], dy = c.y[i] - c.y[j], dz = c.z[i] - c.z[j];
        const double r2 = dx * dx + dy * dy + dz * dz;
        if (i == j || r2 >= 4.0 * c.h * c.h || c.k[i] == 0.0 || c.k[j] == 0.0) continue;
        const double term = c.m[j] / (c.rho[i] * c.rho[j]) * 4.0 * c.k[i] * c.k[j] / (c.k[i] + c.k[j]) *
                            (c.t[i] - c.t[j]) * wendland_gradient_factor(dim, std::sqrt(r2), c.h) * r2 / (r2 + eta2);
        ref[i] += term;
        scale[i] += std::fabs(term);
        energy_scale += c.m[i] * std::fabs(term);
      }
    for (const PairLoopBuild b : supported_builds()) {
      SCOPED_TRACE(std::to_string(dim) + "D, build " + to_string(b));
      HeatRates heat;
      compute_heat_rates(c.config(b), cells, view, heat);
      double energy = 0.0;
      for (std::size_t q = 0; q < c.size(); ++q) {
        const std::uint32_t i = cells.order[q];
        energy += c.m[i] * double(heat.dh_dt[q]);
        if (c.k[i] == 0.0) {
          ASSERT_EQ(heat.dh_dt[q], 0.0f);
        }
        // Float terms (see test_flow_rates.cpp): 1e-5 of the sum of |terms|.
        ASSERT_NEAR(heat.dh_dt[q], ref[i], 1e-5 * scale[i] + 1e-9);
      }
      // Each rate carries float rounding of ~1e-7 of its terms; the total cancels to that.
      EXPECT_LT(std::fabs(energy), 1e-6 * energy_scale) << "sum m dH/dt " << energy << " of " << energy_scale;
      RecordProperty("energy_over_scale_" + std::to_string(dim) + "d_" + to_string(b),
                     std::to_string(std::fabs(energy) / energy_scale));
    }
  }
}

TEST(SphConduction, OnlyPairsWithinTheSupportExchangeHeat) {
  for (const int dim : {2, 3}) {
    for (const double r_over_h : {1.5, 1.999, 2.001, 3.0}) {
      Conductor c;
      c.dim = dim;
      c.h = 1e-3;
      c.domain.lo = {-0.01, -0.01, dim == 3 ? -0.01 : 0.0};
      c.domain.hi = {0.01, 0.01, dim == 3 ? 0.01 : 0.0};
      c.add(0.0, 0.0, 0.0, 1853.15, 30.0, 7000.0, 7e-6);
      c.add(r_over_h * c.h, 0.0, 0.0, 1793.15, 20.0, 7000.0, 7e-6);
      const CellList cells = c.cells();
      PairView view;
      c.fill(cells, view);
      for (const PairLoopBuild b : supported_builds()) {
        SCOPED_TRACE(std::to_string(dim) + "D, r = " + std::to_string(r_over_h) + " h, build " + to_string(b));
        HeatRates heat;
        const std::int64_t pairs = compute_heat_rates(c.config(b), cells, view, heat);
        float hot = 0, cold = 0;
        for (std::size_t q = 0; q < 2; ++q) (cells.order[q] == 0 ? hot : cold) = heat.dh_dt[q];
        if (r_over_h > 2.0) {
          EXPECT_EQ(pairs, 0);
          EXPECT_EQ(hot, 0.0f);
          EXPECT_EQ(cold, 0.0f);
        } else {
          EXPECT_EQ(pairs, 2);
          EXPECT_LT(hot, 0.0f);  // the hotter loses
          EXPECT_NEAR(hot, -cold, 1e-6 * std::fabs(cold));  // equal masses: opposite rates
        }
      }
    }
  }
}

// The flow's pieces and the heat piece in one pass, against the two passes: each piece keeps its
// own sums, so every rate of a particle that gathers the same rows is bitwise the same (all but
// wall particles at rest that conduct, which gather whole rows instead of the movers only).
TEST(SphConduction, OnePassEqualsTwoPasses) {
  const int dim = 3;
  Conductor c = irregular(dim, 9);
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const CellList cells = c.cells();
  PairView view;
  c.fill(cells, view);
  // Fluid above z = 4 mm moving at random, walls at rest below; densities near 7000 with their
  // Tait pressures.
  for (std::size_t q = 0; q < c.size(); ++q) {
    const std::uint32_t i = cells.order[q];
    const bool fluid = c.z[i] > 4e-3;
    view.fluid[q] = fluid ? 1.0f : 0.0f;
    view.vx[q] = fluid ? float(0.1 * u(gen)) : 0.0f, view.vy[q] = fluid ? float(0.1 * u(gen)) : 0.0f;
    view.vz[q] = fluid ? float(0.1 * u(gen)) : 0.0f;
    view.p_over_rho2[q] = float(1e5 * u(gen) / (c.rho[i] * c.rho[i]));
    view.sound_speed[q] = 20.0f;
    view.nu[q] = 1e-3f;
  }
  FlowTermsConfig cfg;
  cfg.dim = dim, cfg.h = c.h;
  for (const PairLoopBuild b : supported_builds()) {
    SCOPED_TRACE("build " + to_string(b));
    cfg.build = b;
    FlowRates flow, flow1;
    HeatRates heat, heat1;
    Movers movers;
    compute_flow_rates(cfg, cells, view, flow, movers);
    compute_heat_rates(cfg, cells, view, heat);
    compute_flow_and_heat_rates(cfg, cells, view, flow1, heat1, movers);
    int compared = 0;
    for (std::size_t q = 0; q < c.size(); ++q) {
      ASSERT_EQ(heat1.dh_dt[q], heat.dh_dt[q]) << q;
      ASSERT_EQ(flow1.ax[q], flow.ax[q]) << q;
      ASSERT_EQ(flow1.az[q], flow.az[q]) << q;
      ASSERT_EQ(flow1.visc_max[q], flow.visc_max[q]) << q;
      const bool rest_wall_conducting = !view.moves(q) && view.conductivity[q] > 0.0f;
      if (rest_wall_conducting) continue;
      ASSERT_EQ(flow1.drho[q], flow.drho[q]) << q;
      ASSERT_EQ(flow1.neighbours[q], flow.neighbours[q]) << q;
      ++compared;
    }
    EXPECT_GT(compared, int(c.size() / 2));
  }
}

}  // namespace

// The lattice correction (--conduction-correction): Eq. 8 with every conductivity scaled by
// 1 / lattice_conduction_moment gives the exact Laplacian of a quadratic temperature at a lattice
// particle whose support is whole: dH/dt = k a / rho for T = a x^2 / 2 (also along a diagonal,
// T = a (x + y)^2 / 4), in 2D and 3D, at h = 1.3 and 1.5 dp. Uncorrected it falls short by the
// moment (3.7 % at 1.3 dp in 2D). Checked on every build of the pair loop.
TEST(SphConduction, LatticeCorrectionMakesTheLaplacianOfAQuadraticExact) {
  for (const int dim : {2, 3})
    for (const double h_factor : {1.3, 1.5}) {
      const double dp = 1e-3, h = h_factor * dp, k = 30.0, rho = 7000.0, a = 1e6;  // K/m^2
      const double moment = lattice_conduction_moment(dim, KernelType::wendland_c2, h, dp);
      for (const bool diagonal : {false, true}) {
        SCOPED_TRACE(testing::Message() << dim << "D, h = " << h_factor << " dp, " << (diagonal ? "diagonal" : "along x"));
        Conductor c;
        c.dim = dim, c.h = h;
        const int n = 4;  // lattice points each side of the centre: 2h = 3 dp < 4 dp
        for (int i = -n; i <= n; ++i)
          for (int j = -n; j <= n; ++j)
            for (int l = dim == 3 ? -n : 0; l <= (dim == 3 ? n : 0); ++l) {
              const double x = i * dp, y = j * dp, z = l * dp, s = diagonal ? (x + y) / std::sqrt(2.0) : x;
              c.add(x, y, z, 1500.0 + 0.5 * a * s * s, k / moment, rho, rho * std::pow(dp, dim));
            }
        c.domain.lo = {-(n + 1) * dp, -(n + 1) * dp, dim == 3 ? -(n + 1) * dp : 0.0};
        c.domain.hi = {(n + 1) * dp, (n + 1) * dp, dim == 3 ? (n + 1) * dp : 0.0};
        const CellList cells = c.cells();
        PairView v;
        c.fill(cells, v);
        HeatRates heat;
        for (const PairLoopBuild b : supported_builds()) {
          compute_heat_rates(c.config(b), cells, v, heat);
          // The centre particle (index of (0, 0, 0) in insertion order), in cell order.
          const std::size_t centre = c.size() / 2;
          const auto q = std::size_t(std::find(cells.order.begin(), cells.order.end(), std::uint32_t(centre)) - cells.order.begin());
          const double exact = k * a / rho;
          EXPECT_NEAR(double(heat.dh_dt[q]) / exact, 1.0, 2e-4) << to_string(b);
          EXPECT_GT(std::abs(moment - 1.0), 0.005);  // the correction does something here (0.9 % at least)
        }
      }
    }
}
