// Materials: H(T)/T(H) for both relations, and the loader's validation.
#include <gtest/gtest.h>

#include <fstream>

#include "core/error.hpp"
#include "core/units.hpp"
#include "materials/material.hpp"
#include "test_support.hpp"

using namespace solidus;
using namespace solidus::materials;
using solidus::test::TempDir;

namespace {
void check_relation(const EnthalpyRelation& rel, double ts, double tl) {
  // Round trip over the whole range, through both phase boundaries.
  for (double t = 250.0; t < 2200.0; t += 0.37) {
    const double back = rel.temperature(rel.enthalpy(t));
    EXPECT_NEAR(back, t, 1e-12 * t) << "T = " << t;
  }
  // H is continuous at T_s and T_l (no jump), T(H) is continuous at H_s, H_l.
  for (double tb : {ts, tl}) {
    const double below = rel.enthalpy(tb - 1e-9), at = rel.enthalpy(tb), above = rel.enthalpy(tb + 1e-9);
    EXPECT_NEAR(below, at, 1e-5);
    EXPECT_NEAR(above, at, 1e-3);
    EXPECT_NEAR(rel.temperature(at - 1e-6), tb, 1e-6);
    EXPECT_NEAR(rel.temperature(at + 1e-6), tb, 1e-6);
  }
  // H increases strictly.
  for (double t = 250.0; t < 2200.0; t += 1.0) EXPECT_LT(rel.enthalpy(t), rel.enthalpy(t + 1.0));
}
}  // namespace

TEST(SeedEnthalpy, MatchesEquations9And10) {
  const double cps = 660, cpl = 790, ts = 1685.57, tl = 1767.94, L = 260e3;
  SeedEnthalpy h(cps, cpl, ts, tl, L);
  EXPECT_DOUBLE_EQ(h.enthalpy(1000.0), cps * 1000.0);
  EXPECT_DOUBLE_EQ(h.enthalpy(ts), cps * ts);
  EXPECT_DOUBLE_EQ(h.enthalpy(0.5 * (ts + tl)), cps * ts + 0.5 * L);
  EXPECT_DOUBLE_EQ(h.enthalpy(tl), cps * ts + L);
  EXPECT_DOUBLE_EQ(h.enthalpy(1900.0), cps * ts + L + cpl * (1900.0 - tl));
  check_relation(h, ts, tl);
}

TEST(TabulatedEnthalpy, IntegratesHeatCapacityPlusLatentHeat) {
  const double ts = 1600.0, tl = 1700.0, L = 250e3;
  // c_p linear in T: H(T2) - H(T1) = ∫ c_p dT exactly (trapezoid is exact for a linear c_p).
  PiecewiseLinear cp({300.0, 1000.0, 1800.0}, {450.0, 700.0, 800.0});
  TabulatedEnthalpy h(cp, ts, tl, L);
  const double sensible_300_1000 = 0.5 * (450.0 + 700.0) * 700.0;
  EXPECT_NEAR(h.enthalpy(1000.0) - h.enthalpy(300.0), sensible_300_1000, 1e-9 * sensible_300_1000);
  // Across the mushy range: the sensible part plus L.
  const double cp_ts = 700.0 + 100.0 * 600.0 / 800.0, cp_tl = 700.0 + 100.0 * 700.0 / 800.0;
  const double across = 0.5 * (cp_ts + cp_tl) * (tl - ts) + L;
  EXPECT_NEAR(h.enthalpy(tl) - h.enthalpy(ts), across, 1e-9 * across);
  // Inside an interval H is quadratic: its derivative is the apparent heat capacity.
  const double t = 1650.0, d = 1e-3;
  EXPECT_NEAR((h.enthalpy(t + d) - h.enthalpy(t - d)) / (2 * d), h.heat_capacity(t), 1e-5 * h.heat_capacity(t));
  EXPECT_NEAR(h.heat_capacity(t), cp(t) + L / (tl - ts), 1e-9 * h.heat_capacity(t));
  check_relation(h, ts, tl);
}

TEST(Material, C45FileLoadsWithSIUnits) {
  const auto m = load_material(SOLIDUS_C45_FILE);
  EXPECT_NEAR(m.solidus, units::celsius_to_kelvin(1412.42), 1e-9);
  EXPECT_NEAR(m.liquidus, units::celsius_to_kelvin(1494.79), 1e-9);
  EXPECT_EQ(m.latent_heat, 260000.0);
  EXPECT_EQ(m.density(units::celsius_to_kelvin(20.0)), 7850.0);
  EXPECT_NEAR(m.density(1873.15), 7034.96 - 0.926 * (1873.15 - 1811.0), 0.05);  // Assael et al. liquid iron
  EXPECT_NEAR(m.electrical_conductivity(units::celsius_to_kelvin(20.0)), 1.0 / 1.7e-7, 1.0);
  EXPECT_FALSE(m.viscosity.empty());
  EXPECT_DOUBLE_EQ(m.liquid_fraction(0.5 * (m.solidus + m.liquidus)), 0.5);
  check_relation(*m.enthalpy(EnthalpyModel::tabulated), m.solidus, m.liquidus);
  check_relation(*m.enthalpy(EnthalpyModel::seed), m.solidus, m.liquidus);
}

namespace {
std::string load_error(const std::string& text) {
  TempDir dir;
  const auto file = dir / "bad.csv";
  std::ofstream(file) << text;
  try {
    load_material(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}
const char* good_scalars =
    "solidus [degC] = 1400\nliquidus [degC] = 1500\nlatent_heat [J/kg] = 250000\n";
}  // namespace

TEST(Material, LoaderRejectsBadTables) {
  const std::string head = "T [degC], k [W/(m*K)], cp [J/(kg*K)], rho [kg/m^3]\n";
  EXPECT_EQ(load_error(std::string(good_scalars) + head + "20, 50, 480, 7850\n1000, 30, 650, 7600\n"), "(no error)");

  auto msg = load_error(std::string(good_scalars) + head + "20, 50, 480, 7850\n20, 30, 650, 7600\n");
  EXPECT_NE(msg.find("temperatures must increase"), std::string::npos) << msg;

  msg = load_error(std::string(good_scalars) + "T [degC], k [W/(m*K)], rho [kg/m^3]\n20, 50, 7850\n");
  EXPECT_NE(msg.find("missing column 'cp [J/(kg*K)]'"), std::string::npos) << msg;

  msg = load_error(std::string(good_scalars) + head + "20, 50, -480, 7850\n");
  EXPECT_NE(msg.find("cp = -480"), std::string::npos) << msg;
  EXPECT_NE(msg.find("expected a positive value"), std::string::npos) << msg;

  msg = load_error("solidus [degC] = 1500\nliquidus [degC] = 1500\nlatent_heat [J/kg] = 1\n" + head + "20, 50, 480, 7850\n");
  EXPECT_NE(msg.find("solidus (1773.150000 K) must be below liquidus"), std::string::npos) << msg;

  msg = load_error(std::string(good_scalars) + "T [degC], k [W/(m*K)], cp [kJ/(kg*K)], rho [kg/m^3]\n20, 50, 0.48, 7850\n");
  EXPECT_NE(msg.find("column 'cp' has unit [kJ/(kg*K)], expected [J/(kg*K)]"), std::string::npos) << msg;

  msg = load_error(std::string(good_scalars) + head + "20, 50, 480\n");
  EXPECT_NE(msg.find("bad.csv:5: 3 values, expected 4"), std::string::npos) << msg;

  msg = load_error("liquidus [degC] = 1500\nlatent_heat [J/kg] = 1\n" + head + "20, 50, 480, 7850\n");
  EXPECT_NE(msg.find("missing 'solidus"), std::string::npos) << msg;

  msg = load_error(std::string(good_scalars) + head + "20, 50, 480, 7850\n");
  EXPECT_EQ(msg, "(no error)");
  // The seed model needs constant c_p values the file did not give.
  TempDir dir;
  std::ofstream(dir / "m.csv") << good_scalars << head << "20, 50, 480, 7850\n";
  const auto m = load_material(dir / "m.csv");
  EXPECT_THROW(m.enthalpy(EnthalpyModel::seed), InputError);
}
