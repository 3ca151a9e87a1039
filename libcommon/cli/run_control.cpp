#include "cli/run_control.hpp"

#include <cmath>

#include "cli/tool.hpp"
#include "core/error.hpp"
#include "core/format.hpp"
#include "core/interrupt.hpp"

namespace solidus::cli {

SnapshotSchedule::SnapshotSchedule(double interval, std::int64_t every, double tolerance)
    : interval_(interval), every_(every), tolerance_(tolerance), next_time_(interval) {
  if (!(interval >= 0.0) || !std::isfinite(interval))
    throw InputError("--snapshot-interval: " + format_g(interval) + ", expected a finite time >= 0 s");
  if (every < 0) throw InputError("--snapshot-every: " + std::to_string(every) + ", expected a step count >= 0");
}

bool SnapshotSchedule::due(std::int64_t step, double time) const {
  if (every_ > 0 && step % every_ == 0) return true;
  return interval_ > 0.0 && time >= next_time_ - tolerance_;
}

void SnapshotSchedule::record(std::int64_t step, double time, bool scheduled) {
  // The first state is kept before the schedule starts: the first snapshot by time is at
  // `interval` whatever the tolerance.
  if (step > 0 && interval_ > 0.0)
    while (next_time_ <= time + tolerance_) next_time_ += interval_;
  last_step_ = step;
  last_scheduled_ = scheduled;
}

std::optional<std::int64_t> SnapshotSchedule::take_superseded(std::int64_t step) {
  if (superseded_ < 0 || step <= superseded_) return std::nullopt;
  const std::int64_t s = superseded_;
  superseded_ = -1;
  return s;
}

void SnapshotSchedule::save(io::SolverState& state) const {
  state.reals["next_snapshot_time"] = {next_time_};
  state.integers["last_snapshot"] = {last_step_, last_scheduled_ ? 1 : 0};
}

void SnapshotSchedule::restore(const io::SolverState& state, std::int64_t state_step, const std::string& what) {
  const auto next = state.reals.find("next_snapshot_time");
  if (next == state.reals.end() || next->second.size() != 1 || !std::isfinite(next->second[0]))
    throw InputError(what + ": no next_snapshot_time, a finite time, in its state (not a state this stage wrote)");
  next_time_ = next->second[0];
  last_step_ = state_step;
  last_scheduled_ = true;
  if (const auto it = state.integers.find("last_snapshot"); it != state.integers.end() && it->second.size() == 2) {
    last_step_ = it->second[0];
    last_scheduled_ = it->second[1] != 0;
  } else if (const auto legacy = state.integers.find("last_snapshot_scheduled");
             legacy != state.integers.end() && legacy->second.size() == 1) {
    last_scheduled_ = legacy->second[0] != 0;
  }
  superseded_ = last_scheduled_ ? -1 : last_step_;
}

std::optional<std::string> interruption() {
  if (!interrupt_requested()) return std::nullopt;
  return std::string("interrupted by ") + signal_name(interrupt_signal());
}

void commit_stopped(io::CheckpointWriter& writer, const std::filesystem::path& output, std::int64_t last_snapshot,
                    const StoppedRun& stop) {
  writer.set_status("stopped: " + stop.reason + " at step " + std::to_string(stop.step));
  writer.commit();
  const std::string message = stop.message + "; " + output.string() + " keeps the snapshots up to step " +
                              std::to_string(last_snapshot) + stop.kept_state;
  if (stop.interrupted) throw Interrupted(message + " (continue with --resume " + output.string() + ")");
  throw RunError(message);
}

std::optional<double> check_resumed_end_time(const std::string& stored_config, double end_time,
                                             const std::string& resume_file) {
  const auto before = config_value(stored_config, "end-time");
  if (!before) return std::nullopt;
  double first_end = 0.0;
  try {
    first_end = std::stod(*before);
  } catch (const std::exception&) {
    throw InputError("--resume " + resume_file + ": its configuration has end-time=" + *before + ", not a time");
  }
  if (end_time < first_end)
    throw InputError("--end-time " + format_g(end_time) + " s: " + resume_file + " was run to " + *before +
                     " s; a resumed run can only go further");
  return first_end;
}

void check_resumed_max_steps(std::int64_t max_steps, std::int64_t state_step, const std::string& resume_file) {
  if (max_steps > 0 && max_steps < state_step)
    throw InputError("--max-steps " + std::to_string(max_steps) + ": " + resume_file + " is already at step " +
                     std::to_string(state_step) + "; a resumed run can only go further");
}

}  // namespace solidus::cli
