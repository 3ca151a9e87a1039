// A standing gravity wave in a 2D tank against linear wave theory (Lamb 1932, Hydrodynamics
// §227, §348): water of depth H in a tank of length L, its surface lifted to eta = A cos(k x),
// k = pi / L, and released from rest oscillates at omega^2 = g k tanh(k H), and a viscosity nu
// damps the amplitude at the rate 2 nu k^2 (the dissipation of the irrotational flow; any depth,
// free-slip walls). The dam break compares SPH with experiments whose start is uncertain (the
// gate); this compares the same free-surface gravity dynamics with theory.
//
// NOT MET, so disabled (run with --gtest_also_run_disabled_tests --gtest_filter='*SphStandingWave*';
// about 2 min): at the dam break's settings (h = 1.3 dp, alpha = 0.1) the period is 6.5 % short
// of linear theory; 9.6, 3.3 and 4.2 % at h = 1.0, 2.0 and 3.0 dp; nearly the same at half the dp
// (6.2 %) and in a tank twice as long (5.7 %); more at a smaller amplitude (8.6 % at A = 1 dp,
// 4.9 % at 4 dp). PySPH's WCSPH scheme on the same particles gives 8.1 %
// (tests/sph/pysph_standing_wave.py): the model's error, not this code's. A grid solver (OpenFOAM's
// interFoam, tests/sph/openfoam_standing_wave.py) meets the theory within 0.15 % in the same
// tank with the same measure, so the reference and the measure are sound. The damping is
// 1.2-8 times 2 nu_art k^2 with Monaghan's nu_art = alpha c0 h / 8. docs/sph.md, "Standing
// wave", has the figures. The criterion (2 %) allows for what is known to shift the period a
// priori: the walls' position, uncertain by dp / 2 on each side (0.8 %), the compressibility,
// g H / c0^2 = 1 %, and the nonlinear correction, of order (k A)^2 = 0.006 (Tadjbakhsh & Keller
// 1960).
//
// The measure is the fluid's centre of mass along x: for the first mode its displacement is
// -2 A L / (pi^2 H) cos(omega t), the mode's amplitude averaged over all particles rather than
// read at one surface particle.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <ostream>
#include <string>
#include <vector>

#include "sph_test_support.hpp"

using namespace solidus;
using namespace solidus::sph;

namespace {

constexpr double g = 9.80665;

struct WaveCase {
  double dp;        // m
  double h_factor;  // h / dp
  double amplitude; // A, m
  double length;    // L, m
  double wall_viscosity_factor = 1.0;  // the artificial viscosity with the walls, times alpha's
};

struct WaveResult {
  double period = 0.0;      // s, from the first to the fourth zero crossing of the centre of mass
  double theory = 0.0;      // s, linear theory
  double decay_rate = 0.0;  // 1/s, from the first and third extremes after t = 0
  double nu_art = 0.0;      // m^2/s, alpha c0 h / 8
};

WaveResult standing_wave(const WaveCase& c) {
  const double L = c.length, H = 0.1, A = c.amplitude, k = std::numbers::pi / L;
  SphOptions o;
  o.dimension = 2;
  o.dp = c.dp;
  o.h_factor = c.h_factor;
  o.fluid_blocks = {"0 0 " + std::to_string(L) + " " + std::to_string(H)};
  o.boundary_tanks = {"0 0 " + std::to_string(L) + " " + std::to_string(2 * H)};
  o.rho_ref = 1000.0;
  o.sound_speed = 10.0;  // 10 sqrt(g H)
  o.alpha = 0.1;
  o.wall_viscosity_factor = c.wall_viscosity_factor;
  o.threads = 1;
  SphSetup setup = setup_from(o);
  ParticleArrays& p = setup.particles;
  const TaitEos& eos = setup.settings.eos;
  // Stretch each fluid column to the surface H + eta(x): positions, hydrostatic densities below
  // the new surface, and masses scaled with the column so that m / rho stays the particle's area.
  for (std::size_t i = 0; i < p.x.size(); ++i) {
    if (p.kind[i] != kind_fluid) continue;
    const double stretch = 1.0 + A * std::cos(k * p.x[i]) / H;
    p.y[i] = p.y_ref[i] = p.y[i] * stretch;
    p.rho[i] = p.rho_prev[i] = eos.density(eos.rho_ref * g * (H * stretch - p.y[i]));
    p.mass[i] *= stretch;
  }
  FlowSolver solver(std::move(setup.settings), std::move(p));
  WaveResult w;
  w.theory = 2 * std::numbers::pi / std::sqrt(g * k * std::tanh(k * H));
  w.nu_art = o.alpha * o.sound_speed * o.h_factor * o.dp / 8.0;

  auto centre = [&] {  // the tank and the lattice are symmetric about L / 2
    const auto& q = solver.particles();
    double m = 0.0, mx = 0.0;
    for (std::size_t i = 0; i < q.x.size(); ++i)
      if (q.kind[i] == kind_fluid) {
        m += q.mass[i];
        mx += q.mass[i] * q.x[i];
      }
    return mx / m - 0.5 * L;
  };
  std::vector<double> zeros, extremes, extreme_times;
  double t_prev = 0.0, x_prev = centre(), peak = 0.0, peak_time = 0.0;
  StepReport report;
  while (zeros.size() < 4 && solver.time() < 3.0 * w.theory) {
    if (const auto bad = solver.advance(report)) {
      ADD_FAILURE() << bad->message;
      return w;
    }
    const double t = solver.time(), x = centre();
    if ((x_prev > 0) != (x > 0)) {
      zeros.push_back(t_prev + (t - t_prev) * x_prev / (x_prev - x));
      if (zeros.size() >= 2) {
        extremes.push_back(std::fabs(peak));
        extreme_times.push_back(peak_time);
      }
      peak = 0.0;
    }
    if (!zeros.empty() && std::fabs(x) > std::fabs(peak)) {
      peak = x;
      peak_time = t;
    }
    t_prev = t;
    x_prev = x;
  }
  if (zeros.size() < 4) {
    ADD_FAILURE() << "the centre of mass crossed L/2 " << zeros.size() << " times in 3 periods";
    return w;
  }
  w.period = 2.0 * (zeros[3] - zeros[0]) / 3.0;
  w.decay_rate = std::log(extremes[0] / extremes[2]) / (extreme_times[2] - extreme_times[0]);
  std::printf("standing wave, dp = %g m, h = %g dp, A = %g m, L = %g m, wall viscosity factor %g: period %.4f s, "
              "linear theory %.4f s (%+.2f %%); amplitude decay %.3f 1/s, 2 nu_art k^2 = %.3f 1/s (ratio %.1f)\n",
              c.dp, c.h_factor, A, L, c.wall_viscosity_factor, w.period, w.theory, 100 * (w.period / w.theory - 1), w.decay_rate,
              2 * w.nu_art * k * k, w.decay_rate / (2 * w.nu_art * k * k));
  return w;
}

void PrintTo(const WaveCase& c, std::ostream* os) {
  *os << "dp" << 1e3 * c.dp << "mm_h" << c.h_factor << "dp_A" << 1e3 * c.amplitude << "mm_L" << c.length << "m_wall"
      << c.wall_viscosity_factor;
}

class SphStandingWave : public testing::TestWithParam<WaveCase> {};

TEST_P(SphStandingWave, DISABLED_PeriodWithinTwoPercentOfLinearTheory) {
  const auto w = standing_wave(GetParam());
  EXPECT_NEAR(w.period / w.theory, 1.0, 0.02);
  EXPECT_GT(w.decay_rate, 0.0);  // the artificial viscosity only dissipates
}

// The dam break's h/dp at two resolutions; h/dp 1.0, 2.0 and 3.0; a half and a double
// amplitude; a tank twice as long; no artificial viscosity with the walls.
INSTANTIATE_TEST_SUITE_P(Cases, SphStandingWave,
                         testing::Values(WaveCase{0.0025, 1.3, 0.005, 0.2}, WaveCase{0.00125, 1.3, 0.005, 0.2},
                                         WaveCase{0.0025, 1.0, 0.005, 0.2}, WaveCase{0.0025, 2.0, 0.005, 0.2},
                                         WaveCase{0.0025, 1.3, 0.0025, 0.2}, WaveCase{0.0025, 1.3, 0.01, 0.2},
                                         WaveCase{0.0025, 1.3, 0.005, 0.4}, WaveCase{0.0025, 3.0, 0.005, 0.2},
                                         WaveCase{0.0025, 1.3, 0.005, 0.2, 0.0}));

}  // namespace
