// Heat conduction in the SPH stage (--material: the enthalpy method, seed Eqs. 7-10), end to
// end through run_sph and solidus-sph:
//  - an insulated block conserves its total enthalpy sum m H to a round-off bound derived from
//    the float pair sums (heat alone, and with the flow on at rest);
//  - two blocks at 1580 and 1520 C in contact against the erf solution of two semi-infinite
//    bodies (heat alone, then with the flow on: a liquid at rest under no gravity);
//  - a liquid against a conducting wall, with the multi-rate conduction too, against the erf;
//  - --resume and 1 vs 2 threads give h5diff-equal outputs with heat on;
//  - bad heat input: exit 2 and one line naming the option.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>

#include "core/error.hpp"
#include "io/checkpoint.hpp"
#include "sph_test_support.hpp"
#include "test_support.hpp"

using namespace solidus;
using namespace solidus::sph;

namespace {

constexpr double kelvin = 273.15;
constexpr double dp = 1e-3, h_factor = 1.3, rho = 7000.0, cp = 700.0;

// A liquid well above its liquidus over 1500-1600 C (no latent heat enters), of constant c_p
// and density; k constant, or rising linearly from k_low at 1500 C to k_high at 1600 C.
std::filesystem::path write_material(const std::filesystem::path& file, double k_low, double k_high) {
  std::ofstream(file) << "name = test liquid\n"
                         "solidus [degC] = 1350\nliquidus [degC] = 1400\nlatent_heat [J/kg] = 250000\n"
                         "cp_solid [J/(kg*K)] = 700\ncp_liquid [J/(kg*K)] = 700\n"
                         "T [degC], k [W/(m*K)], cp [J/(kg*K)], rho [kg/m^3], mu [Pa*s]\n"
                      << "1500, " << k_low << ", 700, 7000, 5e-3\n1600, " << k_high << ", 700, 7000, 5e-3\n";
  return file;
}

// Two 2D blocks side by side along x, each `half` x `height` lattice cells, the left at 1580 C
// and the right at 1520 C, of the test liquid; no gravity.
SphOptions two_blocks(const std::filesystem::path& material, int half, int height, const std::filesystem::path& out) {
  auto s = [](double v) { return std::to_string(v); };
  const double w = half * dp, ht = height * dp;
  SphOptions o;
  o.dimension = 2;
  o.dp = dp;
  o.h_factor = h_factor;
  o.fluid_blocks = {"0 0 " + s(w) + " " + s(ht), s(w) + " 0 " + s(2 * w) + " " + s(ht)};
  o.block_temperatures_C = {1580.0, 1520.0};
  o.material = material;
  o.rho_ref = rho;
  o.gravity = "0 0";
  o.sound_speed = 1.0;  // at rest nothing moves: c0 only sets the acoustic step, about the thermal one
  o.output = out;
  o.threads = 1;
  o.snapshot_interval = 0.0;
  return o;
}

// The Wendland C2 kernel's F = W'(r)/r in 2D (kernels.hpp), in double.
double wendland_f_2d(double r, double h) {
  const double q = r / h;
  if (q >= 2.0) return 0.0;
  const double s = 1.0 - 0.5 * q;
  return -5.0 * 7.0 / (4.0 * std::numbers::pi * h * h) / (h * h) * s * s * s;
}

}  // namespace

// The pair terms of Eq. 8 are antisymmetric, so sum m H changes only by round-off. The loop
// computes i's and j's term of a pair apart, in float: each from the same float T, rho, m and
// geometry (T_i - T_j and r_ij flip sign exactly), but the harmonic mean, the mass ratio and the
// products round differently, about 10 roundings of relative u = 2^-24 each; i's sum of its N_i
// terms in float adds at most N_i u of the sum of their magnitudes. So one step changes sum m H by
// at most dt sum_i m_i (N_i + 10) u A_i (A_i = sum_j |term_ij|, computed here in double from each
// step's state), plus the double rounding of each H update, u_d sum_i m_i |H_i|. The bound is
// summed over the steps (a snapshot every step) and the drift asserted below it.
TEST(SphHeat, InsulatedBlockConservesTotalEnthalpyToRoundOff) {
  solidus::test::TempDir dir;
  // k varies with T (200 to 400 W/(m K)), so the harmonic mean differs from pair to pair.
  const auto material = write_material(dir / "liquid.csv", 200.0, 400.0);
  for (const bool flow : {false, true}) {
    SCOPED_TRACE(flow ? "flow on, at rest" : "heat alone");
    SphOptions o = two_blocks(material, 12, 10, dir / "insulated.h5");
    o.boundary_tanks = {"0 0 0.024 0.012"};
    o.wall_thermal = "insulated";
    o.flow = flow;
    o.end_time = flow ? 0.04 : 0.1;  // the flow's acoustic step is ~1/9 of the thermal one
    o.snapshot_every = 1;
    o.series_every = 1;
    const auto summary = run_sph(o, sphtest::quiet_context());
    ASSERT_GT(summary.steps, 20);
    io::CheckpointReader r(o.output, {io::Stage::sph});
    const auto steps = r.steps();
    const double h = h_factor * dp, u = std::ldexp(1.0, -24), u_d = std::ldexp(1.0, -53);
    double bound = 0.0, e0 = 0.0, e_end = 0.0, exchanged = 0.0;
    for (std::size_t s = 0; s < steps.size(); ++s) {
      const auto p = r.read_particles(steps[s].step, "fluid");
      double e = 0.0;
      for (std::size_t i = 0; i < p.size(); ++i) e += p.mass[i] * p.enthalpy[i];
      if (s == 0) e0 = e;
      e_end = e;
      if (s + 1 == steps.size()) break;
      const double dt = steps[s + 1].time - steps[s].time;
      auto k_of = [](double t) { return 200.0 + 2.0 * std::clamp(t - (1500.0 + kelvin), 0.0, 100.0); };
      for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.kind[i] != 0) continue;  // insulated walls take no part
        double a = 0.0;
        int neighbours = 0;
        for (std::size_t j = 0; j < p.size(); ++j) {
          if (j == i || p.kind[j] != 0) continue;
          const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], r2 = dx * dx + dy * dy;
          if (r2 >= 4.0 * h * h) continue;
          ++neighbours;
          const double ki = k_of(p.temperature[i]), kj = k_of(p.temperature[j]);
          a += p.mass[j] / (p.density[i] * p.density[j]) * 4.0 * ki * kj / (ki + kj) *
               std::fabs(p.temperature[i] - p.temperature[j]) * std::fabs(wendland_f_2d(std::sqrt(r2), h)) * r2 /
               (r2 + 0.01 * h * h);
        }
        bound += dt * p.mass[i] * (neighbours + 10) * u * a + u_d * p.mass[i] * std::fabs(p.enthalpy[i]);
        exchanged += 0.5 * dt * p.mass[i] * a;
      }
    }
    const auto series = r.read_series("run");
    // The series sums in the solver's memory order, the snapshot in its own: equal to round-off.
    EXPECT_NEAR(series.column("total_enthalpy").front(), e0, 1e-12 * e0);
    EXPECT_NEAR(series.column("total_enthalpy").back(), e_end, 1e-12 * e0);
    std::printf("[ figure ] insulated block (%s): %lld steps, total enthalpy %.9e J/m, drift %.3e J/m, round-off "
                "bound %.3e J/m, heat exchanged %.3e J/m\n",
                flow ? "flow on" : "heat alone", static_cast<long long>(summary.steps), e0, e_end - e0, bound,
                exchanged);
    EXPECT_GT(exchanged, 1e3 * bound);  // heat did flow, far more than the bound
    EXPECT_LE(std::fabs(e_end - e0), bound);
  }
}

// Two semi-infinite bodies at T1 = 1580 C and T2 = 1520 C in contact at x = 0, of equal constant
// k, c_p and rho: T = Tm - (T1 - T2)/2 erf(x / (2 sqrt(alpha t))), the interface at Tm. Blocks
// of 40 x 20 dp each side, run to sqrt(alpha t) = 6 dp, when the profile at the far ends
// (40 dp away) is erfc(3.3) = 3e-6 of the jump. The particles' row along the middle (10 dp from
// the free top and bottom, beyond the kernel's reach 2h = 2.6 dp) is checked: the exact
// solution does not depend on y, and the free edges, which conduct nothing across, are
// insulated walls for it.
namespace {
constexpr int contact_half = 40, contact_height = 20;
constexpr double contact_k = 300.0, contact_alpha = contact_k / (rho * cp);
const double contact_end_time = std::pow(6.0 * dp, 2) / contact_alpha;

// The last snapshot of `file` against the erf solution: the largest error over the middle row
// and the interface's (the mean of its two particles), as fractions of the jump; the largest
// speed, and sum m H over every particle.
struct ContactErrors {
  double profile = 0.0, interface = 0.0, speed = 0.0, enthalpy = 0.0, time = 0.0;
};
ContactErrors contact_errors(const std::filesystem::path& file) {
  const double t1 = 1580.0 + kelvin, t2 = 1520.0 + kelvin, tm = 0.5 * (t1 + t2), jump = t1 - t2;
  io::CheckpointReader r(file, {io::Stage::sph});
  const auto last = r.steps().back();
  const auto p = r.read_particles(last.step, "fluid");
  const double spread = 2.0 * std::sqrt(contact_alpha * last.time);
  ContactErrors e;
  e.time = last.time;
  double interface_sum = 0.0;
  int row = 0, at_interface = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    e.speed = std::max(e.speed, std::hypot(p.vx[i], p.vy[i]));
    e.enthalpy += p.mass[i] * p.enthalpy[i];
    if (std::fabs(p.y[i] - 0.5 * contact_height * dp - 0.5 * dp) > 0.25 * dp) continue;
    ++row;
    const double x = p.x[i] - contact_half * dp, exact = tm - 0.5 * jump * std::erf(x / spread);
    e.profile = std::max(e.profile, std::fabs(p.temperature[i] - exact) / jump);
    if (std::fabs(x) < dp) interface_sum += p.temperature[i], ++at_interface;
  }
  EXPECT_EQ(row, 2 * contact_half);
  EXPECT_EQ(at_interface, 2);
  e.interface = std::fabs(0.5 * interface_sum - tm) / jump;
  return e;
}
}  // namespace

TEST(SphHeat, TwoBodiesInContactFollowTheErfSolution) {
  solidus::test::TempDir dir;
  const auto material = write_material(dir / "liquid.csv", contact_k, contact_k);
  for (const bool flow : {false, true}) {
    SCOPED_TRACE(flow ? "flow on, at rest" : "heat alone");
    SphOptions o = two_blocks(material, contact_half, contact_height, dir / "two_bodies.h5");
    o.flow = flow;
    o.end_time = contact_end_time;
    const auto summary = run_sph(o, sphtest::quiet_context());
    const ContactErrors e = contact_errors(o.output);
    std::printf("[ figure ] two bodies (%s): %lld steps to t = %.4g s (sqrt(alpha t) = %.2f dp), profile error "
                "%.3g of the jump (max over the middle row), interface %.3g, largest speed %.3g m/s\n",
                flow ? "flow on" : "heat alone", static_cast<long long>(summary.steps), e.time,
                std::sqrt(contact_alpha * e.time) / dp, e.profile, e.interface, e.speed);
    EXPECT_LT(e.profile, 0.01);
    EXPECT_LT(e.interface, 0.01);
    if (flow) {
      EXPECT_EQ(e.speed, 0.0);  // a liquid at rest without gravity stays at rest
    }
  }
}

// The same contact with the right body a conducting wall plate of the same material (flow on,
// no gravity: nothing moves), and the multi-rate conduction (--wall-conduction-interval): the
// plate's internal pairs stepped apart, here at the longest interval there is, the plate's own
// thermal limit, about 11 acoustic steps. Both against the erf solution, within 1 % of the jump
// as the two liquids; the multi-rate run gathers fewer pairs (it does step them apart).
TEST(SphHeat, LiquidAgainstAConductingWallFollowsTheErfSolutionWithMultiRateConduction) {
  solidus::test::TempDir dir;
  const auto material = write_material(dir / "liquid.csv", contact_k, contact_k);
  std::int64_t pairs_every_step = 0;
  for (const double interval : {0.0, 1.0}) {
    SCOPED_TRACE("--wall-conduction-interval " + std::to_string(interval));
    SphOptions o = two_blocks(material, contact_half, contact_height, dir / "wall.h5");
    o.fluid_blocks.resize(1);
    o.block_temperatures_C = {1580.0};
    o.boundary_plates = {std::to_string(contact_half * dp) + " 0 " + std::to_string(2 * contact_half * dp) + " " +
                         std::to_string(contact_height * dp)};
    o.wall_temperature_C = 1520.0;
    o.wall_conduction_interval = interval;
    o.end_time = contact_end_time;
    const auto summary = run_sph(o, sphtest::quiet_context());
    const ContactErrors e = contact_errors(o.output);
    io::CheckpointReader r(o.output, {io::Stage::sph});
    const double e0 = r.read_series("run").column("total_enthalpy").front();
    std::printf("[ figure ] liquid against a wall (interval %g s): %lld steps, %lld pairs, profile error %.3g of the "
                "jump, interface %.3g, total enthalpy drift %.2e of it\n",
                interval, static_cast<long long>(summary.steps), static_cast<long long>(summary.pairs), e.profile,
                e.interface, (e.enthalpy - e0) / e0);
    EXPECT_LT(e.profile, 0.01);
    EXPECT_LT(e.interface, 0.01);
    EXPECT_EQ(e.speed, 0.0);
    EXPECT_NEAR(e.enthalpy, e0, 1e-9 * e0);  // the pairs stepped apart conserve it too
    if (interval == 0.0)
      pairs_every_step = summary.pairs;
    else
      EXPECT_LT(double(summary.pairs), 0.8 * double(pairs_every_step));
  }
}

namespace {
const std::string sph_exe = SOLIDUS_SPH_EXE;
// Hot liquid in a tank of conducting walls at 1500 C, under gravity (it moves): heat and flow.
std::string hot_tank(const std::filesystem::path& material, const std::filesystem::path& out,
                     const std::string& extra = "") {
  return sph_exe + " -q --dimension 2 --dp 0.002 --fluid-block '0 0 0.02 0.03' --fluid-block '0.02 0 0.04 0.03' "
                   "--block-temperature-C 1580 --block-temperature-C 1520 --wall-temperature-C 1500 "
                   "--boundary-tank '0 0 0.06 0.04' --rho-ref 7000 --sound-speed 5 --material " + material.string() +
                   " --snapshot-every 20 -o " + out.string() + " " + extra;
}
}  // namespace

// With heat on, the result does not depend on the thread count, and a resumed run equals the
// uninterrupted one (H and T travel in the resume state).
TEST(SphHeat, ResumeAndThreadCountAreBitwiseWithHeat) {
  solidus::test::TempDir dir;
  const auto material = write_material(dir / "liquid.csv", 200.0, 400.0);
  // The third: the walls' internal conduction stepped apart (--wall-conduction-interval, capped by
  // their thermal limit: about every 10 steps), the resume in the middle of an interval.
  for (const std::string scheme : {"--integrator verlet", "--integrator symplectic --enthalpy-model seed",
                                   "--integrator verlet --wall-conduction-interval 0.00123"}) {
    SCOPED_TRACE(scheme);
    auto run = [&](const std::string& name, const std::string& extra) {
      std::string out;
      EXPECT_EQ(solidus::test::run_command(hot_tank(material, dir / name, scheme + " " + extra), &out), 0) << out;
    };
    auto equal = [&](const std::string& a, const std::string& b) {
      std::string out;
      EXPECT_EQ(solidus::test::h5diff(dir / a, dir / b, "/data", &out), 0) << out;
      EXPECT_EQ(solidus::test::h5diff(dir / a, dir / b, "/series", &out), 0) << out;
    };
    run("one.h5", "--max-steps 120 --threads 1");
    run("two.h5", "--max-steps 120 --threads 2");
    equal("one.h5", "two.h5");
    run("part.h5", "--max-steps 60 --threads 1");
    run("resumed.h5", "--max-steps 120 --threads 2 --resume " + (dir / "part.h5").string());
    equal("one.h5", "resumed.h5");
    // The run did exchange heat with the walls and move.
    io::CheckpointReader r(dir / "one.h5", {io::Stage::sph});
    const auto series = r.read_series("run");
    EXPECT_LT(series.column("max_temperature").back(), 1580.0 + kelvin);
    EXPECT_GT(series.column("min_temperature").back(), 1500.0 + kelvin - 1e-9);
    EXPECT_GT(series.column("kinetic_energy").back(), 0.0);
    for (const char* f : {"one.h5", "two.h5", "part.h5", "resumed.h5"}) std::filesystem::remove(dir / f);
  }
}

// Bad heat input: exit 2 and one line naming the option.
TEST(SphHeat, BadHeatInputIsRefusedNamingTheOption) {
  solidus::test::TempDir dir;
  const auto material = write_material(dir / "liquid.csv", 200.0, 400.0);
  std::ofstream(dir / "no_k.csv") << "name = no conductivity\nsolidus [degC] = 1350\nliquidus [degC] = 1400\n"
                                     "latent_heat [J/kg] = 250000\nT [degC], cp [J/(kg*K)], rho [kg/m^3]\n"
                                     "1500, 700, 7000\n1600, 700, 7000\n";
  const std::string base = sph_exe + " -q --dimension 2 --dp 0.002 --fluid-block '0 0 0.02 0.02' --end-time 0 -o " +
                           (dir / "x.h5").string() + " ";
  const std::pair<std::string, std::string> cases[] = {
      {"--material " + (dir / "missing.csv").string(), "--material"},
      {"--material " + (dir / "no_k.csv").string(), "--material"},
      {"--material " + material.string() + " --wall-thermal warm", "--wall-thermal"},
      {"--material " + material.string() + " --block-temperature-C 1500 --block-temperature-C 1400",
       "--block-temperature-C"},
      {"--wall-thermal insulated", "--wall-thermal"},
      {"--flow false", "--flow"},
      {"--wall-conduction-interval 0.01", "--wall-conduction-interval"},
      {"--material " + material.string() + " --wall-conduction-interval -1", "--wall-conduction-interval"},
  };
  for (const auto& [args, option] : cases) {
    SCOPED_TRACE(args);
    std::string out;
    EXPECT_EQ(solidus::test::run_command(base + args, &out), 2) << out;
    EXPECT_NE(out.find(option), std::string::npos) << out;
    EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
    EXPECT_FALSE(std::filesystem::exists(dir / "x.h5"));
  }
}

// The walls' parts: fixed walls keep their temperature bit for bit while the liquid loses heat
// to them; walls of their own material (k 50 against the liquid's 300) conduct, warm, and the
// total sum m H of liquid and walls is conserved: to 1e-9 of it, below the ~2e-8 relative that
// the round-off bound of the test above gives for its block of this size (measured 1.8e-12).
TEST(SphHeat, FixedWallsKeepTheirTemperatureAndConductingWallsConserveTheTotal) {
  solidus::test::TempDir dir;
  const auto liquid = write_material(dir / "liquid.csv", 300.0, 300.0);
  const auto wall = write_material(dir / "wall.csv", 50.0, 50.0);
  for (const std::string walls : {"fixed", "conducting"}) {
    SCOPED_TRACE(walls);
    SphOptions o = two_blocks(liquid, 10, 10, dir / (walls + ".h5"));
    o.boundary_tanks = {"0 0 0.02 0.012"};
    o.wall_temperature_C = 1500.0;
    o.wall_thermal = walls;
    if (walls == "conducting") o.wall_material = wall;
    o.flow = false;
    o.end_time = 0.1;
    run_sph(o, sphtest::quiet_context());
    io::CheckpointReader r(o.output, {io::Stage::sph});
    const auto first = r.read_particles(r.steps().front().step, "fluid");
    const auto last = r.read_particles(r.steps().back().step, "fluid");
    ASSERT_EQ(first.size(), last.size());
    double e0 = 0.0, e1 = 0.0, wall_max = 0.0, fluid_max = 0.0;
    for (std::size_t i = 0; i < first.size(); ++i) {
      ASSERT_EQ(first.id[i], last.id[i]);
      e0 += first.mass[i] * first.enthalpy[i];
      e1 += last.mass[i] * last.enthalpy[i];
      if (last.kind[i] == 0) {
        fluid_max = std::max(fluid_max, last.temperature[i]);
      } else {
        wall_max = std::max(wall_max, last.temperature[i]);
        if (walls == "fixed") {
          EXPECT_EQ(last.temperature[i], first.temperature[i]);
        }
      }
    }
    std::printf("[ figure ] %s walls: total enthalpy %.9e -> %.9e J/m, hottest wall %.2f C, hottest liquid %.2f C\n",
                walls.c_str(), e0, e1, wall_max - kelvin, fluid_max - kelvin);
    EXPECT_LT(fluid_max, 1580.0 + kelvin);
    if (walls == "fixed") {
      EXPECT_LT(e1, e0 - 1e3);  // heat left through the walls (about 2e4 J/m)
      EXPECT_EQ(wall_max, 1500.0 + kelvin);
    } else {
      EXPECT_NEAR(e1, e0, 1e-9 * e0);
      EXPECT_GT(wall_max, 1500.0 + kelvin + 1.0);
    }
  }
}

// --probe: a virtual thermocouple reads the kernel-interpolated temperature into the run series:
// at the interface of the two bodies the erf solution's mean, inside a body far from it (6 spreads
// away) that body's temperature, and NaN outside every particle's reach.
TEST(SphHeat, ProbesReadTheInterfaceAndTheBodies) {
  solidus::test::TempDir dir;
  const double k = 300.0, alpha = k / (rho * cp);
  const auto material = write_material(dir / "liquid.csv", k, k);
  const int half = 40, height = 20;
  SphOptions o = two_blocks(material, half, height, dir / "probes.h5");
  o.flow = false;
  o.end_time = std::pow(3.0 * dp, 2) / alpha;
  auto s = [](double v) { return std::to_string(v); };
  o.probes = {"interface:" + s(half * dp) + "," + s(0.5 * height * dp) + ",0",
              "hot:" + s(4 * dp) + "," + s(0.5 * height * dp) + ",0", "air:1,1,0"};
  run_sph(o, sphtest::quiet_context());
  io::CheckpointReader r(o.output, {io::Stage::sph});
  const auto series = r.read_series("run");
  const double t1 = 1580.0 + kelvin, t2 = 1520.0 + kelvin;
  const double at_interface = series.column("probe_interface").back(), hot = series.column("probe_hot").back();
  std::printf("[ figure ] probes: interface %.4f K (erf: %.4f), hot body %.6f K (%.6f), air %g\n", at_interface,
              0.5 * (t1 + t2), hot, t1, series.column("probe_air").back());
  EXPECT_NEAR(at_interface, 0.5 * (t1 + t2), 0.01 * (t1 - t2));
  EXPECT_NEAR(hot, t1, 1e-6 * (t1 - t2));
  EXPECT_TRUE(std::isnan(series.column("probe_air").back()));
  EXPECT_EQ(series.units[std::size_t(std::find(series.names.begin(), series.names.end(), "probe_hot") - series.names.begin())], "K");
}

// The guard's temperature band: conduction alone keeps every temperature within the initial ones
// (the maximum principle); an enthalpy step past its explicit limit (--thermal-dt-factor 0.6,
// where 0.2 is stable: docs/verification/contact-conduction.md) leaves them within a few steps,
// and the run stops itself naming the criterion, its last snapshot within the band.
TEST(SphHeat, GuardStopsATemperatureRunawayAndKeepsTheLastGoodSnapshot) {
  solidus::test::TempDir dir;
  const auto material = write_material(dir / "liquid.csv", 300.0, 300.0);
  SphOptions o = two_blocks(material, 12, 6, dir / "runaway.h5");
  o.flow = false;
  o.thermal_dt_factor = 0.6;
  o.end_time = 1.0;
  o.snapshot_every = 1;
  std::string message;
  try {
    run_sph(o, sphtest::quiet_context());
    FAIL() << "the run should have been stopped";
  } catch (const RunError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("temperature runaway"), std::string::npos) << message;
  io::CheckpointReader r(o.output, {io::Stage::sph});
  EXPECT_EQ(r.status().rfind("stopped: temperature runaway", 0), 0u) << r.status();
  const auto p = r.read_particles(r.resolve_step(-1), "fluid");
  for (const double t : p.temperature) {
    EXPECT_GE(t, 1520.0 + kelvin - 1.6);  // 1 % of the 60 K span and 1 K
    EXPECT_LE(t, 1580.0 + kelvin + 1.6);
  }
}
