// HeatingSimulation::advance with an extra nodal heat source (the FE side of the FE-SPH
// coupling): an insulated, unpowered body heated only by that source gains exactly its energy
// and, the source spread by the lumped nodal volumes, stays uniform at T0 + P t / (rho c_p V);
// a zero or null source leaves every step bitwise as without it; the energy balance counts the
// source; a resumed coupled run equals the uninterrupted one.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "fem/heating_simulation.hpp"
#include "fem_test_support.hpp"
#include "meshing/generators.hpp"

using namespace solidus;

namespace {

// Lumped nodal volumes [m^3]: a quarter of each tetrahedron's volume at each of its nodes
// (computed here from the coordinates, not by the solver's geometry).
std::vector<double> lumped_volumes(const mesh::TetMesh& mesh) {
  std::vector<double> m(mesh.node_count(), 0.0);
  for (const auto& tet : mesh.tets) {
    const Eigen::Vector3d a = mesh.nodes[tet[0]], b = mesh.nodes[tet[1]], c = mesh.nodes[tet[2]], d = mesh.nodes[tet[3]];
    const double v = std::abs((b - a).cross(c - a).dot(d - a)) / 6.0;
    for (auto n : tet) m[n] += 0.25 * v;
  }
  return m;
}

mesh::TetMesh small_box() {
  meshing::BoxSpec b;
  b.upper = {0.010, 0.005, 0.005};
  b.element_size = 0.00125;
  return meshing::make_box(b);
}

fem::HeatingSettings box_settings(const std::string& programme) {
  fem::HeatingSettings s;
  s.programme = programme;
  s.electrode_high = "x_high";
  s.electrode_low = "x_low";
  s.control_point = {0.005, 0.0025, 0.0025};
  s.coupled_heat = true;
  return s;
}

// Bit for bit, NaN (a row without a setpoint) included.
bool bitwise_equal(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

void expect_same_state(const fem::HeatingSimulation& a, const fem::HeatingSimulation& b) {
  const io::SolverState sa = a.state(), sb = b.state();
  for (const auto& [name, values] : sa.reals) {
    if (name == "coupled_heat") continue;
    ASSERT_TRUE(sb.reals.count(name)) << name;
    EXPECT_TRUE(bitwise_equal(values, sb.reals.at(name))) << name;
  }
  EXPECT_EQ(sa.integers, sb.integers);
  EXPECT_TRUE(bitwise_equal(a.temperature(), b.temperature()));
  auto same_series = [](const io::Series& x, const io::Series& y, const char* series) {
    ASSERT_EQ(x.names, y.names) << series;
    for (std::size_t c = 0; c < x.columns.size(); ++c) EXPECT_TRUE(bitwise_equal(x.columns[c], y.columns[c])) << series << " " << x.names[c];
  };
  same_series(a.probe_series(), b.probe_series(), "probes");
  same_series(a.control_series(), b.control_series(), "control");
  for (const auto& name : a.energy_series().names)
    EXPECT_TRUE(bitwise_equal(a.energy_series().column(name), b.energy_series().column(name))) << name;
}

}  // namespace

TEST(CoupledHeat, InsulatedBodyGainsThePowerOfTheSourceAndStaysUniform) {
  const double rho = 7000, cp = 700, k = 30, t0 = 293.15, power = 100.0;  // W
  const auto mesh = small_box();
  const auto mat = test::constant_material(rho, cp, k);  // solidus at 3500 K: no latent heat here
  const auto rel = mat.enthalpy(materials::EnthalpyModel::tabulated);
  // Power off all along, no loss listed: no Joule heat, an insulated body.
  fem::HeatingSimulation sim(mesh, mat, *rel, box_settings("off 20"));
  const auto volumes = lumped_volumes(mesh);
  double volume = 0.0;
  for (double v : volumes) volume += v;
  std::vector<double> source(volumes.size());
  for (std::size_t i = 0; i < volumes.size(); ++i) source[i] = power * volumes[i] / volume;
  double worst_uniform = 0.0, worst_energy = 0.0;
  while (!sim.finished()) {
    sim.advance(&source);
    const double t = sim.time(), expected = t0 + power * t / (rho * cp * volume);
    for (double temperature : sim.temperature())
      worst_uniform = std::max(worst_uniform, std::abs(temperature - expected));
    const auto& e = sim.energy_series();
    worst_energy = std::max(worst_energy, std::abs(e.column("enthalpy_change").back() - power * t));
    ASSERT_NEAR(e.column("coupled_heat").back(), power * t, 1e-12 * power * t);
    ASSERT_EQ(e.column("joule_energy").back(), 0.0);
  }
  const double t = sim.time(), rise = power * t / (rho * cp * volume);
  std::printf("insulated body, %g W for %g s (%lld steps): rise %.6f K; largest |T - (T0 + P t/(rho c_p V))| %.3e K, "
              "largest |dH - P t| %.3e J of %g J\n",
              power, t, static_cast<long long>(sim.step_count()), rise, worst_uniform, worst_energy, power * t);
  EXPECT_NEAR(t, 20.0, 1e-9);
  ASSERT_GT(rise, 1000.0);  // a real test: well away from T0, still below the solidus
  ASSERT_LT(t0 + rise, mat.solidus);
  // Each step's Newton iteration stops within the tolerance on the temperature update, which
  // bounds the errors by that times the steps taken (energy: times rho c_p V). Here e(T) is
  // linear and a uniform field conducts nothing, so the discrete solution is the uniform one
  // itself and only round-off is left: 1e-12 of the values.
  const double steps = double(sim.step_count()), tol = fem::NonlinearSettings{}.tolerance_K;
  EXPECT_LE(worst_uniform, std::min(steps * tol, 1e-12 * (t0 + rise)));
  EXPECT_LE(worst_energy, std::min(steps * tol * rho * cp * volume, 1e-12 * rho * cp * volume * (t0 + rise)));
  EXPECT_LE(std::abs(sim.energy_series().column("balance_error").back()), 1e-9 * power * t);
}

TEST(CoupledHeat, AZeroOrNullSourceChangesNothing) {
  const auto mesh = test::coarse_cylinder();
  const auto mat = test::constant_material(7000, 700, 30, 3500, 3600, 0, 1e-6);
  const auto rel = mat.enthalpy(materials::EnthalpyModel::tabulated);
  const fem::HeatingSettings plain = test::short_controlled_ramp();
  fem::HeatingSettings coupled = plain;
  coupled.coupled_heat = true;
  fem::HeatingSimulation without(mesh, mat, *rel, plain), zero(mesh, mat, *rel, coupled), null(mesh, mat, *rel, coupled);
  const std::vector<double> zeros(mesh.node_count(), 0.0);
  while (!without.finished()) {
    without.advance();
    zero.advance(&zeros);
    null.advance(nullptr);
  }
  ASSERT_GT(without.step_count(), 20);
  expect_same_state(without, zero);
  expect_same_state(without, null);
  for (double c : zero.energy_series().column("coupled_heat")) EXPECT_EQ(c, 0.0);
  // Without coupled_heat the series has no such column, and a source is refused.
  const auto& names = without.energy_series().names;
  EXPECT_EQ(std::find(names.begin(), names.end(), "coupled_heat"), names.end());
  EXPECT_THROW(without.advance(&zeros), std::invalid_argument);
  const std::vector<double> short_source(3, 1.0);
  EXPECT_THROW(zero.advance(&short_source), std::invalid_argument);
}

TEST(CoupledHeat, TheBalanceCountsTheSourceAndAResumeEqualsTheUninterruptedRun) {
  // Joule heating (open loop), radiation and a source on the nodes of one end: what the
  // source brings closes the balance, and a run restored halfway goes on bit for bit.
  const auto mesh = small_box();
  const auto mat = test::constant_material(7000, 700, 30);
  const auto rel = mat.enthalpy(materials::EnthalpyModel::tabulated);
  fem::HeatingSettings s = box_settings("");
  s.fixed_voltage = 0.05;
  s.end_time = 4.0;
  s.losses = {{fem::LossKind::radiation, "y_high", 0.85, 293.15}};
  std::vector<double> source(mesh.node_count(), 0.0);
  for (std::size_t i = 0; i < mesh.node_count(); ++i)
    if (mesh.nodes[i].x() < 0.003) source[i] = 2.0;  // W per node
  fem::HeatingSimulation whole(mesh, mat, *rel, s), first(mesh, mat, *rel, s);
  while (!whole.finished()) whole.advance(&source);
  const auto& e = whole.energy_series();
  const double joule = e.column("joule_energy").back(), coupled = e.column("coupled_heat").back();
  const double dh = e.column("enthalpy_change").back(), loss = e.column("loss_y_high").back();
  double total = 0.0;
  for (double q : source) total += q;
  std::printf("balance: Joule %.4f J, coupled %.4f J, enthalpy change %.4f J, radiation %.4f J, error %.3e J\n", joule,
              coupled, dh, loss, e.column("balance_error").back());
  EXPECT_GT(joule, 0.0);
  EXPECT_GT(loss, 0.0);
  EXPECT_NEAR(coupled, total * 4.0, 1e-12 * total * 4.0);
  EXPECT_NEAR(joule + coupled - dh - loss, e.column("balance_error").back(), 1e-9 * (joule + coupled));
  EXPECT_LE(std::abs(e.column("balance_error").back()), 1e-6 * (joule + coupled));
  // Halfway, through the state and the series, into a new simulation.
  while (first.step_count() < whole.step_count() / 2) first.advance(&source);
  fem::HeatingSimulation resumed(mesh, mat, *rel, s);
  resumed.restore(first.state(), first.probe_series(), first.energy_series(), first.control_series(), "the first half");
  while (!resumed.finished()) resumed.advance(&source);
  expect_same_state(whole, resumed);
  EXPECT_EQ(whole.state().reals.at("coupled_heat"), resumed.state().reals.at("coupled_heat"));
}
