#pragma once
// Run control shared by the stages that step in time (solidus-heat, solidus-sph): when a
// snapshot is kept, how a run that stops early is committed and reported, and what a --resume
// must agree with. The physics solvers know none of it; a stage's loop reads (fem/heating_stage.cpp):
//
//   cli::SnapshotSchedule schedule(o.snapshot_interval, o.snapshot_every);
//   if (resuming) {
//     cli::check_resumed_options(stored_config, ctx.config, {"output", "resume", "end-time", ...}, file);
//     cli::check_resumed_end_time(stored_config, o.end_time, file);
//     ... restore the solver ...; schedule.restore(state, step, file + ": /state/<stage>");
//     cli::check_resumed_max_steps(o.max_steps, step, file);
//   } else {
//     keep_snapshot(true);                    // the first state
//   }
//   while (!finished && !cli::max_steps_reached(o.max_steps, step)) {
//     if (const auto reason = cli::interruption())
//       cli::commit_stopped(writer, o.output, schedule.last_step(), {*reason, step, *reason, "", true});
//     ... one step (on a failure: commit_stopped with interrupted = false) ...
//     const bool scheduled = schedule.due(step, time), last = finished || cli::max_steps_reached(...);
//     if (scheduled || last) keep_snapshot(scheduled);
//   }
// where keep_snapshot(scheduled) removes schedule.take_superseded(step) from the output, calls
// schedule.record(step, time, scheduled), writes the snapshot and the state with
// schedule.save(state).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "io/checkpoint.hpp"

namespace solidus::cli {

// When a stage keeps a snapshot: every `interval` of simulated time and/or every `every` steps
// (0: not by that measure), and always the first and the last state. A last state off the
// schedule (the end of the run, --max-steps) is kept too; a resumed run that goes past it
// removes it, as the uninterrupted run has no snapshot there. Saved to and restored from the
// resume state, so that a resumed run keeps the uninterrupted run's schedule.
class SnapshotSchedule {
 public:
  // `tolerance` [s]: a time this close below a scheduled time counts as on it (a run whose
  // steps land on the schedule up to round-off). InputError unless interval >= 0, every >= 0.
  explicit SnapshotSchedule(double interval, std::int64_t every = 0, double tolerance = 0.0);

  // Whether the state after a step, at (step, time), is on the schedule.
  bool due(std::int64_t step, double time) const;
  // A snapshot of the state at (step, time) was kept, on the schedule or (false) only as the
  // last state: the next one by time falls after `time`.
  void record(std::int64_t step, double time, bool scheduled);

  std::int64_t last_step() const { return last_step_; }  // -1: none kept yet
  bool last_scheduled() const { return last_scheduled_; }
  double next_time() const { return next_time_; }
  // The restored run's last snapshot, kept off the schedule, once this run is at a later step
  // (the caller removes it from its output); returned once, else nullopt.
  std::optional<std::int64_t> take_superseded(std::int64_t step);

  // Into / from a resume state: reals "next_snapshot_time", integers "last_snapshot" = {step,
  // on the schedule}. A state without "last_snapshot" (written before it was recorded) is read
  // as one whose last snapshot is of `state_step` and on the schedule, unless it holds
  // "last_snapshot_scheduled" = {0 or 1} (solidus-sph's states so far). InputError naming
  // `what` when "next_snapshot_time" is missing or not a finite time.
  void save(io::SolverState& state) const;
  void restore(const io::SolverState& state, std::int64_t state_step, const std::string& what);

 private:
  double interval_;
  std::int64_t every_;
  double tolerance_;
  double next_time_;
  std::int64_t last_step_ = -1;
  bool last_scheduled_ = true;
  std::int64_t superseded_ = -1;
};

// Whether a run limited to `max_steps` (0: no limit) has reached it at `step`.
inline bool max_steps_reached(std::int64_t max_steps, std::int64_t step) { return max_steps > 0 && step >= max_steps; }

// "interrupted by SIGTERM" once a signal came while a CooperativeInterrupt is held, else
// nullopt: a stage's loop asks between steps.
std::optional<std::string> interruption();

// A run that stops before its end: a step that fails for good, or a signal.
struct StoppedRun {
  std::string reason;        // the status: "stopped: <reason> at step <step>"
  std::int64_t step = 0;     // ... the step named there
  std::string message;       // the start of the line the tool reports
  std::string kept_state;    // after "keeps the snapshots up to step M", e.g. " and the state of step K"
  bool interrupted = false;  // by a signal: the line says how to go on, and Interrupted is thrown
};

// Commits `writer` (whose snapshots, series and state the caller has written) with the stopped
// status and throws the error the tool reports, one line:
//   "<message>; <output> keeps the snapshots up to step <last_snapshot><kept_state>"
// followed, after a signal, by " (continue with --resume <output>)": Interrupted then, else
// RunError.
[[noreturn]] void commit_stopped(io::CheckpointWriter& writer, const std::filesystem::path& output,
                                 std::int64_t last_snapshot, const StoppedRun& stop);

// The first part's --end-time from its stored configuration (nullopt: it has none); InputError
// when `end_time` is before it: "--end-time E s: FILE was run to F s; a resumed run can only go
// further".
std::optional<double> check_resumed_end_time(const std::string& stored_config, double end_time,
                                             const std::string& resume_file);
// InputError when a --max-steps (0: no limit) is before the resumed state's step.
void check_resumed_max_steps(std::int64_t max_steps, std::int64_t state_step, const std::string& resume_file);

}  // namespace solidus::cli
