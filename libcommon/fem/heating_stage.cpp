#include "fem/heating_stage.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "cli/run_control.hpp"
#include "cli/tool.hpp"
#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "core/format.hpp"
#include "core/interrupt.hpp"
#include "core/units.hpp"
#include "io/checkpoint.hpp"

namespace solidus::fem {

using units::celsius_to_kelvin;

std::vector<std::string> split_tags(const std::string& text) {
  std::string t = text;
  std::replace(t.begin(), t.end(), ',', ' ');
  std::istringstream in(t);
  std::vector<std::string> tags;
  for (std::string w; in >> w;) tags.push_back(w);
  return tags;
}

namespace {


// A temperature option [degC] in K; InputError naming it unless finite and >= absolute zero.
double kelvin(double celsius, const char* option) {
  if (!(std::isfinite(celsius) && celsius >= -273.15))
    throw InputError(std::string(option) + ": " + format_g(celsius) + " degC, expected a finite temperature >= -273.15 degC");
  return celsius_to_kelvin(celsius);
}

// The tags of a loss option, each once: a repeated tag would apply its loss twice.
std::vector<std::string> distinct_tags(const std::string& text, const char* option) {
  const auto tags = split_tags(text);
  for (std::size_t i = 0; i < tags.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (tags[i] == tags[j]) throw InputError(std::string(option) + ": tag '" + tags[i] + "' is given twice");
  return tags;
}

}  // namespace

HeatingSettings heating_settings(const HeatStageOptions& o) {
  HeatingSettings s;
  s.initial_temperature = kelvin(o.initial_C, "--initial-C");
  // Open loop has no controller to follow a programme: one given anyway would be ignored. (The
  // stored configuration of every run lists the default programme, which is no contradiction.)
  if (o.fixed_voltage > 0 && o.programme != HeatStageOptions{}.programme)
    throw InputError("--programme: not used with --fixed-voltage (open loop runs to --end-time)");
  s.programme = o.programme;
  s.fixed_voltage = o.fixed_voltage;
  s.end_time = o.end_time;
  s.dt = o.dt;
  s.dt_min = o.dt_min;
  if (o.scheme == "backward-euler") s.nonlinear.theta = 1.0;
  else if (o.scheme == "crank-nicolson") s.nonlinear.theta = 0.5;
  else throw InputError("--scheme: '" + o.scheme + "' is not backward-euler or crank-nicolson");
  s.nonlinear.tolerance_K = o.newton_tolerance_K;
  s.nonlinear.max_iterations = o.newton_max_iterations;
  if (!(o.emissivity >= 0 && o.emissivity <= 1)) throw InputError("--emissivity must lie in [0, 1]");
  for (const auto& [value, option] : {std::pair{o.contact_h, "--contact-h"}, std::pair{o.convection_h, "--convection-h"}})
    if (!(std::isfinite(value) && value >= 0))
      throw InputError(std::string(option) + ": " + format_g(value) + ", expected a finite number >= 0");
  for (const auto& tag : distinct_tags(o.radiation_tags, "--radiation-tags"))
    s.losses.push_back({LossKind::radiation, tag, o.emissivity, kelvin(o.ambient_C, "--ambient-C")});
  for (const auto& tag : distinct_tags(o.contact_tags, "--contact-tags"))
    s.losses.push_back({LossKind::contact, tag, o.contact_h, kelvin(o.grip_C, "--grip-C")});
  for (const auto& tag : distinct_tags(o.convection_tags, "--convection-tags"))
    s.losses.push_back({LossKind::convection, tag, o.convection_h, kelvin(o.convection_ambient_C, "--convection-ambient-C")});
  s.electrode_high = o.electrode_high;
  s.electrode_low = o.electrode_low;
  s.control_output = control_output_from_string(o.control_output);
  s.gains = PidGains{o.kp, o.ki, o.kd, 0.0};
  s.max_voltage = o.max_voltage;
  s.max_current = o.max_current;
  s.control_point = cli::parse_point(o.control_point, "--control-point");
  for (const auto& p : o.probes) s.probes.push_back(parse_probe(p, "--probe"));
  check_probe_names(s.probes, "--probe");
  s.mesh_name = o.input.string();
  return s;
}

namespace {

// The progress line of a step. No setpoint (open loop, a power-off segment): no control error.
std::string progress_line(const HeatingSimulation& sim, const HeatingRow& row) {
  char error[40] = "";
  if (std::isfinite(row.error)) std::snprintf(error, sizeof error, ", error %+.2f K", row.error);
  char line[256];
  std::snprintf(line, sizeof line, "t = %.2f / %.2f s, step %lld, dt %.3g s, control %.1f degC%s, P %.0f W", sim.time(),
                sim.end_time(), static_cast<long long>(sim.step_count()), row.dt,
                units::kelvin_to_celsius(row.control_temperature), error, row.power);
  return line;
}

}  // namespace

void run_heat_stage(const HeatStageOptions& o, const cli::ToolContext& ctx) {
  HeatingSettings settings = heating_settings(o);
  if (!(o.snapshot_interval > 0) || !std::isfinite(o.snapshot_interval))
    throw InputError("--snapshot-interval: expected a finite time > 0 s");
  if (o.max_steps < 0) throw InputError("--max-steps must not be negative");
  // Before anything is written: the output must not replace an input.
  refuse_same_file(o.output, "--output", {{o.input, "--input"}, {o.material, "--material"}});
  const io::CheckpointReader in(o.input, {io::Stage::mesh});
  in.require_complete();
  const mesh::TetMesh mesh = in.read_mesh();
  const materials::Material material = materials::load_material(o.material);
  const auto relation = material.enthalpy(materials::enthalpy_model_from_string(o.enthalpy_model));

  HeatingSimulation sim(mesh, material, *relation, settings);
  cli::SnapshotSchedule schedule(o.snapshot_interval, 0, sim.end_tolerance());
  // The state the stage writes: the simulation's and the snapshot schedule.
  auto stage_state = [&]() {
    io::SolverState st = sim.state();
    schedule.save(st);
    return st;
  };
  // Open loop: the state before the first step that the end time shortened (the last, or a
  // pair split to avoid a sliver before it), once the run has come that far. A resume to a
  // later --end-time goes on from it: an uninterrupted run to that time takes the full step there.
  std::optional<io::SolverState> state_before_end;
  io::Header header;
  header.stage = io::Stage::heat;
  header.tool = ctx.tool.empty() ? "solidus-heat" : ctx.tool;
  header.config = ctx.config;
  header.inputs = {o.input};
  std::unique_ptr<io::CheckpointWriter> out;
  std::vector<std::int64_t> beyond_state;  // snapshot steps of the resumed file past its state
  if (!o.resume.empty()) {
    const io::CheckpointReader r(o.resume, {io::Stage::heat});
    if (!r.has_state("heat")) throw InputError(o.resume.string() + ": no /state/heat to resume from");
    // The output describes the whole run with this run's options: they must be the first
    // part's, but for where the run ends (a longer programme or end time, more steps) and the
    // Newton settings with which a step that did not converge is taken again.
    cli::check_resumed_options(r.config(), ctx.config,
                               {"output", "resume", "max-steps", "programme", "end-time", "dt-min",
                                "newton-max-iterations", "newton-tolerance-K", "quiet", "debug"},
                               o.resume.string());
    // "A longer programme": the run's own segments first, unchanged, then more. Another ramp
    // would have driven the first part differently.
    if (const auto before = cli::config_value(r.config(), "programme"), now = cli::config_value(ctx.config, "programme");
        before && now) {
      auto squeezed = [](std::string t) {
        t.erase(std::remove_if(t.begin(), t.end(), [](char c) { return std::isspace(static_cast<unsigned char>(c)) || c == '"'; }),
                t.end());
        while (!t.empty() && t.back() == ';') t.pop_back();
        return t;
      };
      const std::string a = squeezed(*before), b = squeezed(*now);
      if (!(b == a || (b.rfind(a, 0) == 0 && b[a.size()] == ';')))
        throw InputError("--programme: " + *now + " does not continue the programme of " + o.resume.string() + ", " +
                         *before + " (a resumed run may only add segments after it)");
    }
    // Open loop: a later end goes on from the state before the steps the first end shortened,
    // as an uninterrupted run to the later end takes full steps there.
    bool later_end = false;
    if (o.fixed_voltage > 0)
      if (const auto first_end = cli::check_resumed_end_time(r.config(), o.end_time, o.resume.string()))
        later_end = o.end_time > *first_end;
    // The run goes on on --input's mesh, and its output keeps FILE's: they must be one.
    {
      const mesh::TetMesh resumed = r.read_mesh();
      if (resumed.nodes != mesh.nodes || resumed.tets != mesh.tets)
        throw InputError("--resume " + o.resume.string() + ": its mesh is not the mesh of --input " + o.input.string() +
                         " (resume with the mesh the run was made on)");
    }
    const bool from_before_end = later_end && r.has_state("heat_before_end");
    const io::SolverState state = r.read_state(from_before_end ? "heat_before_end" : "heat");
    sim.restore(state, r.read_series("probes"), r.read_series("energy"), r.read_series("control"), o.resume.string());
    schedule.restore(state, sim.step_count(), o.resume.string() + ": /state/heat");
    // The state is that of the last completed step, at or after the last snapshot.
    const auto snapshots = r.steps();
    if (snapshots.empty()) throw InputError(o.resume.string() + ": /data: no snapshots to continue from");
    if (!from_before_end && sim.step_count() < snapshots.back().step)
      throw InputError(o.resume.string() + ": /state/heat is of step " + std::to_string(sim.step_count()) +
                       ", before the last snapshot (step " + std::to_string(snapshots.back().step) + ")");
    cli::check_resumed_max_steps(o.max_steps, sim.step_count(), o.resume.string());
    if (!from_before_end && r.has_state("heat_before_end")) state_before_end = r.read_state("heat_before_end");
    // Snapshots beyond the restored state (those of the shortened steps) are not the
    // uninterrupted run's: gone once this run writes its first snapshot.
    for (const auto& info : snapshots)
      if (info.step > sim.step_count()) beyond_state.push_back(info.step);
    out = io::CheckpointWriter::append(o.resume, o.output, header);
  } else {
    out = std::make_unique<io::CheckpointWriter>(o.output, header);
    out->write_mesh(mesh);
  }
  auto write_series_and_state = [&]() {
    out->write_series("probes", sim.probe_series());
    out->write_series("energy", sim.energy_series());
    out->write_series("control", sim.control_series());
    out->write_state("heat", stage_state());
    if (state_before_end) out->write_state("heat_before_end", *state_before_end);
    else out->remove("/state/heat_before_end");
  };
  // The resumed run's snapshot that an uninterrupted run does not have (the last of a run
  // stopped by --max-steps, off the schedule): gone once this run has gone past it, so that
  // the output equals the uninterrupted run's.
  auto drop_superseded_snapshot = [&]() {
    if (const auto step = schedule.take_superseded(sim.step_count())) out->remove("/data/" + std::to_string(*step));
  };
  auto drop_snapshots_beyond_state = [&]() {
    for (const std::int64_t step : beyond_state) out->remove("/data/" + std::to_string(step));
    beyond_state.clear();
  };
  auto keep_snapshot = [&](bool scheduled) {
    drop_snapshots_beyond_state();
    drop_superseded_snapshot();
    schedule.record(sim.step_count(), sim.time(), scheduled);
    out->write_snapshot(sim.snapshot());
    write_series_and_state();
    out->flush();  // a killed run's temporary file then holds every snapshot so far
  };
  // From here a signal lets the run stop between steps, or the commit finish.
  const CooperativeInterrupt stop_between_steps;
  try {
    if (sim.step_count() == 0) keep_snapshot(true);
    while (!sim.finished() && !cli::max_steps_reached(o.max_steps, sim.step_count())) {
      // Between steps: the state is that of the last completed step.
      if (const auto reason = cli::interruption()) throw Interrupted(*reason);
      if (sim.open_loop() && sim.next_dt() != sim.nominal_dt() && !state_before_end) state_before_end = stage_state();
      const HeatingRow& row = sim.advance();
      if (ctx.progress) ctx.progress->report(progress_line(sim, row), sim.finished());
      const bool last = sim.finished() || cli::max_steps_reached(o.max_steps, sim.step_count());
      const bool scheduled = schedule.due(sim.step_count(), sim.time());
      if (scheduled || last) keep_snapshot(scheduled);
    }
  } catch (const RunError& e) {
    // Keep what was computed: the snapshots so far and the state of the last completed step
    // (a resume with, say, a smaller --dt-min goes on from there).
    drop_snapshots_beyond_state();
    drop_superseded_snapshot();
    write_series_and_state();
    cli::commit_stopped(*out, o.output, schedule.last_step(),
                        {e.what(), sim.step_count() + 1, e.what(), " and the state of step " + std::to_string(sim.step_count()),
                         dynamic_cast<const Interrupted*>(&e) != nullptr});
  }
  // The last state is always a snapshot, so the series and state are in the file already.
  drop_superseded_snapshot();

  // Summary on stderr (the checkpoint holds everything).
  const auto& e = sim.energy_series();
  const double joule = e.column("joule_energy").back();
  const double balance = e.column("balance_error").back();
  if (ctx.progress && !ctx.quiet) {
    // Open loop (--fixed-voltage) has no controller, hence no control error to report.
    const double tracking = sim.max_tracking_error(1.0);
    char control[96] = "";
    if (std::isfinite(tracking))
      std::snprintf(control, sizeof control, "; largest control error after 1 s of each segment %.3f K", tracking);
    char line[512];
    std::snprintf(line, sizeof line,
                  "done: %lld steps, %ld Newton iterations, %ld factorisations, %ld CG iterations; Joule energy %.6g J, balance error %.3g J (%.2e of input)%s",
                  static_cast<long long>(sim.step_count()), sim.newton_iterations(), sim.factorizations(), sim.cg_iterations(), joule, balance,
                  joule > 0 ? std::abs(balance) / joule : 0.0, control);
    ctx.progress->report(line, true);
  }
  out->commit();
}

}  // namespace solidus::fem
