// The blow-up guard: a run with a CFL far above the stability limit stops itself with a
// RunError naming the criterion, the particle and the step; the output keeps its snapshots
// and says why it stopped. Also: an unknown option value is an InputError.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "sph_test_support.hpp"
#include "test_support.hpp"

using namespace solidus;
using namespace solidus::sph;

TEST(SphBlowUp, GuardStopsAnUnstableRunAndKeepsItsSnapshots) {
  solidus::test::TempDir dir;
  SphOptions o = sphtest::dam_break_2d(0.005, dir / "bad.h5");
  o.cfl = 8.0;  // 40x the usual 0.2
  o.end_time = 0.5;
  o.snapshot_interval = 0.0;
  o.snapshot_every = 5;
  std::string message;
  try {
    run_sph(o, sphtest::quiet_context());
    FAIL() << "the run should have blown up";
  } catch (const RunError& e) {
    message = e.what();
  }
  std::printf("guard: %s\n", message.c_str());
  EXPECT_NE(message.find("blow-up: "), std::string::npos) << message;
  EXPECT_NE(message.find("particle id "), std::string::npos) << message;
  EXPECT_NE(message.find("step "), std::string::npos) << message;
  EXPECT_NE(message.find("keeps the snapshots up to step"), std::string::npos) << message;
  ASSERT_TRUE(std::filesystem::exists(o.output));
  io::CheckpointReader r(o.output, {io::Stage::sph});
  EXPECT_EQ(r.status().rfind("stopped: ", 0), 0u) << r.status();
  ASSERT_FALSE(r.steps().empty());
  // The last snapshot is a good one: finite and within the density band.
  const auto p = r.read_particles(r.resolve_step(-1), "fluid");
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_TRUE(std::isfinite(p.x[i]) && std::isfinite(p.density[i]));
    ASSERT_LT(std::fabs(p.density[i] / 1000.0 - 1.0), o.max_density_deviation);
  }
}

TEST(SphBlowUp, BadSceneIsAnInputError) {
  solidus::test::TempDir dir;
  SphOptions o = sphtest::dam_break_2d(0.005, dir / "x.h5");
  o.fluid_blocks = {"0 0 0.1"};
  EXPECT_THROW(run_sph(o, sphtest::quiet_context()), InputError);
}
