// Solidification of the SPH particles (phase_change.hpp) and heat-only stepping at rest, end to
// end through run_sph:
//  - shrinkage: liquid steel in a closed box of cold walls freezes from all sides and ends with
//    the volume that its mass and the solid density predict (a conservation law and the material
//    table, not our output), its void where the last liquid froze, and its solid at rest;
//  - heat-only stepping at rest gives the temperatures of full physics, in far fewer steps;
//  - --resume across the regime switch and with solidification is bitwise.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>

#include "io/checkpoint.hpp"
#include "sph_test_support.hpp"
#include "test_support.hpp"

using namespace solidus;
using namespace solidus::sph;

namespace {

constexpr double kelvin = 273.15;

// A steel-like alloy that shrinks 4.1 % on freezing (7000 -> 7300 kg/m^3 over its 50 K mushy
// range, constant outside it), k = 300 W/(m K) so that a 6 mm box freezes in 0.08 s.
std::filesystem::path shrinking_material(const std::filesystem::path& file) {
  std::ofstream(file) << "name = shrinking test alloy\n"
                         "solidus [degC] = 1350\nliquidus [degC] = 1400\nlatent_heat [J/kg] = 250000\n"
                         "cp_solid [J/(kg*K)] = 700\ncp_liquid [J/(kg*K)] = 700\n"
                         "T [degC], k [W/(m*K)], cp [J/(kg*K)], rho [kg/m^3], mu [Pa*s]\n"
                         "1000, 300, 700, 7300, 5e-3\n1350, 300, 700, 7300, 5e-3\n"
                         "1400, 300, 700, 7000, 5e-3\n1600, 300, 700, 7000, 5e-3\n";
  return file;
}

// Liquid in a closed 2D box: a tank and a lid of walls held at 1000 C, the liquid at 1450 C.
SphOptions closed_box(const std::filesystem::path& material, const std::filesystem::path& out) {
  SphOptions o;
  o.dimension = 2;
  o.dp = 5e-4;
  o.h_factor = 1.5;
  o.fluid_blocks = {"0 0 0.006 0.006"};
  o.boundary_tanks = {"0 0 0.006 0.006"};
  o.boundary_plates = {"-0.0015 0.006 0.0075 0.0075"};
  o.temperature_C = 1450.0;
  o.wall_temperature_C = 1000.0;
  o.wall_thermal = "fixed";
  o.material = material;
  // 15 m/s: Tait's tension limit c0^2 rho/7 = 2.3e5 Pa lies beyond the default cavitation -1 atm.
  o.sound_speed = 15.0;
  o.end_time = 0.1;
  o.snapshot_interval = 0.005;
  o.output = out;
  o.threads = 2;
  return o;
}

}  // namespace

TEST(SphSolidification, ClosedBoxShrinksToTheSolidVolumeWithItsVoidWhereTheLastLiquidFroze) {
  solidus::test::TempDir dir;
  const SphOptions o = closed_box(shrinking_material(dir / "alloy.csv"), dir / "box.h5");
  run_sph(o, sphtest::quiet_context());
  io::CheckpointReader r(o.output, {io::Stage::sph});
  const auto steps = r.steps();
  // Each fluid particle's freezing time: the first snapshot that finds it fully solid.
  std::map<std::uint64_t, double> frozen_at;
  for (const auto& s : steps) {
    const auto p = r.read_particles(s.step, "fluid");
    const auto& fs = p.extra.at("solid_fraction").values;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.kind[i] == 0 && fs[i] >= 1.0) frozen_at.emplace(p.id[i], s.time);
  }
  const auto last = r.read_particles(steps.back().step, "fluid");
  const auto before = r.read_particles(steps[steps.size() - 2].step, "fluid");
  double mass = 0.0, volume = 0.0, last_time = 0.0;
  std::size_t fluid = 0;
  for (std::size_t i = 0; i < last.size(); ++i) {
    if (last.kind[i] != 0) continue;
    ++fluid;
    mass += last.mass[i];
    volume += last.mass[i] / last.density[i];
    last_time = std::max(last_time, frozen_at.at(last.id[i]));  // every particle froze
    // A solid is rigid: it no longer moves.
    EXPECT_EQ(last.x[i], before.x[i]);
    EXPECT_EQ(last.y[i], before.y[i]);
  }
  // The volume its mass and the solid density predict (2D: m^2 per metre of depth).
  const double solid_volume = mass / 7300.0, box = 0.006 * 0.006;
  std::printf("[ figure ] closed box: %zu particles froze by t = %.4f s; volume %.6e m^2 against M/rho_s %.6e m^2 "
              "(%+.3f %%); void %.3e m^2 = %.2f %% of the box (shrinkage predicts %.2f %%)\n",
              fluid, last_time, volume, solid_volume, 100.0 * (volume / solid_volume - 1.0), box - volume,
              100.0 * (box - volume) / box, 100.0 * (box - solid_volume) / box);
  EXPECT_NEAR(volume / solid_volume, 1.0, 0.01);
  EXPECT_LT(last_time, o.end_time);
  // The last liquid froze at the centre, and the void lies in it: the centroid of the grid points
  // farther than 0.75 dp from every particle lies within the box around the particles that froze
  // in the last quarter of the freezing time (the last pocket; under gravity its void rises to
  // its top), and that pocket is central.
  double lx = 0.0, ly = 0.0, x0 = 1.0, x1 = -1.0, y0 = 1.0, y1 = -1.0;
  int nl = 0;
  for (std::size_t i = 0; i < last.size(); ++i)
    if (last.kind[i] == 0 && frozen_at.at(last.id[i]) >= 0.75 * last_time) {
      lx += last.x[i], ly += last.y[i], ++nl;
      x0 = std::min(x0, last.x[i]), x1 = std::max(x1, last.x[i]), y0 = std::min(y0, last.y[i]), y1 = std::max(y1, last.y[i]);
    }
  lx /= nl, ly /= nl;
  const int n = 48;
  double vx = 0.0, vy = 0.0;
  int nv = 0;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      const double gx = (a + 0.5) * 0.006 / n, gy = (b + 0.5) * 0.006 / n;
      double d2 = 1e300;
      for (std::size_t i = 0; i < last.size(); ++i)
        d2 = std::min(d2, (last.x[i] - gx) * (last.x[i] - gx) + (last.y[i] - gy) * (last.y[i] - gy));
      if (d2 > std::pow(0.75 * o.dp, 2)) vx += gx, vy += gy, ++nv;
    }
  ASSERT_GT(nv, 0) << "no void opened";
  vx /= nv, vy /= nv;
  std::printf("[ figure ] the last pocket (%d particles) froze around (%.3f, %.3f) mm within x %.3f-%.3f, y %.3f-%.3f "
              "mm; the void's centroid (%.3f, %.3f) mm; box centre (3, 3) mm\n",
              nl, 1e3 * lx, 1e3 * ly, 1e3 * x0, 1e3 * x1, 1e3 * y0, 1e3 * y1, 1e3 * vx, 1e3 * vy);
  EXPECT_GT(vx, x0 - 0.5 * o.dp);
  EXPECT_LT(vx, x1 + 0.5 * o.dp);
  EXPECT_GT(vy, y0 - 0.5 * o.dp);
  EXPECT_LT(vy, y1 + 0.5 * o.dp);
  EXPECT_LT(std::hypot(lx - 0.003, ly - 0.003), o.dp);
  EXPECT_LT(x1 - x0, 0.5 * 0.006);  // a pocket, not the whole box
  EXPECT_LT(y1 - y0, 0.5 * 0.006);
}

namespace {

// cases/settling-tank: two liquid halves at 1580 and 1520 C in a tank of conducting walls at
// 1500 C, under gravity, of a constant-density liquid (nothing drives a flow once it has settled).
const std::filesystem::path settling_case = std::filesystem::path(SOLIDUS_CASES_DIR) / "settling-tank";

SphOptions settling_tank(const std::filesystem::path& out) {
  SphOptions o = sphtest::case_options(settling_case / "settling-tank.ini", out);
  o.material = settling_case / "liquid.csv";
  return o;
}

}  // namespace

TEST(SphSolidification, HeatOnlyStepsAtRestGiveTheFullPhysicsTemperatures) {
  solidus::test::TempDir dir;
  SphOptions full = settling_tank(dir / "full.h5");
  SphOptions rest = full;
  rest.output = dir / "rest.h5";
  // Resting at 0.1 mm/s: the settling flow then carries heat 0.1 mm a second at most, 1/40 dp.
  rest.rest_speed = 1e-4;
  const auto sf = run_sph(full, sphtest::quiet_context());
  const auto sr = run_sph(rest, sphtest::quiet_context());
  io::CheckpointReader a(full.output, {io::Stage::sph}), b(rest.output, {io::Stage::sph});
  // Compared at the snapshot times both runs took (the schedule's, within one step).
  const auto sa = a.steps(), sb = b.steps();
  ASSERT_EQ(sa.size(), sb.size());
  const auto series = b.read_series("run");
  const auto& heat_only = series.column("heat_only");
  EXPECT_GT(std::count(heat_only.begin(), heat_only.end(), 1.0), 0) << "never came to rest";
  double worst = 0.0, span = 0.0;
  for (std::size_t k = 1; k < sa.size(); ++k) {
    const auto pa = a.read_particles(sa[k].step, "fluid"), pb = b.read_particles(sb[k].step, "fluid");
    for (std::size_t i = 0; i < pa.size(); ++i) worst = std::max(worst, std::abs(pa.temperature[i] - pb.temperature[i]));
    const auto [lo, hi] = std::minmax_element(pa.temperature.begin(), pa.temperature.end());
    span = std::max(span, *hi - *lo);
  }
  std::printf("[ figure ] heat-only at rest: %lld steps against %lld with full physics (%.1fx fewer), "
              "temperatures within %.3f K of a %.1f K span (%.2f %%)\n",
              static_cast<long long>(sr.steps), static_cast<long long>(sf.steps), double(sf.steps) / double(sr.steps),
              worst, span, 100.0 * worst / span);
  EXPECT_LT(worst, 0.01 * span);
  EXPECT_LT(sr.steps * 3, sf.steps);
}

TEST(SphSolidification, ResumeAcrossTheRegimeSwitchIsBitwise) {
  solidus::test::TempDir dir;
  SphOptions o = settling_tank(dir / "whole.h5");
  o.rest_speed = 1e-4;
  o.snapshot_interval = 0.0;
  o.snapshot_every = 25;
  o.end_time = 0.8;
  run_sph(o, sphtest::quiet_context());
  io::CheckpointReader whole(o.output, {io::Stage::sph});
  const auto series = whole.read_series("run");
  const auto& heat_only = series.column("heat_only");
  const auto& step = series.column("step");
  const auto first = std::find(heat_only.begin(), heat_only.end(), 1.0);
  ASSERT_NE(first, heat_only.end()) << "never came to rest";
  // Stopped before the switch, resumed across it, on another thread count.
  SphOptions part = o;
  part.output = dir / "part.h5";
  part.max_steps = std::int64_t(step[std::size_t(first - heat_only.begin())]) - 10;
  run_sph(part, sphtest::quiet_context());
  SphOptions resumed = o;
  resumed.output = dir / "resumed.h5";
  resumed.resume = part.output;
  resumed.threads = 2;
  run_sph(resumed, sphtest::quiet_context());
  std::string out;
  EXPECT_EQ(solidus::test::h5diff(o.output, resumed.output, "/data", &out), 0) << out;
  EXPECT_EQ(solidus::test::h5diff(o.output, resumed.output, "/series", &out), 0) << out;
}

// #20: a 1 K mushy range on a mould of about eight times its conductivity runs at the defaults:
// liquid steel of the Stefan example (cases/materials/stefan-steel.csv, k 30 W/(m K), 1 K mushy
// range) at 1500 C in a copper tank (k 240 W/(m K)) at 20 C, flow and solidification on, 0.02 s.
// It must finish without the guard stopping it, conserve the enthalpy of steel and copper together
// (nothing leaves the tank's outside), keep every temperature within the initial ones (the
// maximum principle of conduction) and freeze steel at the contact.
TEST(SphSolidification, OneKelvinMushyRangeOnCopperRunsAtTheDefaults) {
  solidus::test::TempDir dir;
  std::ofstream(dir / "copper.csv") << "name = copper\nsolidus [degC] = 1083\nliquidus [degC] = 1085\n"
                                       "latent_heat [J/kg] = 205000\n"
                                       "T [degC], k [W/(m*K)], cp [J/(kg*K)], rho [kg/m^3]\n"
                                       "20, 240, 385, 8900\n1000, 240, 385, 8900\n";
  SphOptions o;
  o.dimension = 2;
  o.dp = 2.5e-4;
  o.fluid_blocks = {"0 0 0.004 0.003"};
  o.boundary_tanks = {"0 0 0.004 0.004"};
  o.temperature_C = 20.0;
  o.block_temperatures_C = {1500.0};
  o.material = SOLIDUS_STEFAN_FILE;
  o.liquid_viscosity = 7e-7;  // the example material has no mu column: liquid steel's 5 mPa s / 7000 kg/m^3
  o.wall_material = dir / "copper.csv";
  o.end_time = 0.02;
  o.snapshot_interval = 0.01;
  o.output = dir / "copper.h5";
  o.threads = 2;
  const auto summary = run_sph(o, sphtest::quiet_context());
  io::CheckpointReader r(o.output, {io::Stage::sph});
  const auto series = r.read_series("run");
  const auto& total = series.column("total_enthalpy");
  const double drift = total.back() - total.front(), exchanged = series.column("wall_heat").back();
  std::printf("[ figure ] 1 K mushy range on copper: %lld steps to %.3f s, solid fraction %.3f, enthalpy drift %.3e J/m "
              "of %.3e J/m exchanged, T %.2f-%.2f C\n",
              static_cast<long long>(summary.steps), series.column("time").back(), series.column("solid_fraction").back(),
              drift, exchanged, series.column("min_temperature").back() - kelvin,
              series.column("max_temperature").back() - kelvin);
  EXPECT_GE(r.steps().back().time, o.end_time);  // ran to the end: no guard stopped it
  EXPECT_LT(std::abs(drift), 1e-6 * exchanged);
  EXPECT_GT(exchanged, 0.0);
  for (const double t : series.column("max_temperature")) EXPECT_LE(t, 1500.0 + kelvin + 1e-6);
  for (const double t : series.column("min_temperature")) EXPECT_GE(t, 20.0 + kelvin - 1e-6);
  EXPECT_GT(series.column("solid_fraction").back(), 0.1);
}
