// Run control shared by the time-stepping stages (cli/run_control.hpp): the snapshot schedule
// against schedules worked out by hand, its resume state (a restored schedule goes on as the
// uninterrupted one), the stopped-run commit and its one-line message, and the resume checks.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <vector>

#include "cli/run_control.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "io/checkpoint.hpp"
#include "test_support.hpp"

using namespace solidus;

namespace {

// The steps at which a run of `steps` steps of `dt` keeps a snapshot (first and last included).
std::vector<std::int64_t> kept_steps(cli::SnapshotSchedule& schedule, double dt, std::int64_t steps) {
  std::vector<std::int64_t> kept{0};
  schedule.record(0, 0.0, true);
  for (std::int64_t step = 1; step <= steps; ++step) {
    const double time = double(step) * dt;
    const bool scheduled = schedule.due(step, time), last = step == steps;
    if (scheduled || last) {
      schedule.record(step, time, scheduled);
      kept.push_back(step);
    }
  }
  return kept;
}

}  // namespace

TEST(SnapshotSchedule, EveryIntervalOfSimulatedTimeWithTheFirstAndLastState) {
  // dt 0.3 s, every 1 s: the first steps at or past 1, 2, 3 s are 4 (1.2 s), 7 (2.1 s), 10
  // (3.0 s up to round-off: 10 * 0.3 = 3.0000000000000004); the run ends at step 11.
  cli::SnapshotSchedule schedule(1.0);
  EXPECT_EQ(kept_steps(schedule, 0.3, 11), (std::vector<std::int64_t>{0, 4, 7, 10, 11}));
  EXPECT_FALSE(schedule.last_scheduled());
  EXPECT_EQ(schedule.last_step(), 11);
  EXPECT_EQ(schedule.next_time(), 4.0);
}

TEST(SnapshotSchedule, ATimeJustBelowTheScheduleCountsWithinTheTolerance) {
  // 0.1 s steps sum to 0.9999999999999999 s after ten: on the 1 s schedule only with a tolerance.
  double t = 0.0;
  for (int i = 0; i < 10; ++i) t += 0.1;
  ASSERT_LT(t, 1.0);
  EXPECT_FALSE(cli::SnapshotSchedule(1.0).due(10, t));
  cli::SnapshotSchedule tolerant(1.0, 0, 1e-9);
  EXPECT_TRUE(tolerant.due(10, t));
  tolerant.record(10, t, true);
  EXPECT_EQ(tolerant.next_time(), 2.0);  // not 1 s again within the tolerance
}

TEST(SnapshotSchedule, EveryNStepsAndOff) {
  cli::SnapshotSchedule by_steps(0.0, 3);
  EXPECT_EQ(kept_steps(by_steps, 0.5, 10), (std::vector<std::int64_t>{0, 3, 6, 9, 10}));
  // Both measures: whichever comes first.
  cli::SnapshotSchedule both(1.0, 5);
  EXPECT_EQ(kept_steps(both, 0.3, 12), (std::vector<std::int64_t>{0, 4, 5, 7, 10, 12}));
  cli::SnapshotSchedule off(0.0, 0);
  EXPECT_EQ(kept_steps(off, 0.5, 10), (std::vector<std::int64_t>{0, 10}));
  EXPECT_THROW(cli::SnapshotSchedule(-1.0), InputError);
  EXPECT_THROW(cli::SnapshotSchedule(1.0, -2), InputError);
}

TEST(SnapshotSchedule, ARestoredScheduleGoesOnAsTheUninterruptedOne) {
  // dt 0.3 s, every 1 s, 20 steps: 1.2, 2.1, 3.0, 4.2, 5.1, 6.0 s (the last step, on it).
  cli::SnapshotSchedule whole(1.0, 0, 1e-9);
  const auto uninterrupted = kept_steps(whole, 0.3, 20);
  ASSERT_EQ(uninterrupted, (std::vector<std::int64_t>{0, 4, 7, 10, 14, 17, 20}));
  // The first part stops at step 9 (2.7 s, off the schedule), its last state kept.
  cli::SnapshotSchedule first(1.0, 0, 1e-9);
  ASSERT_EQ(kept_steps(first, 0.3, 9), (std::vector<std::int64_t>{0, 4, 7, 9}));
  io::SolverState state;
  first.save(state);
  EXPECT_EQ(state.reals.at("next_snapshot_time"), std::vector<double>{3.0});
  EXPECT_EQ(state.integers.at("last_snapshot"), (std::vector<std::int64_t>{9, 0}));
  cli::SnapshotSchedule resumed(1.0, 0, 1e-9);
  resumed.restore(state, 9, "part.h5: /state/heat");
  EXPECT_EQ(resumed.last_step(), 9);
  EXPECT_EQ(resumed.take_superseded(9), std::nullopt);  // not past it yet
  // The resumed part: its first snapshot replaces step 9's, once; the rest as uninterrupted.
  std::vector<std::int64_t> kept{0, 4, 7};
  std::vector<std::int64_t> removed;
  for (std::int64_t step = 10; step <= 20; ++step) {
    const bool scheduled = resumed.due(step, double(step) * 0.3), last = step == 20;
    if (scheduled || last) {
      if (const auto old = resumed.take_superseded(step)) removed.push_back(*old);
      resumed.record(step, double(step) * 0.3, scheduled);
      kept.push_back(step);
    }
  }
  EXPECT_EQ(kept, uninterrupted);
  EXPECT_EQ(removed, std::vector<std::int64_t>{9});
  io::SolverState at_end, whole_at_end;
  resumed.save(at_end);
  whole.save(whole_at_end);
  EXPECT_EQ(at_end.reals, whole_at_end.reals);
  EXPECT_EQ(at_end.integers, whole_at_end.integers);
}

TEST(SnapshotSchedule, StatesWrittenBeforeLastSnapshotWasRecorded) {
  io::SolverState heat;  // no record: every snapshot kept, none superseded
  heat.reals["next_snapshot_time"] = {20.0};
  cli::SnapshotSchedule a(10.0);
  a.restore(heat, 57, "old.h5");
  EXPECT_EQ(a.last_step(), 57);
  EXPECT_TRUE(a.last_scheduled());
  EXPECT_EQ(a.take_superseded(80), std::nullopt);
  io::SolverState sph = heat;  // solidus-sph's: whether the state's own snapshot was on the schedule
  sph.integers["last_snapshot_scheduled"] = {0};
  cli::SnapshotSchedule b(10.0);
  b.restore(sph, 57, "sph.h5");
  EXPECT_EQ(b.take_superseded(58), 57);
  io::SolverState none;
  try {
    cli::SnapshotSchedule(10.0).restore(none, 0, "bad.h5: /state/heat");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("bad.h5: /state/heat: no next_snapshot_time", 0), 0u) << e.what();
  }
}

TEST(StoppedRun, CommitsTheCheckpointAsStoppedAndSaysWhatItKeeps) {
  test::TempDir dir;
  const auto file = dir / "run.h5";
  for (const bool interrupted : {false, true}) {
    io::CheckpointWriter w(file, {io::Stage::heat, "solidus-test", "[section]\nkey = 1\n", {}});
    std::string message;
    bool was_interrupted = false;
    try {
      cli::commit_stopped(w, file, 4, {"the reason", 7, "what happened", " and the state of step 6", interrupted});
    } catch (const Interrupted& e) {
      message = e.what();
      was_interrupted = true;
    } catch (const RunError& e) {
      message = e.what();
    }
    EXPECT_EQ(was_interrupted, interrupted);
    const std::string kept = "what happened; " + file.string() + " keeps the snapshots up to step 4 and the state of step 6";
    EXPECT_EQ(message, interrupted ? kept + " (continue with --resume " + file.string() + ")" : kept);
    EXPECT_EQ(io::CheckpointReader(file, {io::Stage::heat}).status(), "stopped: the reason at step 7");
  }
}

TEST(RunControl, InterruptionNamesTheSignalInACooperativeSection) {
  EXPECT_EQ(cli::interruption(), std::nullopt);
  const pid_t pid = ::fork();
  if (pid == 0) {
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) std::signal(sig, SIG_DFL);
    install_interrupt_handlers();
    const CooperativeInterrupt section;
    std::raise(SIGTERM);
    ::_exit(cli::interruption() == std::optional<std::string>("interrupted by SIGTERM") ? 0 : 3);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << status;
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

TEST(RunControl, AResumedRunCanOnlyGoFurther) {
  const std::string config = "input=mesh.h5\nend-time=2.5\n";
  EXPECT_EQ(cli::check_resumed_end_time(config, 3.0, "a.h5"), 2.5);
  EXPECT_EQ(cli::check_resumed_end_time(config, 2.5, "a.h5"), 2.5);
  EXPECT_EQ(cli::check_resumed_end_time("input=mesh.h5\n", 1.0, "a.h5"), std::nullopt);
  try {
    cli::check_resumed_end_time(config, 1.0, "a.h5");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--end-time 1 s: a.h5 was run to 2.5 s; a resumed run can only go further");
  }
  EXPECT_NO_THROW(cli::check_resumed_max_steps(0, 40, "a.h5"));   // no limit
  EXPECT_NO_THROW(cli::check_resumed_max_steps(40, 40, "a.h5"));  // the same step: the same run
  try {
    cli::check_resumed_max_steps(30, 40, "a.h5");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--max-steps 30: a.h5 is already at step 40; a resumed run can only go further");
  }
  EXPECT_FALSE(cli::max_steps_reached(0, 1000));
  EXPECT_FALSE(cli::max_steps_reached(10, 9));
  EXPECT_TRUE(cli::max_steps_reached(10, 10));
}
