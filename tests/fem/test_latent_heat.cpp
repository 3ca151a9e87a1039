// Latent heat through the enthalpy: a box heated adiabatically by a uniform Joule source at
// constant power (fixed voltage, constant resistivity, so Q = sigma (V/L)^2 everywhere) must
// reach the solidus at t_s = rho c_p (T_s - T_0) Vol / P and leave the mushy range at
// t_l = t_s + rho (c_p (T_l - T_s) + L) Vol / P (seed Eq. 9: t_s + rho L Vol / P, its mushy range
// holds no sensible heat). Within 1 %, for both enthalpy models.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fem/heating_simulation.hpp"
#include "fem_test_support.hpp"
#include "meshing/generators.hpp"

using namespace solidus;

namespace {
// The time the probe passes `level`, interpolated linearly in enthalpy within the step that
// crosses it (at constant power the enthalpy, not the temperature, is linear in time inside a
// step that crosses the solidus or liquidus kink).
double crossing(const std::vector<double>& time, const std::vector<double>& t, double level,
                const fem::VolumetricEnthalpy& e) {
  for (std::size_t i = 1; i < t.size(); ++i)
    if (t[i - 1] < level && t[i] >= level) {
      const double a = e.value(t[i - 1]), b = e.value(t[i]), c = e.value(level);
      return time[i - 1] + (c - a) * (time[i] - time[i - 1]) / (b - a);
    }
  return std::nan("");
}

void run(materials::EnthalpyModel model, const char* name) {
  const double rho = 7000, cp = 700, k = 30, ts = 1700, tl = 1780, latent = 260e3, resistivity = 1e-6;
  meshing::BoxSpec b;
  b.upper = {0.010, 0.005, 0.005};
  b.element_size = 0.00125;
  const auto mesh = meshing::make_box(b);
  const auto mat = test::constant_material(rho, cp, k, ts, tl, latent, resistivity);
  const auto rel = mat.enthalpy(model);
  fem::HeatingSettings s;
  s.initial_temperature = 1500.0;
  s.fixed_voltage = 0.128;
  s.end_time = 25.0;
  s.dt = 0.1;
  s.electrode_high = "x_high";
  s.electrode_low = "x_low";
  s.control_point = {0.005, 0.0025, 0.0025};
  fem::HeatingSimulation sim(mesh, mat, *rel, s);
  while (!sim.finished()) sim.advance();
  const double volume = 0.010 * 0.005 * 0.005;
  const double power = s.fixed_voltage * s.fixed_voltage * (1 / resistivity) * (0.005 * 0.005) / 0.010;
  const double t_s = rho * cp * (ts - 1500.0) * volume / power;
  // Seed Eq. 9 releases only the latent heat over the mushy range (no sensible heat there).
  const double mushy = model == materials::EnthalpyModel::seed ? latent : cp * (tl - ts) + latent;
  const double t_l = t_s + rho * mushy * volume / power;
  const auto& time = sim.probe_series().column("time");
  const auto& tc = sim.probe_series().column("control");
  const fem::VolumetricEnthalpy e(mat, *rel);
  const double got_s = crossing(time, tc, ts, e), got_l = crossing(time, tc, tl, e);
  std::printf("%s: reaches solidus at %.4f s (predicted %.4f, %+.4f %%), liquidus at %.4f s (predicted %.4f, %+.4f %%)\n",
              name, got_s, t_s, 100 * (got_s / t_s - 1), got_l, t_l, 100 * (got_l / t_l - 1));
  EXPECT_NEAR(got_s, t_s, 0.01 * t_s);
  EXPECT_NEAR(got_l, t_l, 0.01 * t_l);
  EXPECT_NEAR(sim.energy_series().column("power").back(), power, 1e-9 * power);
}
}  // namespace

TEST(LatentHeat, ConstantPowerMeltingTimeTabulated) { run(materials::EnthalpyModel::tabulated, "tabulated H(T)"); }
TEST(LatentHeat, ConstantPowerMeltingTimeSeed) { run(materials::EnthalpyModel::seed, "seed H(T), Eqs. 9-10"); }
