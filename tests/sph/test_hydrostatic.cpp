// Hydrostatic tank (2D, 0.3 m of water, dp = 0.01 m, 1200 fluid particles): after settling, the pressure at mid-depth matches rho g d within 2 %
// and no fluid particle has gone through the dynamic-boundary walls.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sph_test_support.hpp"
#include "test_support.hpp"

using namespace solidus;
using namespace solidus::sph;

TEST(SphHydrostatic, MidDepthPressureIsRhoGD) {
  solidus::test::TempDir dir;
  SphOptions o = sphtest::hydrostatic_tank();
  o.end_time = 1.5;
  o.snapshot_interval = 0.02;
  o.output = dir / "tank.h5";
  const auto summary = run_sph(o, sphtest::quiet_context());
  EXPECT_NEAR(summary.final_time, 1.5, 1e-3);

  io::CheckpointReader r(o.output, {io::Stage::sph});
  const auto steps = r.steps();
  const double g = 9.80665, rho = 1000.0;
  // Average over the snapshots of the last 0.5 s (26 snapshots, several periods of the
  // column's residual acoustic oscillation).
  double sum_p = 0.0, sum_ref = 0.0;
  int count = 0;
  for (std::size_t s = 0; s < steps.size(); ++s) {
    if (steps[s].time < 1.0) continue;
    const auto p = r.read_particles(steps[s].step, "fluid");
    double surface = -1e300;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.kind[i] == 0) {
        surface = std::max(surface, p.y[i] + 0.5 * o.dp);
        EXPECT_GT(p.x[i], 0.0) << "fluid particle " << p.id[i] << " through the left wall";
        EXPECT_LT(p.x[i], 0.4) << "fluid particle " << p.id[i] << " through the right wall";
        EXPECT_GT(p.y[i], 0.0) << "fluid particle " << p.id[i] << " through the bottom";
      }
    const auto& pressure = p.extra.at("pressure").values;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] != 0 || std::fabs(p.y[i] - 0.5 * surface) > o.dp || p.x[i] < 0.1 || p.x[i] > 0.3) continue;
      sum_p += pressure[i];
      sum_ref += rho * g * (surface - p.y[i]);
      ++count;
    }
  }
  ASSERT_GT(count, 20);
  const double error = sum_p / sum_ref - 1.0;
  RecordProperty("mid_depth_pressure_error", std::to_string(error));
  std::printf("hydrostatic tank: mid-depth pressure %.1f Pa vs rho g d %.1f Pa (%+.2f %%), %d samples\n",
              sum_p / count, sum_ref / count, 100 * error, count);
  EXPECT_LT(std::fabs(error), 0.02);
}
