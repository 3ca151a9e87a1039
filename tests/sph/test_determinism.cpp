// Determinism: 1 and 2 threads give h5diff-equal particles, series and state; a run stopped
// and resumed equals an uninterrupted one (h5diff on /data, /series, /state).
#include <gtest/gtest.h>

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
int h5diff(const std::filesystem::path& a, const std::filesystem::path& b, const std::string& object,
           std::string* out) {
  return solidus::test::run_command("h5diff " + a.string() + " " + b.string() + " " + object + " " + object, out);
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
    EXPECT_EQ(h5diff(dir / "t1.h5", dir / "t2.h5", object, &out), 0) << object << ": " << out;
  }
}

TEST(SphDeterminism, ResumeEqualsUninterruptedRun) {
  solidus::test::TempDir dir;
  SphOptions whole = small_dam(dir / "whole.h5");
  run_sph(whole, sphtest::quiet_context());

  SphOptions first = small_dam(dir / "part.h5");
  first.max_steps = 150;
  run_sph(first, sphtest::quiet_context());
  SphOptions rest = small_dam(dir / "part.h5");
  rest.resume = dir / "part.h5";
  const auto s = run_sph(rest, sphtest::quiet_context());
  EXPECT_EQ(s.steps, 150);
  EXPECT_EQ(s.final_step, 300);
  for (const char* object : {"/data", "/series/run", "/state"}) {
    std::string out;
    EXPECT_EQ(h5diff(dir / "whole.h5", dir / "part.h5", object, &out), 0) << object << ": " << out;
  }
}
