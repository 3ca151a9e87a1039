// Determinism: 1 and 2 threads give h5diff-equal particles, series and state; a run stopped
// and resumed equals an uninterrupted one (h5diff on /data, /series, /state).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "io/checkpoint.hpp"
#include "sph/flow_rates.hpp"

#include "sph_test_support.hpp"
#include "test_support.hpp"

using namespace solidus;
using namespace solidus::sph;

namespace {
SphOptions small_dam(const std::filesystem::path& out) {
  SphOptions o = sphtest::dam_break_2d(0.005, out);
  o.end_time = 10.0;
  o.max_steps = 300;
  o.snapshot_interval = 0.0;
  o.snapshot_every = 50;
  o.reorder_every = 7;  // reorders inside the interrupted span too
  return o;
}
}  // namespace

TEST(SphDeterminism, OneAndTwoThreadsGiveEqualFiles) {
  solidus::test::TempDir dir;
  for (int threads : {1, 2}) {
    SphOptions o = small_dam(dir / ("t" + std::to_string(threads) + ".h5"));
    o.threads = threads;
    o.max_steps = 150;
    run_sph(o, sphtest::quiet_context());
  }
  for (const char* object : {"/data", "/series/run", "/state"}) {
    std::string out;
    EXPECT_EQ(solidus::test::h5diff(dir / "t1.h5", dir / "t2.h5", object, &out), 0) << object << ": " << out;
  }
}

// Runs 300 steps whole, and 150 + a resume of 150 (the resume with `--pair-loop auto`), both
// parts otherwise with `pair_loop`; expects h5diff-equal files.
void expect_resume_equals_whole(const std::string& pair_loop) {
  solidus::test::TempDir dir;
  SphOptions whole = small_dam(dir / "whole.h5");
  whole.pair_loop = pair_loop;
  run_sph(whole, sphtest::quiet_context());

  SphOptions first = small_dam(dir / "part.h5");
  first.pair_loop = pair_loop;
  first.max_steps = 150;
  run_sph(first, sphtest::quiet_context());
  SphOptions rest = small_dam(dir / "part.h5");
  rest.resume = dir / "part.h5";
  const auto s = run_sph(rest, sphtest::quiet_context());
  EXPECT_EQ(s.steps, 150);
  EXPECT_EQ(s.final_step, 300);
  for (const char* object : {"/data", "/series/run", "/state"}) {
    std::string out;
    EXPECT_EQ(solidus::test::h5diff(dir / "whole.h5", dir / "part.h5", object, &out), 0) << object << ": " << out;
  }
}

TEST(SphDeterminism, ResumeEqualsUninterruptedRun) { expect_resume_equals_whole("auto"); }

// A state written with one build of the pair loop, resumed with `--pair-loop auto`, goes on with
// that build: the result equals an uninterrupted run with it (here the baseline SSE2 build, which
// every x86-64 processor runs, while auto alone would pick the widest).
TEST(SphDeterminism, ResumeKeepsThePairLoopBuildOfTheState) { expect_resume_equals_whole("baseline"); }

// The builds agree on the physics: 300 steps of the dam break with each build this processor
// runs give the same particles to within float rounding grown over the run (1e-6 m against a
// spacing of 5e-3 m), though not bitwise.
TEST(SphDeterminism, EveryPairLoopBuildGivesTheSameFlow) {
  solidus::test::TempDir dir;
  std::vector<std::vector<double>> x;
  for (const PairLoopBuild b : {PairLoopBuild::baseline, PairLoopBuild::avx2, PairLoopBuild::avx512}) {
    if (!pair_loop_build_supported(b)) continue;
    SphOptions o = small_dam(dir / (to_string(b) + ".h5"));
    o.pair_loop = to_string(b);
    run_sph(o, sphtest::quiet_context());
    io::CheckpointReader r(o.output, {io::Stage::sph});
    x.push_back(r.read_state("sph").reals.at("x"));
  }
  ASSERT_GE(x.size(), 1u);
  for (std::size_t b = 1; b < x.size(); ++b) {
    ASSERT_EQ(x[b].size(), x[0].size());
    double worst = 0.0;
    for (std::size_t i = 0; i < x[0].size(); ++i) worst = std::max(worst, std::fabs(x[b][i] - x[0][i]));
    std::printf("pair loop builds: largest position difference after 300 steps %.3g m\n", worst);
    EXPECT_LT(worst, 1e-6) << "build " << b;
  }
}

// A first part that ends off the snapshot schedule (step 130, snapshots every 50) wrote a
// snapshot there only because it ended; the resumed output drops it, so that it equals the
// uninterrupted run on /data too (it had one snapshot more before).
TEST(SphDeterminism, ResumeAfterAnEndOffTheScheduleEqualsUninterruptedRun) {
  solidus::test::TempDir dir;
  run_sph(small_dam(dir / "whole.h5"), sphtest::quiet_context());
  SphOptions first = small_dam(dir / "part.h5");
  first.max_steps = 130;
  run_sph(first, sphtest::quiet_context());
  {
    io::CheckpointReader r(dir / "part.h5");
    EXPECT_EQ(r.resolve_step(-1), 130);
  }
  SphOptions rest = small_dam(dir / "part.h5");
  rest.resume = dir / "part.h5";
  run_sph(rest, sphtest::quiet_context());
  for (const char* object : {"/data", "/series/run", "/state"}) {
    std::string out;
    EXPECT_EQ(solidus::test::h5diff(dir / "whole.h5", dir / "part.h5", object, &out), 0) << object << ": " << out;
  }
}
