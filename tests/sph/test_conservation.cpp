// Conservation laws of the pair loop: with no gravity and no walls, the symmetric pressure and
// viscous terms conserve total linear momentum (to float round-off) and the continuity
// equation conserves mass exactly (masses are constant).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sph/solver.hpp"

using namespace solidus::sph;

struct Variant {
  int dim;
  Integrator integrator;
  KernelType kernel;
};

// Every integrator and kernel, in 2D and 3D.
TEST(SphConservation, MomentumOfAFreeBlob) {
  for (const Variant v : {Variant{2, Integrator::verlet, KernelType::wendland_c2},
                          Variant{3, Integrator::verlet, KernelType::wendland_c2},
                          Variant{2, Integrator::symplectic, KernelType::wendland_c2},
                          Variant{3, Integrator::symplectic, KernelType::cubic_spline},
                          Variant{2, Integrator::verlet, KernelType::cubic_spline}}) {
    const int dim = v.dim;
    SolverSettings s;
    s.integrator = v.integrator;
    s.terms.kernel = v.kernel;
    s.terms.dim = dim;
    s.terms.h = 0.013;
    s.terms.laminar.nu = 1e-3f;
    s.eos.rho_ref = 1000.0;
    s.eos.c0 = 20.0;
    s.gravity = {0, 0, 0};
    s.guard.domain.lo = {-1, -1, dim == 3 ? -1.0 : 0.0};
    s.guard.domain.hi = {1, 1, dim == 3 ? 1.0 : 0.0};
    ParticleArrays p;
    const int n = dim == 2 ? 30 : 10;
    const double dp = 0.01;
    for (int k = 0; k < (dim == 3 ? n : 1); ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const std::size_t m = p.size();
          p.resize(m + 1);
          p.x[m] = p.x_ref[m] = i * dp;
          p.y[m] = p.y_ref[m] = j * dp;
          p.z[m] = p.z_ref[m] = dim == 3 ? k * dp : 0.0;
          // A swirl plus a compression: every term of the pair loop is active.
          p.vx[m] = p.vx_prev[m] = std::sin(7.0 * p.y[m]) + 0.3;
          p.vy[m] = p.vy_prev[m] = -std::sin(5.0 * p.x[m]);
          p.rho[m] = p.rho_prev[m] = 1000.0 * (1.0 + 0.01 * std::cos(9.0 * p.x[m]));
          p.mass[m] = 1000.0 * std::pow(dp, dim);
          p.rho_ref[m] = 1000.0;
          p.nu[m] = 1e-3;
          p.id[m] = m;
        }
    auto momentum = [](const ParticleArrays& q, int axis) {
      double s = 0.0;
      for (std::size_t i = 0; i < q.size(); ++i) s += q.mass[i] * (axis == 0 ? q.vx[i] : q.vy[i]);
      return s;
    };
    double mass = 0.0;
    for (double m : p.mass) mass += m;
    FlowSolver solver(s, p);
    const double px0 = momentum(solver.particles(), 0), py0 = momentum(solver.particles(), 1);
    StepReport r;
    for (int step = 0; step < 200; ++step) ASSERT_FALSE(solver.advance(r).has_value());
    // Reference scale: the momentum of the swirl, sum m |v|.
    double scale = 0.0;
    for (std::size_t i = 0; i < solver.particles().size(); ++i)
      scale += solver.particles().mass[i] * std::hypot(solver.particles().vx[i], solver.particles().vy[i]);
    const std::string what = std::to_string(dim) + "D " + to_string(v.integrator) + " " + to_string(v.kernel);
    EXPECT_NEAR(momentum(solver.particles(), 0), px0, 1e-5 * scale) << what;
    EXPECT_NEAR(momentum(solver.particles(), 1), py0, 1e-5 * scale) << what;
    double mass1 = 0.0;
    for (double m : solver.particles().mass) mass1 += m;
    EXPECT_EQ(mass1, mass);
  }
}
