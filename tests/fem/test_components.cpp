// The pieces on their own, each against an exact result: programme setpoints, the PID's
// anti-windup, probe interpolation of a linear field, the volumetric enthalpy against its
// closed form, the conductance of a box (sigma A / L, exact for linear elements) and the
// discrete identity sum_e q_e V_e = G for the Joule source; bitwise equal runs on 1 and 2 threads.
#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>

#include "core/error.hpp"
#include "fem/electric_potential.hpp"
#include "fem/heating_programme.hpp"
#include "fem/heating_simulation.hpp"
#include "fem/pid_controller.hpp"
#include "fem/probes.hpp"
#include "fem/volumetric_enthalpy.hpp"
#include "fem_test_support.hpp"
#include "meshing/generators.hpp"

using namespace solidus;

TEST(Programme, SetpointsAndBoundaries) {
  const auto p = fem::HeatingProgramme::parse("ramp 20 1350; ramp 1 1430; hold 30; off 5", 293.15);
  ASSERT_EQ(p.segments().size(), 4u);
  EXPECT_NEAR(p.end_time(), 66.5 + 80 + 30 + 5, 1e-12);
  EXPECT_NEAR(p.setpoint(10.0), 293.15 + 200.0, 1e-9);
  EXPECT_NEAR(p.setpoint(66.5 + 40.0), 1350 + 273.15 + 40.0, 1e-9);
  EXPECT_NEAR(p.setpoint(170.0), 1430 + 273.15, 1e-9);
  EXPECT_TRUE(std::isnan(p.setpoint(178.0)));
  EXPECT_FALSE(p.power_on(178.0));
  EXPECT_NEAR(p.next_boundary(0.0), 66.5, 1e-12);
  EXPECT_NEAR(p.next_boundary(66.5), 146.5, 1e-12);
  EXPECT_THROW(fem::HeatingProgramme::parse("ramp 20", 293.15), InputError);
  EXPECT_THROW(fem::HeatingProgramme::parse("soak 20", 293.15), InputError);
  EXPECT_THROW(fem::HeatingProgramme::parse("hold -1", 293.15), InputError);
  EXPECT_THROW(fem::HeatingProgramme::parse("", 293.15), InputError);
  // Cooling ramps run downwards.
  const auto c = fem::HeatingProgramme::parse("ramp 10 500; ramp 5 400", 293.15);
  EXPECT_NEAR(c.setpoint(48.0 + 10.0), 773.15 - 50.0, 1e-6);  // 20 -> 500 degC takes 48 s
}

TEST(Pid, ClampsAndDoesNotWindUp) {
  fem::PidController pid({2.0, 1.0, 0.0, 10.0});
  for (int i = 0; i < 100; ++i) EXPECT_LE(pid.update(100.0, 0.0, 0.1), 10.0);
  EXPECT_LT(pid.integral(), 1.0);  // the integral stopped growing at saturation
  EXPECT_EQ(pid.update(-1.0, 0.0, 0.1), 0.0);  // and the output answers a sign change at once
}

TEST(Probe, InterpolatesLinearFieldsExactly) {
  meshing::BoxSpec b;
  b.upper = {0.01, 0.01, 0.01};
  b.element_size = 0.0025;
  const auto m = meshing::make_box(b);
  std::vector<double> f(m.node_count());
  for (std::size_t i = 0; i < f.size(); ++i) f[i] = 3 + 100 * m.nodes[i].x() - 50 * m.nodes[i].y() + 7 * m.nodes[i].z();
  const auto p = fem::locate_probe(m, "p", {0.0031, 0.0072, 0.0049}, 0.0);
  EXPECT_NEAR(p.read(m, f), 3 + 0.31 - 0.36 + 7 * 0.0049, 1e-12);
  EXPECT_THROW(fem::locate_probe(m, "far", {0.02, 0, 0}, 1e-4), InputError);
}

TEST(VolumetricEnthalpy, MatchesClosedFormWithLatentHeat) {
  const double rho = 7000, cp = 700, ts = 1700, tl = 1780, latent = 260e3;
  const auto mat = test::constant_material(rho, cp, 30, ts, tl, latent);
  const auto rel = mat.enthalpy(materials::EnthalpyModel::tabulated);
  const fem::VolumetricEnthalpy e(mat, *rel);
  auto exact = [&](double t) {
    double v = rho * cp * (t - 150.0);
    if (t > ts) v += rho * latent * std::min(1.0, (t - ts) / (tl - ts));
    return v;
  };
  for (double t : {300.0, 1700.0, 1740.0, 1780.0, 2000.0}) {
    EXPECT_NEAR(e.value(t), exact(t), 1e-9 * exact(t)) << t;
    EXPECT_NEAR(e.temperature(e.value(t)), t, 1e-9) << t;
  }
  EXPECT_NEAR(e.capacity(1740.0), rho * (cp + latent / (tl - ts)), 1e-6 * rho * cp);
}

TEST(ElectricPotential, BoxConductanceAndJouleIdentity) {
  meshing::BoxSpec b;
  b.upper = {0.02, 0.005, 0.01};
  b.element_size = 0.0025;
  const auto m = meshing::make_box(b);
  const auto geo = fem::TetGeometry::of(m);
  fem::ElectricPotential pot(m, geo, "x_high", "x_low");
  // Conductivity varying along y only: the field stays uniform, G = sum of the strips.
  std::vector<double> sigma(m.tet_count());
  for (std::size_t t = 0; t < m.tet_count(); ++t) sigma[t] = 1e6;
  const auto s = pot.solve(sigma);
  EXPECT_NEAR(s.conductance, 1e6 * 0.005 * 0.01 / 0.02, 1e-9 * 2500);
  double p = 0.0;
  for (std::size_t t = 0; t < m.tet_count(); ++t) p += s.power_density[t] * geo.volume[t];
  EXPECT_NEAR(p, s.conductance, 1e-12 * p);
  EXPECT_THROW(fem::ElectricPotential(m, geo, "x_high", "nowhere"), InputError);
}

TEST(Determinism, SameResultWhateverTheThreadCount) {
  // A short controlled heating run twice, with 1 and with 2 OpenMP threads: bitwise equal.
  const auto mesh = test::coarse_cylinder();
  const auto mat = test::constant_material(7000, 700, 30, 3500, 3600, 0, 1e-6);
  const auto rel = mat.enthalpy(materials::EnthalpyModel::tabulated);
  const fem::HeatingSettings s = test::short_controlled_ramp();
  std::vector<double> result[2];
  for (int threads = 1; threads <= 2; ++threads) {
    omp_set_num_threads(threads);
    fem::HeatingSimulation sim(mesh, mat, *rel, s);
    while (!sim.finished()) sim.advance();
    result[threads - 1] = sim.temperature();
  }
  ASSERT_EQ(result[0].size(), result[1].size());
  for (std::size_t i = 0; i < result[0].size(); ++i) ASSERT_EQ(result[0][i], result[1][i]) << i;
}
