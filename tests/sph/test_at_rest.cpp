// A fluid at rest should stay at rest. SPH particles started on a lattice under pressure do not
// always: the symmetric pressure force makes the lattice unstable at some h/dp, and the
// particles rearrange by themselves. lattice_stability.hpp predicts where and how fast, from the
// kernel sums alone; these tests hold the solver to it.
//
// - SphLatticeAnalysis: the analysis itself, against a direct sum of the pressure force over
//   displaced particles with libcommon's kernel gradient.
// - SphLatticeAtRest: water in a closed tank at a uniform 2 000 Pa, no gravity, no artificial
//   viscosity. Where the analysis finds the lattice unstable, its fastest mode, seeded at 1e-4 dp,
//   must grow at the analysis's rate for the tank's envelope (within 10 %); where it finds the
//   lattice stable, a random displacement of 1e-4 dp must not grow.
// - SphHydrostaticTankAtRest: the hydrostatic tank's case (gravity, alpha = 0.1, density
//   diffusion) to 6 s. Stable lattices stay put; unstable ones (the default h = 1.3 dp among
//   them) rearrange, into a hexagonal lattice exactly where the analysis finds that stable.
// - SphLatticeAnalysis.DISABLED_PrintStabilityMap: the h/dp ranges of stability that
//   docs/verification/sph-at-rest.md quotes, for the solver's lattices and solidus-seed's hcp.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdint>
#include <cstdio>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "lattice_stability.hpp"
#include "sph_test_support.hpp"

using namespace solidus;
using namespace solidus::sph;
using lattice::Lattice;
using lattice::LatticeDynamics;

namespace {

// The pressure term of D(k) (D at p = 1 less D at p = 0), applied to a real mode u cos(k.r),
// against the acceleration of the particle at the origin summed directly over a patch of the
// lattice displaced by +-eps u cos(k.r), with libcommon's kernel gradient (float, as the pair loop).
template <class Kernel>
double direct_sum_mismatch(KernelType type, Lattice l, double h, const Eigen::VectorXd& k, const Eigen::VectorXd& u) {
  const LatticeDynamics with_p(type, l, h, 1.0), without_p(type, l, h, 0.0);
  const Eigen::VectorXd predicted = -(with_p.matrix(k) - without_p.matrix(k)).real() * u;
  const Kernel W(h);
  const int d = int(k.size()), n = int(std::ceil(2.0 * h)) + 1;
  const double eps = 1e-2;  // in dp: round-off (float) and the cubic term both near 1e-4 of the result
  auto acceleration = [&](double sign) {
    // a_0 = -sum_j m (p/rho^2 + p/rho^2) grad_0 W_0j with p = rho = m = 1
    Eigen::VectorXd a = Eigen::VectorXd::Zero(d);
    const Eigen::VectorXd r0 = sign * eps * u;  // cos(k.0) = 1
    std::vector<int> idx(d, -n);
    for (;;) {
      Eigen::VectorXd r(d);
      for (int c = 0; c < d; ++c) r[c] = idx[c];
      if (r.squaredNorm() > 0) {
        r += sign * eps * std::cos(k.dot(r)) * u;
        const Eigen::VectorXd sep = r0 - r;
        a -= 2.0 * double(W.gradient_factor(float(sep.norm()))) * sep;
      }
      int c = 0;
      while (c < d && ++idx[c] > n) idx[c++] = -n;
      if (c == d) break;
    }
    return a;
  };
  const Eigen::VectorXd summed = (acceleration(1.0) - acceleration(-1.0)) / (2.0 * eps);
  return (summed - predicted).norm() / predicted.norm();
}

TEST(SphLatticeAnalysis, MatchesADirectSumOverDisplacedParticles) {
  // Wave vectors across the zone, modes neither along nor across them.
  for (const double h : {1.0, 1.3, 1.7, 2.2}) {  // cubic spline: 1.3 to 2.2
    Eigen::VectorXd k2(2), u2(2), k3(3), u3(3);
    k2 << 0.9, 2.3;
    u2 << 0.6, -0.8;
    k3 << 0.4, 3.1, 1.7;
    u3 << 0.48, 0.6, -0.64;
    EXPECT_LT(direct_sum_mismatch<WendlandC2<2>>(KernelType::wendland_c2, Lattice::square, h, k2, u2), 1e-3) << h;
    EXPECT_LT(direct_sum_mismatch<WendlandC2<3>>(KernelType::wendland_c2, Lattice::simple_cubic, h, k3, u3), 1e-3)
        << h;
    // At h = dp the nearest neighbours sit on the spline's joint q = 1, where its third
    // derivative jumps: the difference quotient converges only linearly in eps there.
    if (h != 1.0) {
      EXPECT_LT(direct_sum_mismatch<CubicSpline<2>>(KernelType::cubic_spline, Lattice::square, h, k2, u2), 1e-3) << h;
    }
  }
  // The compression term in the continuum limit: a long longitudinal wave travels at c0 (here
  // 1), to within the lattice's density-sum error (a few % at h = 1.3 dp in 2D).
  for (const Lattice l : {Lattice::square, Lattice::hexagonal, Lattice::simple_cubic, Lattice::hcp}) {
    const int d = lattice::geometry(l).dim();
    const LatticeDynamics D(KernelType::wendland_c2, l, 1.7, 0.0);
    Eigen::VectorXd k = Eigen::VectorXd::Zero(d);
    k[0] = 0.01;
    const Eigen::VectorXd lambda =
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd>(D.matrix(k), Eigen::EigenvaluesOnly).eigenvalues();
    EXPECT_NEAR(lambda[lambda.size() - 1] / (k[0] * k[0]), 1.0, 0.03) << lattice::to_string(l);
    // hcp's second sublattice adds optical modes; the acoustic branch's top is the longitudinal.
    if (l != Lattice::hcp) {
      EXPECT_NEAR(lambda[0] / (k[0] * k[0]), 0.0, 1e-9) << lattice::to_string(l);
    }
  }
}

struct AtRestCase {
  int dim;
  double h_factor;
};

void PrintTo(const AtRestCase& c, std::ostream* os) {
  *os << c.dim << "D_h" << c.h_factor << "dp";
}

class SphLatticeAtRest : public testing::TestWithParam<AtRestCase> {};

TEST_P(SphLatticeAtRest, DisplacementGrowsAtTheRateOfTheLinearAnalysis) {
  const AtRestCase c = GetParam();
  const double dp = 0.0025, c0 = 10.0, p0 = 2000.0;
  // 2D: 0.2 x 0.1 m (80 x 40 particles); 3D: a 0.075 m cube (30^3).
  const std::array<double, 3> size = c.dim == 2 ? std::array{0.2, 0.1, 0.0} : std::array{0.075, 0.075, 0.075};
  SphOptions o = sphtest::closed_tank(c.dim, size, dp, c.h_factor, c0);
  o.alpha = 0.0;  // the analysis has no damping
  o.threads = 2;
  SphSetup setup = setup_from(o);
  ParticleArrays& p = setup.particles;
  const double rho0 = setup.settings.eos.density(p0);
  double mass = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::fluid) mass = p.mass[i];
  // The analysis in its units (dp = rho = c0 = 1): the pressure term scales with
  // (p / rho) (m / rho) / (c0^2 dp^dim); m / rho is the particle's volume, dp^dim here to 2 %.
  const double p_scaled = p0 / rho0 * (mass / rho0) / (c0 * c0 * std::pow(dp, c.dim));
  const LatticeDynamics dynamics(KernelType::wendland_c2, c.dim == 2 ? Lattice::square : Lattice::simple_cubic,
                                 c.h_factor, p_scaled);
  const auto least = dynamics.least(c.dim == 2 ? 48 : 16);
  const double sigma = least.growth_rate(c0, dp);
  // The tank holds N_a particles along each axis, and its walls do not move: its fastest mode
  // is the lattice's under an envelope, sin(pi x / (N dp)) or so, which moves k by pi / N off
  // the zone's centre or edge. The analysis there is the reference: 14 % below the lattice's
  // rate at h = 1.1 dp in 2D, where the rate falls steeply off k, under 4 % elsewhere. (In 3D at
  // 1.3 dp the measured rate is still 6.5 % below it, 13 % in a cube of 20^3: the tank's size,
  // which this envelope does not fully capture.)
  Eigen::VectorXd k_box = least.k;
  for (int a = 0; a < c.dim; ++a) {
    const double n = size[a] / dp, pi = std::numbers::pi;
    if (std::fabs(k_box[a]) < 1e-9) k_box[a] = pi / n;
    if (std::fabs(k_box[a] - pi) < 1e-9) k_box[a] = pi - pi / n;
  }
  lattice::LeastStiffness box;
  box.lambda =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd>(dynamics.matrix(k_box), Eigen::EigenvaluesOnly).eigenvalues()[0];
  const double sigma_box = box.growth_rate(c0, dp);
  // The fastest mode, e cos(k.r): D is real for these one-site lattices, so e is real up to a phase.
  const Eigen::VectorXcd unit = least.mode / least.mode.norm();
  const Eigen::VectorXd e = unit.real().norm() > 0.5 ? Eigen::VectorXd(unit.real()) : Eigen::VectorXd(unit.imag());
  // k.r from a lattice site (the sites sit at dp/2 from the walls: cos(k.r) from the wall
  // would vanish on every site of a mode at the zone's edge, k dp = pi).
  std::array<double, 3> origin{0, 0, 0};
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::fluid) origin = {p.x[i], p.y[i], p.z[i]};
  auto phase = [&](const std::array<double, 3>& r) {
    double kr = 0.0;
    for (int a = 0; a < c.dim; ++a) kr += least.k[a] * (r[a] - origin[a]) / dp;
    return kr;
  };

  // The start: where the analysis finds the lattice unstable, displaced by that mode, 1e-4 dp
  // at most, with its velocity; else at random by up to 1e-4 dp along each axis, which excites
  // every mode.
  std::mt19937_64 random(20261215);  // its raw output is fixed by the standard
  auto uniform = [&] { return double(random() >> 11) * 0x1.0p-53 * 2.0 - 1.0; };
  const double H = c.h_factor * dp;
  std::vector<std::array<double, 3>> lattice_site(p.size());
  std::vector<char> inside(p.size(), 0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.rho[i] = p.rho_prev[i] = rho0;
    if (p.kind[i] != Kind::fluid) continue;
    const std::array<double, 3> r{p.x[i], p.y[i], p.z[i]};
    lattice_site[p.id[i]] = r;
    // The interior: at least 3 h from every wall, where the lattice is the analysis's.
    bool in = true;
    for (int a = 0; a < c.dim; ++a) in = in && r[a] > 3 * H && r[a] < size[a] - 3 * H;
    inside[p.id[i]] = in;
    std::array<double, 3> u{0, 0, 0};
    for (int a = 0; a < c.dim; ++a) u[a] = least.stable() ? 1e-4 * uniform() : 1e-4 * e[a] * std::cos(phase(r));
    p.x[i] = p.x_ref[i] = p.x[i] + u[0] * dp;
    p.y[i] = p.y_ref[i] = p.y[i] + u[1] * dp;
    p.z[i] = p.z_ref[i] = p.z[i] + u[2] * dp;
    // The growing mode's velocity, sigma u: the mode then grows as e^{sigma t} from t = 0.
    p.vx[i] = p.vx_prev[i] = sigma * u[0] * dp;
    p.vy[i] = p.vy_prev[i] = sigma * u[1] * dp;
    p.vz[i] = p.vz_prev[i] = sigma * u[2] * dp;
  }

  FlowSolver solver(std::move(setup.settings), std::move(p));
  // The interior's displacement from the lattice, in dp: its rms, and its projection on the
  // fastest mode (per particle).
  auto measure = [&] {
    const auto& q = solver.particles();
    double sum2 = 0.0;
    std::complex<double> projected = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < q.size(); ++i) {
      if (q.kind[i] != Kind::fluid || !inside[q.id[i]]) continue;
      const auto& s = lattice_site[q.id[i]];
      const double d[3] = {q.x[i] - s[0], q.y[i] - s[1], q.z[i] - s[2]};
      double along = 0.0;
      for (int a = 0; a < c.dim; ++a) along += d[a] * e[a];
      sum2 += d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
      projected += along * std::polar(1.0, -phase(s));
      ++n;
    }
    return std::pair{std::sqrt(sum2 / n) / dp, std::abs(projected) / (n * dp)};
  };
  const double initial = measure().first;
  // Unstable: the mode's amplitude is fitted while the displacement grows from 1e-3 to 1e-2 dp
  // (linear still; by then the envelope has settled to the tank's), at most 15 e-folds.
  // Stable: as long as the slower instabilities of the other cases take to grow 300-fold.
  const double end = least.stable() ? (c.dim == 2 ? 0.25 : 0.08) : 15.0 / sigma;
  double largest = initial, st = 0, sy = 0, stt = 0, sty = 0;
  int fitted = 0;
  StepReport report;
  while (solver.time() < end) {
    if (const auto bad = solver.advance(report)) {
      ADD_FAILURE() << bad->message;
      return;
    }
    const auto [r, a] = measure();
    const double t = solver.time();
    largest = std::max(largest, r);
    if (r > 1e-2) break;
    if (!least.stable() && r >= 1e-3) {
      st += t;
      sy += std::log(a);
      stt += t * t;
      sty += t * std::log(a);
      ++fitted;
    }
  }
  const double measured = fitted > 2 ? (fitted * sty - st * sy) / (fitted * stt - st * st) : 0.0;
  std::printf("%dD lattice at %g Pa, h = %g dp: analysis %s (least eigenvalue %+.3e (c0/dp)^2 at k dp = [", c.dim,
              p0, c.h_factor, least.stable() ? "stable" : "unstable", least.lambda);
  for (int a = 0; a < least.k.size(); ++a) std::printf("%s%.3f pi", a ? ", " : "", least.k[a] / std::numbers::pi);
  std::printf("], growth %.1f /s); simulated to t = %.3f s: displacement %.1e -> %.1e dp at most", sigma,
              solver.time(), initial, largest);
  if (!least.stable())
    std::printf(", the mode grows at %.1f /s (%+.1f %% against the analysis at the tank's k, %.1f /s)", measured,
                100 * (measured / sigma_box - 1), sigma_box);
  std::printf("\n");
  if (least.stable()) {
    EXPECT_LT(largest, 10.0 * initial) << "a lattice the analysis finds stable must not move by itself";
  } else {
    ASSERT_GT(fitted, 10) << "the displacement did not grow for long enough to fit";
    EXPECT_NEAR(measured / sigma_box, 1.0, 0.1) << "growth rate against the analysis";
  }
}

// 2D: the stable windows 1.0 and 1.38 dp (0.90-1.02, 1.38 and 1.98-2.00 in the map) and 2.0,
// the unstable 1.1, 1.3 (the default), 1.5 and 1.7 (DualSPHysics' usual 2D h). 3D: stable at 1.0
// and 1.42 (0.96-1.06 and 1.40-1.46), unstable at 1.3 and 1.7.
INSTANTIATE_TEST_SUITE_P(Cases, SphLatticeAtRest,
                         testing::Values(AtRestCase{2, 1.0}, AtRestCase{2, 1.1}, AtRestCase{2, 1.3},
                                         AtRestCase{2, 1.38}, AtRestCase{2, 1.5}, AtRestCase{2, 1.7},
                                         AtRestCase{2, 2.0}, AtRestCase{3, 1.0}, AtRestCase{3, 1.3},
                                         AtRestCase{3, 1.42}, AtRestCase{3, 1.7}));

// Bond orientational order psi_n over the particles `which`: |mean over its n nearest
// neighbours of e^{i n theta}|, averaged; 1 on a perfect lattice of n-fold symmetry (n = 6:
// hexagonal, 4: square), near 0.3-0.4 for a disordered 2D arrangement.
double bond_order(const ParticleArrays& q, const std::vector<std::size_t>& which, int n) {
  double sum = 0.0;
  std::vector<std::pair<double, double>> near;  // (distance^2, angle)
  for (const std::size_t i : which) {
    near.clear();
    for (std::size_t j = 0; j < q.size(); ++j)
      if (j != i) {
        const double dx = q.x[j] - q.x[i], dy = q.y[j] - q.y[i];
        near.emplace_back(dx * dx + dy * dy, std::atan2(dy, dx));
      }
    std::partial_sort(near.begin(), near.begin() + n, near.end());
    std::complex<double> s = 0.0;
    for (int k = 0; k < n; ++k) s += std::polar(1.0, n * near[k].second);
    sum += std::abs(s) / n;
  }
  return sum / double(which.size());
}

// The hydrostatic tank's case (gravity, alpha = 0.1, density diffusion) from its square lattice,
// to 6 s; the interior is the fluid 3 h from the walls and the surface.
// - Where the analysis finds the square lattice stable (1.0, 1.38, 2.0 dp), the interior stays
//   within 0.05 dp of its sites.
// - Where it does not (the default 1.3 dp among them), the interior leaves them (0.2-0.55 dp rms
//   by 3 s) and settles into another arrangement, and the analysis says which: a hexagonal one
//   (psi_6 above 0.85) where the hexagonal lattice of the same density is stable (1.3 and 1.7 dp,
//   that is 1.21 and 1.58 times its spacing), none where it is not (1.1 and 1.5 dp). 2.2 dp (2.05
//   times) is left out: the square lattice's slowest instability, it starts only after 2 s and
//   is still ordering at 12 s (psi_6 0.85; docs/verification/sph-at-rest.md).
// Not checked: when the new arrangement comes to rest. That is not the analysis's, and it
// depends on the run's last bits: at 1.3 dp the AVX-512 build's interior moves 0.018 dp over
// 4-6 s, the AVX2 and SSE2 builds' 0.09-0.10 dp; the first rests from 5 s on, the others from 17 s.
class SphHydrostaticTankAtRest : public testing::TestWithParam<double> {};

TEST_P(SphHydrostaticTankAtRest, StaysPutOrSettlesIntoTheLatticeTheAnalysisFindsStable) {
  const double h_factor = GetParam(), dp = 0.01, H = h_factor * dp, depth = 0.3;
  SphOptions o = sphtest::hydrostatic_tank(h_factor);
  SphSetup setup = setup_from(o);
  const ParticleArrays& start = setup.particles;  // until the solver takes them
  const std::size_t n_particles = start.size();
  // The analysis at the tank's mid-depth pressure, scaled as in SphLatticeAtRest (the sign of
  // the least eigenvalue does not depend on it while it is small): p / (rho c0^2) with
  // p = rho g depth / 2. The hexagonal lattice of the square's density (one particle per dp^2)
  // has the spacing dp sqrt(2 / sqrt 3).
  const double p_scaled = 9.80665 * depth / 2 / (o.sound_speed * o.sound_speed);
  const double hex_spacing = std::sqrt(2.0 / std::sqrt(3.0));
  const bool square_stable =
      LatticeDynamics(KernelType::wendland_c2, Lattice::square, h_factor, p_scaled).least(48).stable();
  const bool hex_stable =
      LatticeDynamics(KernelType::wendland_c2, Lattice::hexagonal, h_factor / hex_spacing, p_scaled).least(48).stable();
  std::vector<char> inside(n_particles, 0);
  for (std::size_t i = 0; i < n_particles; ++i) {
    inside[start.id[i]] = start.kind[i] == Kind::fluid && start.x[i] > 3 * H && start.x[i] < 0.4 - 3 * H &&
                          start.y[i] > 3 * H && start.y[i] < depth - 3 * H;
  }
  FlowSolver solver(std::move(setup.settings), std::move(setup.particles));
  // rms distance of the interior from `from` (indexed by id), in dp
  auto rms_from = [&](const std::vector<std::array<double, 2>>& from) {
    const auto& q = solver.particles();
    double sum2 = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < q.size(); ++i)
      if (inside[q.id[i]]) {
        sum2 += std::pow(q.x[i] - from[q.id[i]][0], 2) + std::pow(q.y[i] - from[q.id[i]][1], 2);
        ++n;
      }
    return std::sqrt(sum2 / n) / dp;
  };
  auto positions = [&] {
    std::vector<std::array<double, 2>> r(n_particles);
    const auto& q = solver.particles();
    for (std::size_t i = 0; i < q.size(); ++i) r[q.id[i]] = {q.x[i], q.y[i]};
    return r;
  };
  const auto sites = positions();
  std::vector<std::array<double, 2>> at_4s;
  std::printf("hydrostatic tank, h = %g dp (square lattice %s, hexagonal %s): interior rms displacement [dp] at t =",
              h_factor, square_stable ? "stable" : "unstable", hex_stable ? "stable" : "unstable");
  StepReport report;
  for (const double until : {1.0, 2.0, 3.0, 4.0, 5.0, 6.0}) {
    while (solver.time() < until)
      if (const auto bad = solver.advance(report)) {
        ADD_FAILURE() << bad->message;
        return;
      }
    std::printf(" %g s: %.3f", until, rms_from(sites));
    std::fflush(stdout);
    if (until == 4.0) at_4s = positions();
  }
  const double moved = rms_from(sites), late = rms_from(at_4s);
  std::vector<std::size_t> interior;
  const auto& q = solver.particles();
  for (std::size_t i = 0; i < q.size(); ++i)
    if (inside[q.id[i]]) interior.push_back(i);
  const double psi4 = bond_order(q, interior, 4), psi6 = bond_order(q, interior, 6);
  std::printf("; at 6 s psi_4 %.3f, psi_6 %.3f; moved %.4f dp over 4-6 s\n", psi4, psi6, late);
  if (square_stable) {
    EXPECT_LT(moved, 0.05) << "a lattice the analysis finds stable must stay put";
  } else {
    EXPECT_GT(moved, 0.1) << "a lattice the analysis finds unstable should not stay put";
    if (hex_stable) {
      EXPECT_GT(psi6, 0.85) << "the fluid should settle into the hexagonal lattice the analysis finds stable";
    } else {
      EXPECT_LT(psi6, 0.85) << "the analysis finds the hexagonal lattice unstable at this h";
    }
  }
}

// The square lattice's stable 1.0, 1.38 and 2.0 dp; its unstable 1.1, 1.3 (the default), 1.5
// and 1.7 dp.
INSTANTIATE_TEST_SUITE_P(Cases, SphHydrostaticTankAtRest, testing::Values(1.0, 1.1, 1.3, 1.38, 1.5, 1.7, 2.0));

TEST(SphLatticeAnalysis, DISABLED_PrintStabilityMap) {
  // Not a check: the figures of docs/verification/sph-at-rest.md. Stability at p / (rho c0^2) = 0.005 (the sign of
  // the least eigenvalue does not depend on it while it is small), h/dp every 0.02.
  for (const auto kernel : {KernelType::wendland_c2, KernelType::cubic_spline})
    for (const Lattice l : {Lattice::square, Lattice::hexagonal, Lattice::simple_cubic, Lattice::hcp}) {
      const int d = lattice::geometry(l).dim();
      std::printf("%s, %s lattice: stable at h/dp =", to_string(kernel).c_str(), lattice::to_string(l).c_str());
      bool open = false;
      double first = 0, last = 0;
      for (int i = 40; i <= 130; ++i) {
        const double h = 0.02 * i;
        const bool stable = LatticeDynamics(kernel, l, h, 0.005).least(d == 2 ? 48 : 16).stable();
        if (stable && !open) first = h;
        if (stable) last = h;
        if (!stable && open) std::printf(" %.2f-%.2f", first, last);
        open = stable;
      }
      if (open) std::printf(" %.2f-%.2f", first, last);
      std::printf("\n");
      std::fflush(stdout);
    }
  // The long-wavelength shear stiffness, mu / p = t.D_p.t / |k|^2 in these units (p = rho = 1),
  // for SphShearStiffness's mode in its closed tank (k = (pi / L, pi / H), L = 0.2 m, H = 0.1 m,
  // dp = 2.5 mm; t across k).
  for (const double h : {1.0, 2.0}) {
    Eigen::VectorXd k(2), t(2);
    k << std::numbers::pi * 0.0025 / 0.2, std::numbers::pi * 0.0025 / 0.1;
    t << -k[1], k[0];
    t /= t.norm();
    const LatticeDynamics with_p(KernelType::wendland_c2, Lattice::square, h, 1.0),
        without_p(KernelType::wendland_c2, Lattice::square, h, 0.0);
    const Eigen::MatrixXd Dp = (with_p.matrix(k) - without_p.matrix(k)).real();
    std::printf("square lattice, h = %g dp: shear stiffness of the closed tank's mode mu / p = %.4f\n", h,
                t.dot(Dp * t) / k.squaredNorm());
  }
}

}  // namespace
