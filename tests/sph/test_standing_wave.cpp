// A standing gravity wave in a 2D tank against linear wave theory (Lamb 1932, Hydrodynamics
// §227, §348): water of depth H in a tank of length L, its surface lifted to eta = A cos(k x),
// k = pi / L, and released from rest oscillates at omega^2 = g k tanh(k H), and a viscosity nu
// damps the amplitude at the rate 2 nu k^2 (the dissipation of the irrotational flow; any depth,
// free-slip walls). The dam break compares SPH with experiments whose start is uncertain (the
// gate); this compares the same free-surface gravity dynamics with theory.
//
// NOT MET, so disabled (run with --gtest_also_run_disabled_tests --gtest_filter='*SphStandingWave*';
// about 2.5 min): at the dam break's settings (h = 1.3 dp, alpha = 0.1) the period is 6.5 % short
// of linear theory; 9.6, 3.2, 2.4, 3.3 and 4.2 % at h = 1.0, 1.5, 1.7, 2.0 and 3.0 dp (the least
// near DualSPHysics' usual 2D smoothing length, 1.7 dp); 6.7 % at 1.3 dp started from particles
// that have rearranged at rest for 1 s instead of the lattice; nearly the same at half the dp
// (6.2 %) and in a tank twice as long (5.7 %); more at a smaller amplitude (8.6 % at A = 1 dp,
// 4.9 % at 4 dp). PySPH's WCSPH scheme on the same particles gives 8.1 %
// (pipelines/solidus_studies/standing_wave_pysph.py): the model's error, not this code's. A grid
// solver (OpenFOAM's interFoam, solidus_studies/standing_wave_openfoam.py) meets the theory within 0.15 % in the same
// tank with the same measure, so the reference and the measure are sound. The damping is
// 1.2-8 times 2 nu_art k^2 with Monaghan's nu_art = alpha c0 h / 8. SphShearStiffness, below,
// measures one cause: the particles resist shear. docs/verification/sph-standing-wave.md has the figures.
// The criterion (2 %) allows for what is known to shift the period a
// priori: the walls' position, uncertain by dp / 2 on each side (0.8 %), the compressibility,
// g H / c0^2 = 1 %, and the nonlinear correction, of order (k A)^2 = 0.006 (Tadjbakhsh & Keller
// 1960).
//
// The measure is the fluid's centre of mass along x: for the first mode its displacement is
// -2 A L / (pi^2 H) cos(omega t), the mode's amplitude averaged over all particles rather than
// read at one surface particle.
#include <gtest/gtest.h>

#include <array>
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
  double settle = 0.0;  // s at rest in the flat tank before the surface is lifted (0: the lattice)
};

struct WaveResult {
  double period = 0.0;      // s, from the first to the fourth zero crossing of the centre of mass
  double theory = 0.0;      // s, linear theory
  double decay_rate = 0.0;  // 1/s, from the first and third extremes after t = 0
  double nu_art = 0.0;      // m^2/s, alpha c0 h / 8
};

// The wave's tank: water L x H at rest in an open tank 2H tall, under gravity.
SphOptions wave_tank(double L, double H, double dp, double h_factor) {
  SphOptions o;
  o.dimension = 2;
  o.dp = dp;
  o.h_factor = h_factor;
  o.fluid_blocks = {"0 0 " + std::to_string(L) + " " + std::to_string(H)};
  o.boundary_tanks = {"0 0 " + std::to_string(L) + " " + std::to_string(2 * H)};
  o.rho_ref = 1000.0;
  o.sound_speed = 10.0;  // 10 sqrt(g H)
  o.alpha = 0.1;
  o.threads = 1;
  return o;
}

WaveResult standing_wave(const WaveCase& c) {
  const double L = c.length, H = 0.1, A = c.amplitude, k = std::numbers::pi / L;
  SphOptions o = wave_tank(L, H, c.dp, c.h_factor);
  o.wall_viscosity_factor = c.wall_viscosity_factor;
  SphSetup setup = setup_from(o);
  ParticleArrays& p = setup.particles;
  const TaitEos& eos = setup.settings.eos;
  if (c.settle > 0.0) {
    // The flat tank at rest for c.settle seconds: its fluid particles' positions (by id; the
    // solver reorders them) replace the lattice's, at rest. How far they moved is printed: a
    // fluid at rest should not move at all.
    FlowSolver rest(setup_from(o).settings, p);
    StepReport report;
    while (rest.time() < c.settle)
      if (const auto bad = rest.advance(report)) {
        ADD_FAILURE() << bad->message;
        return {};
      }
    const ParticleArrays& q = rest.particles();
    double sum2 = 0.0, largest = 0.0;
    int moved = 0;
    for (std::size_t i = 0; i < q.size(); ++i) {
      const std::size_t j = q.id[i];
      if (q.kind[i] != Kind::fluid || j >= p.size()) continue;
      const double d = std::hypot(q.x[i] - p.x[j], q.y[i] - p.y[j]);
      sum2 += d * d;
      largest = std::max(largest, d);
      ++moved;
      p.x[j] = q.x[i];
      p.y[j] = q.y[i];
    }
    std::printf("settled %g s at rest: fluid particles moved by %.3f dp rms, %.3f dp at most\n", c.settle,
                std::sqrt(sum2 / moved) / c.dp, largest / c.dp);
  }
  // Stretch each fluid column to the surface H + eta(x): positions, hydrostatic densities below
  // the new surface, and masses scaled with the column so that m / rho stays the particle's area.
  for (std::size_t i = 0; i < p.x.size(); ++i) {
    if (p.kind[i] != Kind::fluid) continue;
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
      if (q.kind[i] == Kind::fluid) {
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
  std::printf("standing wave, dp = %g m, h = %g dp, A = %g m, L = %g m, wall viscosity factor %g, settled %g s: "
              "period %.4f s, linear theory %.4f s (%+.2f %%); amplitude decay %.3f 1/s, 2 nu_art k^2 = %.3f 1/s "
              "(ratio %.1f)\n",
              c.dp, c.h_factor, A, L, c.wall_viscosity_factor, c.settle, w.period, w.theory, 100 * (w.period / w.theory - 1), w.decay_rate,
              2 * w.nu_art * k * k, w.decay_rate / (2 * w.nu_art * k * k));
  return w;
}

void PrintTo(const WaveCase& c, std::ostream* os) {
  *os << "dp" << 1e3 * c.dp << "mm_h" << c.h_factor << "dp_A" << 1e3 * c.amplitude << "mm_L" << c.length << "m_wall"
      << c.wall_viscosity_factor;
  if (c.settle > 0.0) *os << "_settled" << c.settle << "s";
}

class SphStandingWave : public testing::TestWithParam<WaveCase> {};

TEST_P(SphStandingWave, DISABLED_PeriodWithinTwoPercentOfLinearTheory) {
  const auto w = standing_wave(GetParam());
  EXPECT_NEAR(w.period / w.theory, 1.0, 0.02);
  EXPECT_GT(w.decay_rate, 0.0);  // the artificial viscosity only dissipates
}

// The dam break's h/dp at two resolutions; h/dp 1.0, 2.0 and 3.0; a half and a double
// amplitude; a tank twice as long; no artificial viscosity with the walls; h/dp 1.5 and 1.7
// (DualSPHysics' h = coefh sqrt(2) dp with coefh = 1.2 in 2D); h/dp 1.0, 1.3 and 1.7 from the
// particles of the flat tank after 1 s at rest instead of the lattice (whether the lattice's
// rearrangement at 1.3 and 1.7 dp sets the period).
INSTANTIATE_TEST_SUITE_P(Cases, SphStandingWave,
                         testing::Values(WaveCase{0.0025, 1.3, 0.005, 0.2}, WaveCase{0.00125, 1.3, 0.005, 0.2},
                                         WaveCase{0.0025, 1.0, 0.005, 0.2}, WaveCase{0.0025, 2.0, 0.005, 0.2},
                                         WaveCase{0.0025, 1.3, 0.0025, 0.2}, WaveCase{0.0025, 1.3, 0.01, 0.2},
                                         WaveCase{0.0025, 1.3, 0.005, 0.4}, WaveCase{0.0025, 3.0, 0.005, 0.2},
                                         WaveCase{0.0025, 1.3, 0.005, 0.2, 0.0}, WaveCase{0.0025, 1.5, 0.005, 0.2},
                                         WaveCase{0.0025, 1.7, 0.005, 0.2}, WaveCase{0.0025, 1.0, 0.005, 0.2, 1.0, 1.0},
                                         WaveCase{0.0025, 1.3, 0.005, 0.2, 1.0, 1.0},
                                         WaveCase{0.0025, 1.7, 0.005, 0.2, 1.0, 1.0}));

}  // namespace

// Why the wave runs fast, one candidate: the particles' arrangement resists shear. An inviscid
// fluid has no shear stiffness, so a divergence-free displacement of its particles at uniform
// pressure leaves them at rest. In SPH the symmetric pressure force between two particles pushes
// them apart with p_i/rho_i^2 + p_j/rho_j^2 whatever the pressure's gradient, so a distorted
// arrangement under a pressure p0 is pushed back: an elastic shear modulus mu = kappa p0 with no
// physical counterpart. Here water fills a closed tank L x H = 0.2 x 0.1 m (a lid of wall
// particles, no gravity) at p0 = 500 Pa, the mean hydrostatic pressure of the standing wave's
// tank; its particles are displaced along the stream function psi = sin(pi x / L) sin(pi y / H)
// (zero normal displacement on every wall), by U at most, and released from rest. An elastic
// medium oscillates in this mode at omega^2 = (mu / rho) (pi^2 / L^2 + pi^2 / H^2). One case
// displaces the particles of the wave's own tank instead: open, under gravity, hydrostatic, its
// surface flat (the stream function keeps it so). There mu = kappa rho g depth would give
// omega^2 = 2 kappa g int (H - y) e:e dy / int |xi|^2 dy over the mode's strain e and displacement
// xi (a Rayleigh quotient, averaged along x), from which the test reads kappa.
//
// A modulus proportional to the hydrostatic pressure, mu = kappa rho g depth, adds to the wave's
// omega^2 its strain energy over the mode's kinetic energy (a Rayleigh quotient over the linear
// wave's displacement grad phi, phi = cosh k(y + H) cos kx): delta omega^2 = 4 k^2 <mu / rho>,
// weighted by cosh 2k(y + H), whose mean depth is tanh(kH) / (2k), so delta omega^2 / omega^2 =
// 2 kappa whatever k, H and dp. The test prints that estimate of the wave's period,
// (1 + 2 kappa)^(-1/2), from the frequency it measures.
//
// NOT MET, so disabled (--gtest_also_run_disabled_tests --gtest_filter='*SphShearStiffness*',
// about 5 min on 2 threads): docs/verification/sph-standing-wave.md has the figures.
namespace {

struct ShearCase {
  double h_factor;            // h / dp
  double p0;                  // Pa
  double displacement = 0.1;  // U / dp
  bool gravity = false;       // the wave's open tank under gravity instead (p0 unused)
};

void PrintTo(const ShearCase& c, std::ostream* os) {
  *os << "h" << c.h_factor << "dp_";
  if (c.gravity)
    *os << "hydrostatic";
  else
    *os << "p" << c.p0 << "Pa";
  *os << "_U" << c.displacement << "dp";
}

class SphShearStiffness : public testing::TestWithParam<ShearCase> {};

TEST_P(SphShearStiffness, DISABLED_ParticlesDisplacedWithoutCompressionStayAtRest) {
  const ShearCase c = GetParam();
  const double L = 0.2, H = 0.1, dp = 0.0025, U = c.displacement * dp, pi = std::numbers::pi;
  SphOptions o = wave_tank(L, H, dp, c.h_factor);
  if (!c.gravity) o = sphtest::closed_tank(2, {L, H, 0.0}, dp, c.h_factor, o.sound_speed);  // closed at H by a lid
  o.threads = 2;
  SphSetup setup = setup_from(o);
  ParticleArrays& p = setup.particles;
  const double rho0 = setup.settings.eos.density(c.p0);
  const double a = pi / L, b = pi / H;
  // The displacement curl(psi) U / b: at most U along x; zero normal component on the walls.
  auto shape = [&](double x, double y) {
    return std::array<double, 2>{std::sin(a * x) * std::cos(b * y), -(a / b) * std::cos(a * x) * std::sin(b * y)};
  };
  std::vector<std::array<double, 2>> rest(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!c.gravity) p.rho[i] = p.rho_prev[i] = rho0;  // else the scene's hydrostatic densities
    ASSERT_LT(p.id[i], p.size()) << "a scene numbers its particles 0..n-1";
    rest[p.id[i]] = {p.x[i], p.y[i]};
    if (p.kind[i] != Kind::fluid) continue;
    const auto s = shape(p.x[i], p.y[i]);
    p.x[i] = p.x_ref[i] = p.x[i] + U * s[0];
    p.y[i] = p.y_ref[i] = p.y[i] + U * s[1];
  }
  FlowSolver solver(std::move(setup.settings), std::move(p));
  auto mode = [&] {  // the displacement's projection on the shape, in units of U
    const auto& q = solver.particles();
    double num = 0.0, den = 0.0;
    for (std::size_t i = 0; i < q.size(); ++i) {
      if (q.kind[i] != Kind::fluid) continue;
      const auto& r = rest[q.id[i]];
      const auto s = shape(r[0], r[1]);
      num += (q.x[i] - r[0]) * s[0] + (q.y[i] - r[1]) * s[1];
      den += s[0] * s[0] + s[1] * s[1];
    }
    return num / (den * U);
  };
  std::vector<double> zeros;
  double m_prev = 1.0, t_prev = 0.0, worst = 1.0, worst_time = 0.0;  // worst: the mode furthest from U
  StepReport report;
  while (solver.time() < 3.0) {
    if (const auto bad = solver.advance(report)) {
      ADD_FAILURE() << bad->message;
      return;
    }
    const double t = solver.time(), m = mode();
    if ((m > 0) != (m_prev > 0)) zeros.push_back(t_prev + (t - t_prev) * m_prev / (m_prev - m));
    if (std::fabs(m - 1.0) > std::fabs(worst - 1.0)) {
      worst = m;
      worst_time = t;
    }
    m_prev = m;
    t_prev = t;
  }
  std::printf("shear mode, h = %g dp, %s, U = %g dp: displacement %.2f U at t = %.2f s", c.h_factor,
              c.gravity ? "open tank, hydrostatic" : ("p0 = " + std::to_string(int(c.p0)) + " Pa").c_str(),
              c.displacement, worst, worst_time);
  if (zeros.size() >= 3) {
    const double omega = pi * double(zeros.size() - 1) / (zeros.back() - zeros.front());
    // omega^2 per unit kappa: (a^2 + b^2) p0 / rho at uniform pressure; under gravity the
    // Rayleigh quotient with mu / rho = g (H - y), by the midpoint rule over the depth.
    double per_kappa = (a * a + b * b) * c.p0 / rho0;
    if (c.gravity) {
      double strain = 0.0, displacement = 0.0;
      const int n = 2000;
      for (int k = 0; k < n; ++k) {
        const double y = (k + 0.5) * H / n, cy = std::cos(b * y), sy = std::sin(b * y);
        strain += (H - y) * (a * a * b * b * cy * cy + 0.25 * (a * a - b * b) * (a * a - b * b) * sy * sy);
        displacement += 0.5 * (b * b * cy * cy + a * a * sy * sy);
      }
      per_kappa = 2.0 * g * strain / displacement;
    }
    const double kappa = omega * omega / per_kappa;
    std::printf("; %zu zero crossings, omega %.2f rad/s, mu = %.4f p, the wave's period estimated at %+.1f %%",
                zeros.size(), omega, kappa, 100 * (1.0 / std::sqrt(1.0 + 2.0 * kappa) - 1.0));
  }
  std::printf("\n");
  EXPECT_NEAR(worst, 1.0, 0.05) << "an inviscid fluid's particles, displaced without compression, stay put";
}

// The standing wave's h/dp 1.0, 1.3 (the dam break's) and 2.0 at its mean pressure; 1.0 at four
// times that pressure (mu proportional to p0: omega doubles) and at a tenth of the displacement
// (linear: the same omega); 1.3 at a tenth of the displacement (whether it grows by itself); 1.0
// in the wave's open tank under gravity; 1.5 and 1.7 (the least wave error), 1.7 from a tenth of
// the displacement.
INSTANTIATE_TEST_SUITE_P(Cases, SphShearStiffness,
                         testing::Values(ShearCase{1.0, 500.0}, ShearCase{1.3, 500.0}, ShearCase{2.0, 500.0},
                                         ShearCase{1.0, 2000.0}, ShearCase{1.0, 500.0, 0.01},
                                         ShearCase{1.3, 500.0, 0.01}, ShearCase{1.3, 2000.0},
                                         ShearCase{1.0, 0.0, 0.1, true}, ShearCase{1.5, 500.0}, ShearCase{1.7, 500.0},
                                         ShearCase{1.7, 500.0, 0.01}));

}  // namespace
