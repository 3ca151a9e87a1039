// Two-phase Stefan solidification by the SPH heat solver (REFERENCE-DATA.md §1, the steel-like
// example; cases/materials/stefan-steel.csv, a 1 K mushy range centred on T_m = 1450 C), heat
// alone (--flow false): a 2D strip 20 mm long and 5 mm high of particles at 1500 C, a wall of
// boundary particles at x < 0 held at 1300 C (--wall-thermal fixed), free (insulating) edges
// elsewhere. The front at 10 s is where T rises through 1450 C along the particles' middle row,
// interpolated linearly, against Neumann's s(10 s) = 5.8317 mm.
//
// Issue #20 asks for the front within 2 % at the default resolution: met at dp = 0.125 mm (the
// default chosen here, h = 1.3 dp, 6 520 particles) with Eq. 8 scaled by its lattice moment
// (--conduction-correction, the default: -1.50 %); Eq. 8 alone lags by 2.87 %
// (docs/verification/stefan.md). The test also asserts that from dp = 0.25 to 0.125 mm the front
// error and the profile error at the reference's tabulated points both fall.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "io/checkpoint.hpp"
#include "neumann_stefan.hpp"
#include "sph_test_support.hpp"
#include "test_support.hpp"

using namespace solidus;
using namespace solidus::sph;

namespace {

constexpr double kelvin = 273.15, length = 0.02, height = 0.005;

struct StefanRun {
  double time = 0.0, front_mm = 0.0, reference_mm = 0.0, worst_profile_K = 0.0, wall_max_C = 0.0, wall_min_C = 0.0;
  std::int64_t steps = 0;
  std::size_t particles = 0;
};

StefanRun run_strip(const solidus::test::TempDir& dir, double dp) {
  auto s = [](double v) { return std::to_string(v); };
  SphOptions o;
  o.dimension = 2;
  o.dp = dp;
  const double wall = std::ceil(2.0 * o.h_factor - 1e-9) * dp;  // the kernel's reach 2h, in whole layers
  o.fluid_blocks = {"0 0 " + s(length) + " " + s(height)};
  o.boundary_plates = {s(-wall) + " 0 0 " + s(height)};
  o.block_temperatures_C = {1500.0};
  o.wall_temperature_C = 1300.0;
  o.wall_thermal = "fixed";
  o.material = SOLIDUS_STEFAN_FILE;
  o.flow = false;
  o.rho_ref = 7000.0;
  o.gravity = "0 0";
  o.end_time = 10.0;
  o.snapshot_interval = 0.0;  // the first and the last
  o.threads = 1;
  o.output = dir / ("stefan-" + std::to_string(dp) + ".h5");
  const auto summary = run_sph(o, sphtest::quiet_context());
  io::CheckpointReader r(o.output, {io::Stage::sph});
  const auto last = r.steps().back();
  // The solver ends on the first step at or past the end time, within one thermal step
  // 0.1 rho c_s h^2 / k (1.7 ms at dp = 0.25 mm): the run is compared with Neumann's solution at
  // the time it reached, which StefanReference (tests/fem) checks against the tabulated values.
  const double h = o.h_factor * dp, thermal_step = 0.1 * 7000.0 * 700.0 * h * h / 30.0;
  EXPECT_GE(last.time, 10.0);
  EXPECT_LE(last.time, 10.0 + thermal_step);
  const auto p = r.read_particles(last.step, "fluid");
  StefanRun res;
  res.time = last.time;
  res.steps = summary.steps;
  res.particles = p.size();
  res.wall_min_C = 1e9, res.wall_max_C = -1e9;
  // The middle row: y = (n/2 + 1/2) dp with n rows.
  const int rows = int(std::lround(height / dp));
  const double row_y = (rows / 2 + 0.5) * dp;
  std::vector<std::pair<double, double>> line;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != 0) {
      res.wall_min_C = std::min(res.wall_min_C, p.temperature[i] - kelvin);
      res.wall_max_C = std::max(res.wall_max_C, p.temperature[i] - kelvin);
      continue;
    }
    if (std::fabs(p.y[i] - row_y) < 0.25 * dp) line.push_back({p.x[i], p.temperature[i] - kelvin});
  }
  EXPECT_EQ(line.size(), std::size_t(std::lround(length / dp)));
  std::sort(line.begin(), line.end());
  std::vector<double> x, t;
  for (const auto& [a, b] : line) x.push_back(a), t.push_back(b);
  const solidus::test::NeumannStefan neumann;
  res.front_mm = solidus::test::first_crossing(x, t, 1450.0) * 1e3;
  res.reference_mm = neumann.front(res.time) * 1e3;
  for (const auto& q : solidus::test::neumann_table_10s())
    res.worst_profile_K = std::max(res.worst_profile_K, std::fabs(solidus::test::interpolate(x, t, q.x_mm * 1e-3) -
                                                                  neumann.temperature(q.x_mm * 1e-3, res.time)));
  return res;
}

}  // namespace

TEST(SphStefan, FrontWithinTwoPercentAtTheDefaultResolutionAndErrorsFallWithRefinement) {
  solidus::test::TempDir dir;
  double previous_front = 0.0, previous_profile = 0.0;
  for (const double dp : {0.25e-3, 0.125e-3}) {
    SCOPED_TRACE(dp);
    const auto r = run_strip(dir, dp);
    const double error = r.front_mm / r.reference_mm - 1.0;
    std::printf("[ figure ] SPH Stefan strip, dp %.3f mm (h = 1.3 dp, %zu particles, %lld steps): front at %.5f s %.4f "
                "mm (%+.2f %% of Neumann's %.4f; 2 %% criterion %s), largest profile error %.2f K at the tabulated points\n",
                dp * 1e3, r.particles, static_cast<long long>(r.steps), r.time, r.front_mm, 100.0 * error, r.reference_mm,
                std::fabs(error) <= 0.02 ? "met" : "NOT met", r.worst_profile_K);
    EXPECT_NEAR(r.wall_min_C, 1300.0, 1e-9);  // the fixed wall kept its temperature
    EXPECT_NEAR(r.wall_max_C, 1300.0, 1e-9);
    ASSERT_TRUE(std::isfinite(r.front_mm));
    if (previous_front > 0.0) {
      EXPECT_LT(std::fabs(error), previous_front);
      EXPECT_LT(r.worst_profile_K, previous_profile);
    }
    if (dp < 0.2e-3) EXPECT_LT(std::fabs(error), 0.02);  // #20's criterion, at the default resolution 0.125 mm
    previous_front = std::fabs(error);
    previous_profile = r.worst_profile_K;
  }
}
