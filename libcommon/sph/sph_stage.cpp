#include "sph/sph_stage.hpp"

#include <omp.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <sstream>
#include <type_traits>

#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "core/format.hpp"
#include "core/interrupt.hpp"
#include "core/units.hpp"
#include "cli/run_control.hpp"
#include "io/checkpoint.hpp"
#include "sph/flow_rates.hpp"
#include "sph/particle_io.hpp"

namespace solidus::sph {

namespace fs = std::filesystem;

// The "run" series' columns and units; heat on adds its summaries (HeatSummary), --outflow
// remove what has left. In 2D the energies, enthalpy, masses and volumes are per metre of depth.
void add_run_columns(io::Series& series, const SolverSettings& settings) {
  const int dimension = settings.terms.dim;
  const std::string per_depth = dimension == 2 ? "/m" : "";
  const std::pair<const char*, std::string> columns[] = {
      {"step", "1"},          {"time", "s"},           {"dt", "s"},
      {"dt_binding", "1"},    {"kinetic_energy", "J" + per_depth}, {"max_speed", "m/s"},
      {"mean_neighbours", "1"}, {"min_density", "kg/m^3"}, {"max_density", "kg/m^3"}};
  for (const auto& [name, unit] : columns) series.add_column(name, unit);
  if (settings.heat.on()) {
    const std::pair<const char*, std::string> heat_columns[] = {
        {"min_temperature", "K"}, {"max_temperature", "K"}, {"total_enthalpy", "J" + per_depth},
        {"liquid_fraction", "1"}, {"mushy_volume", dimension == 2 ? "m^2" : "m^3"}, {"wall_heat", "J" + per_depth}};
    for (const auto& [name, unit] : heat_columns) series.add_column(name, unit);
    if (settings.phase.on) {
      series.add_column("heat_only", "1");
      series.add_column("solid_fraction", "1");
      series.add_column("void_volume", dimension == 2 ? "m^2" : "m^3");
    }
  }
  if (settings.outflow == Outflow::remove) {
    series.add_column("outflow_particles", "1");
    series.add_column("outflow_mass", "kg" + per_depth);
    if (settings.heat.on()) series.add_column("outflow_enthalpy", "J" + per_depth);
  }
}

std::vector<double> run_row(const FlowSolver& solver, const StepReport& r, std::int64_t pairs,
                            const std::vector<std::array<double, 3>>& probes) {
  const std::size_t n = solver.particle_count();
  const StateSummary s = solver.summary();
  const SolverSettings& settings = solver.settings();
  std::vector<double> row = {double(solver.step()), solver.time(), r.dt, double(int(r.binding)), s.kinetic_energy,
                             s.max_speed,
                             r.force_evaluations ? double(pairs) / (double(r.force_evaluations) * double(n)) : 0.0,
                             s.min_density, s.max_density};
  if (settings.heat.on()) {
    const HeatSummary t = solver.heat_summary();
    row.insert(row.end(), {t.min_temperature, t.max_temperature, t.total_enthalpy, t.liquid_fraction, t.mushy_volume,
                           t.wall_heat});
    if (settings.phase.on) row.insert(row.end(), {r.heat_only ? 1.0 : 0.0, t.solid_fraction, t.void_volume});
  }
  if (settings.outflow == Outflow::remove) {
    const SolverHistory& h = solver.history();
    row.insert(row.end(), {double(h.outflow_particles), h.outflow_mass});
    if (settings.heat.on()) row.push_back(h.outflow_enthalpy);
  }
  if (settings.heat.on())
    for (const auto& x : probes) row.push_back(solver.probe_temperature(x));
  return row;
}

io::SolverState flow_solver_state(const FlowSolver& solver) {
  io::SolverState st = solver_history_state(solver);
  save_state(solver.particles_in_id_blocks().particles, st);
  return st;
}

io::SolverState solver_history_state(const FlowSolver& solver) {
  io::SolverState st;
  const SolverHistory& h = solver.history();
  st.reals["time"] = {h.time};
  st.integers["step"] = {h.step};
  st.reals["wall_heat"] = {h.wall_heat};
  st.reals["source_heat"] = {h.source_heat};
  st.integers["regime"] = {h.heat_only ? 1 : 0, h.calm_steps};
  if (solver.settings().heat.on()) st.reals["wall_conduction_lag"] = {h.wall_conduction_lag};
  if (solver.settings().outflow == Outflow::remove) {
    st.integers["outflow_particles"] = {h.outflow_particles};
    st.reals["outflow"] = {h.outflow_mass, h.outflow_enthalpy};
  }
  // Any order resumes bitwise (the cell list orders each cell by id): id order, as on any number of processes.
  st.text["layout"] = "id order";
  // The build of the pair loop that made this state: a resume with another differs in the last bits.
  st.text["pair_loop_build"] = to_string(solver.settings().terms.build);
  return st;
}

namespace {
template <class T>
std::vector<T> take(const std::map<std::string, std::vector<T>>& m, const std::string& key, std::size_t n,
                    const fs::path& file) {
  auto it = m.find(key);
  if (it == m.end() || (n != 0 && it->second.size() != n))
    throw InputError(file.string() + ": /state/sph/" + std::string(std::is_same_v<T, double> ? "reals/" : "integers/") +
                     key + " missing or not of length " + std::to_string(n));
  return it->second;
}
}  // namespace

SolverHistory history_from_state(const io::SolverState& st, const fs::path& file) {
  SolverHistory history;
  history.time = take(st.reals, "time", 1, file)[0];
  history.wall_heat = take(st.reals, "wall_heat", 1, file)[0];
  if (st.reals.count("source_heat")) history.source_heat = take(st.reals, "source_heat", 1, file)[0];
  history.step = take(st.integers, "step", 1, file)[0];
  const auto regime = take(st.integers, "regime", 2, file);
  if ((regime[0] != 0 && regime[0] != 1) || regime[1] < 0)
    throw InputError(file.string() + ": /state/sph/integers/regime holds no regime a run has");
  history.heat_only = regime[0] == 1;
  history.calm_steps = regime[1];
  if (st.reals.count("wall_conduction_lag")) {
    history.wall_conduction_lag = take(st.reals, "wall_conduction_lag", 1, file)[0];
    if (!(history.wall_conduction_lag >= 0.0) || !std::isfinite(history.wall_conduction_lag))
      throw InputError(file.string() + ": /state/sph/reals/wall_conduction_lag holds no lag a run has (a time >= 0)");
  }
  if (st.integers.count("outflow_particles")) {
    history.outflow_particles = take(st.integers, "outflow_particles", 1, file)[0];
    const auto outflow = take(st.reals, "outflow", 2, file);
    if (history.outflow_particles < 0 || !(outflow[0] >= 0.0) || !std::isfinite(outflow[1]))
      throw InputError(file.string() + ": /state/sph/integers/outflow_particles or reals/outflow holds no outflow a run has");
    history.outflow_mass = outflow[0];
    history.outflow_enthalpy = outflow[1];
  }
  return history;
}

void check_output_paths(const SphOptions& o) {
  check_output_path(o.output, "--output");
  if (!o.timing.empty()) {
    check_output_path(o.timing, "--timing");
    refuse_same_file(o.timing, "--timing",
                     {{o.output, "--output"}, {o.output.string() + ".xmf", "the output's XDMF file"},
                      {o.input, "--input"}, {o.resume, "--resume"}});
  }
}

SphRunSummary run_sph(const SphOptions& o, const cli::ToolContext& ctx) {
  if (o.threads > 0) omp_set_num_threads(o.threads);
  check_output_paths(o);
  SphSetup setup = setup_from(o);
  // Under mpirun, every process runs this function on every particle it reads; the solver keeps
  // each one's box. Process 0 writes the output and reports progress.
  const parallel::Communicator comm = parallel::Communicator::world();
  const bool writes = comm.rank() == 0;
  setup.settings.comm = comm;
  const std::size_t n = setup.particles.size();
  const int dimension = setup.settings.terms.dim;

  io::Header header;
  header.stage = io::Stage::sph;
  header.tool = ctx.tool.empty() ? "solidus-sph" : ctx.tool;
  header.config = ctx.config;
  header.dimension = dimension;
  if (!o.input.empty()) header.inputs.push_back(o.input);

  std::unique_ptr<io::CheckpointWriter> writer;
  io::Series series;
  std::int64_t step = 0;
  double time = 0.0;
  SolverHistory history;
  // Every --snapshot-interval and --snapshot-every, the first and the last state; a resumed
  // run removes the first part's last snapshot if that was off the schedule.
  cli::SnapshotSchedule schedule(o.snapshot_interval, o.snapshot_every);
  if (!o.resume.empty()) {
    io::CheckpointReader r(o.resume, {io::Stage::sph});
    if (!r.has_state("sph")) throw InputError(o.resume.string() + ": no /state/sph to resume from");
    // The output will describe the whole run with this run's options: they must be the first
    // part's, but for where the run ends and how it is computed.
    cli::check_resumed_options(r.config(), ctx.config,
                               {"output", "resume", "end-time", "max-steps", "threads", "timing", "pair-loop",
                                "quiet", "debug"},
                               o.resume.string());
    cli::check_resumed_end_time(r.config(), o.end_time, o.resume.string());
    const io::SolverState st = r.read_state("sph");
    const auto ids = take(st.integers, "id", 0, o.resume);
    // With --outflow remove, the particles that left the domain are not in the state.
    const bool outflow = setup.settings.outflow == Outflow::remove;
    if (outflow ? ids.size() > n : ids.size() != n)
      throw InputError(o.resume.string() + ": /state/sph holds " + std::to_string(ids.size()) + " particles, the options describe " +
                       (outflow ? "at most " : "") + std::to_string(n) + " (resume with the same options)");
    std::vector<std::uint64_t> known(setup.particles.id);  // the ids of the particles the options describe
    std::sort(known.begin(), known.end());
    for (const auto id : ids)
      if (id < 0 || !std::binary_search(known.begin(), known.end(), std::uint64_t(id)))
        throw InputError(o.resume.string() + ": /state/sph/integers/id holds " + std::to_string(id) +
                         ", not an id of the options' " + std::to_string(n) + " particles");
    setup.particles = restore_state(st, ids.size(), o.resume);
    const std::size_t remaining = ids.size();
    for (std::size_t i = 0; i < remaining; ++i)
      if (setup.particles.motion[i] >= std::int32_t(setup.settings.motions.size()))
        throw InputError(o.resume.string() + ": /state/sph/motion refers to a --plate-motion the options lack");
    // Bit-exact resume needs the build of the pair loop that wrote the state: `auto` picks it
    // when this processor runs it; otherwise the run goes on with another and says so.
    if (auto it = st.text.find("pair_loop_build"); it != st.text.end()) {
      PairLoopBuild& build = setup.settings.terms.build;
      for (const PairLoopBuild b : {PairLoopBuild::baseline, PairLoopBuild::avx2, PairLoopBuild::avx512})
        if (to_string(b) == it->second && o.pair_loop == "auto" && pair_loop_build_supported(b)) build = b;
      if (to_string(build) != it->second)
        std::fprintf(stderr, "%s: note: %s was written with the %s pair loop, this run uses %s: the result "
                             "differs from an uninterrupted run in the last bits\n",
                     header.tool.c_str(), o.resume.string().c_str(), it->second.c_str(), to_string(build).c_str());
    }
    history = history_from_state(st, o.resume);
    time = history.time;
    step = history.step;
    schedule.restore(st, step, o.resume.string() + ": /state/sph");
    // The state is written with each snapshot: it is the last one's.
    if (const auto last = r.steps(); last.empty() || last.back().step != step || !(last.back().time == time))
      throw InputError(o.resume.string() + ": /state/sph is of step " + std::to_string(step) + ", t = " + format_g(time) +
                       " s, not of the last snapshot (" +
                       (last.empty() ? std::string("none") : "step " + std::to_string(last.back().step)) +
                       "); not a state solidus-sph wrote");
    cli::check_resumed_max_steps(o.max_steps, step, o.resume.string());
    // The series up to the resumed step (a stopped run may have rows beyond its last snapshot).
    const auto names = r.series_names();
    if (std::find(names.begin(), names.end(), "run") != names.end()) {
      const io::Series old = r.read_series("run");
      const auto& steps = old.column("step");
      series.names = old.names;
      series.units = old.units;
      series.columns.assign(old.names.size(), {});
      for (std::size_t row = 0; row < old.rows(); ++row) {
        if (steps[row] > double(step)) break;
        for (std::size_t c = 0; c < old.names.size(); ++c) series.columns[c].push_back(old.columns[c][row]);
      }
    }
    if (writes) writer = io::CheckpointWriter::append(o.resume, o.output, header);
  } else if (writes) {
    writer = std::make_unique<io::CheckpointWriter>(o.output, header);
  }
  // Every process writes its own particles into the one file (process 0's writer lays it out).
  if (writes && !comm.alone()) writer->share_with(comm);
  if (!writes) writer = io::CheckpointWriter::follower(o.output, comm);
  const bool heat = setup.settings.heat.on();
  std::vector<std::array<double, 3>> probes;
  if (!o.probes.empty() && !heat) throw InputError("--probe: reads temperatures, which need --material FILE");
  std::vector<std::pair<std::string, Eigen::Vector3d>> named;
  for (const auto& text : o.probes) named.push_back(cli::parse_probe(text, "--probe"));
  cli::check_probe_names(named, "--probe");
  for (const auto& [name, x] : named) {
    if (dimension == 2 && x[2] != 0.0) throw InputError("--probe: '" + name + "' has z != 0 in a 2D run (the x-y plane)");
    probes.push_back({x[0], x[1], x[2]});
  }
  if (series.names.empty()) {
    add_run_columns(series, setup.settings);
    for (const auto& [name, x] : named) series.add_column("probe_" + name, "K");
  }

  const PairLoopBuild settings_build = setup.settings.terms.build;
  // The particles of --input set the domain's cells and the initial state: what they cannot
  // give names the file.
  const std::string particles_from = o.input.empty() ? std::string() : o.input.string() + ": ";
  auto solver_of = [&]() {
    try {
      return FlowSolver(std::move(setup.settings), std::move(setup.particles), history);
    } catch (const InputError& e) {
      throw InputError(particles_from + e.what());
    }
  };
  FlowSolver solver = solver_of();
  const std::string species = setup.species;
  SphRunSummary sum;
  auto write_snapshot = [&](double dt, bool scheduled) {
    const auto started = std::chrono::steady_clock::now();
    const auto old = schedule.take_superseded(solver.step());
    schedule.record(solver.step(), solver.time(), scheduled);
    // This process's block of the particles in id order: its rows of the snapshot and the state.
    const FlowSolver::IdBlock block = solver.particles_in_id_blocks();
    const io::Rows rows{block.first_row, block.total};
    // Of the writer's calls, the two with rows and flush() are every process's; the others process 0's.
    if (old) writer->remove("/data/" + std::to_string(*old));
    io::Snapshot snap;
    snap.step = solver.step();
    snap.time = solver.time();
    snap.dt = dt;
    snap.particles.emplace(species, snapshot_particles(block.particles, solver.settings().terms.h,
                                                       solver.settings().eos, &solver.settings().phase));
    writer->write_snapshot(snap, rows);
    io::SolverState state = solver_history_state(solver), particles;
    schedule.save(state);
    save_state(block.particles, particles);
    writer->write_state("sph", state, particles, rows);
    writer->write_series("run", series);
    writer->flush();
    ++sum.snapshots;
    sum.snapshot_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  };
  auto add_row = [&](const StepReport& r, std::int64_t pairs) { series.add_row(run_row(solver, r, pairs, probes)); };

  sum.particles = n;
  sum.fluid = std::size_t(comm.sum(std::int64_t(solver.particles().fluid_count())));
  if (o.resume.empty()) {
    if (auto bad = solver.check()) throw InputError(particles_from + "initial state: " + bad->message);
    StepReport r0;
    add_row(r0, 0);
    write_snapshot(0.0, true);
  }
  // Keeps the snapshots so far (and the state of the last one, for --resume) under a status
  // saying why the run stopped, and throws the tool's one-line report.
  auto stop = [&](const std::string& reason, const std::string& message, bool interrupted) {
    // Every process stops here together; process 0 keeps the output and reports, and the others
    // wait until it has (a process that ended first would make mpirun kill the rest).
    if (writes) {
      try {
        writer->write_series("run", series);
        cli::commit_stopped(*writer, o.output, schedule.last_step(), {reason, solver.step(), message, "", interrupted});
      } catch (...) {
        comm.barrier();
        throw;
      }
    }
    comm.barrier();
    if (interrupted) throw Interrupted(message);
    throw RunError(message);
  };
  const auto t0 = std::chrono::steady_clock::now();
  StepReport report;
  // From here a signal lets the loop stop between steps, or the final commit finish.
  const CooperativeInterrupt stop_between_steps;
  while (solver.time() < o.end_time && !cli::max_steps_reached(o.max_steps, solver.step())) {
    // A signal reaches the processes at different steps: they stop at the first step any has seen it.
    if (const auto reason = cli::interruption(); comm.any(reason.has_value())) {
      const std::string why = reason.value_or("interrupted");
      stop(why, why + " at step " + std::to_string(solver.step()) + ", t = " + format_g(solver.time()) + " s", true);
    }
    const double next_snapshot = o.snapshot_interval > 0.0 ? schedule.next_time() : o.end_time;
    if (const auto bad = solver.advance(report, std::min(o.end_time, next_snapshot)))
      stop(bad->criterion, bad->message, false);
    ++sum.steps;
    sum.pairs += report.pairs;
    sum.force_evaluations += report.force_evaluations;
    ++sum.binding_counts[int(report.binding)];
    if (solver.step() % o.series_every == 0) add_row(report, report.pairs);
    if (schedule.due(solver.step(), solver.time())) write_snapshot(report.dt, true);
    if (writes && ctx.progress && ctx.progress->due())
      ctx.progress->report("step " + std::to_string(solver.step()) + ", t = " + format_g(solver.time()) +
                           " s, dt = " + format_g(report.dt) + " s (" + to_string(report.binding) + ")");
  }
  sum.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (schedule.last_step() != solver.step()) write_snapshot(report.dt, false);  // the end, off the schedule
  sum.final_step = solver.step();
  sum.final_time = solver.time();
  // What the decomposition moved, per process and step (means over the processes).
  DecompositionTraffic traffic;
  if (const BoxDecomposition* d = solver.decomposition()) traffic = d->traffic();
  const std::vector<std::int64_t> moved =
      comm.sum({traffic.halo_particles, traffic.halo_exchanges, traffic.bytes_sent, traffic.migrated});
  const double halo_per_exchange = moved[1] ? double(moved[0]) / double(moved[1]) : 0.0;
  const double bytes_per_step = sum.steps ? double(moved[2]) / double(comm.size()) / double(sum.steps) : 0.0;
  if (!writes) return sum;
  writer->commit();
  // Wall-clock figures of this run (not of a resumed run's earlier part) go to their own file:
  // in the checkpoint they would make equal runs give different files.
  if (!o.timing.empty()) {
    std::ostringstream csv;
    csv.precision(17);
    csv << "steps,particles,fluid_particles,force_evaluations,pairs,wall_time_s,particle_steps_per_second,"
           "pairs_per_second,mean_neighbours,threads,pair_loop_build,processes,halo_particles_per_process,"
           "bytes_sent_per_process_step,migrated_particles,snapshots,snapshot_write_s\n"
        << sum.steps << ',' << n << ',' << sum.fluid << ',' << sum.force_evaluations << ',' << sum.pairs << ','
        << sum.wall_seconds << ',' << sum.particle_steps_per_second() << ',' << sum.pairs_per_second() << ','
        << sum.mean_neighbours() << ',' << omp_get_max_threads() << ',' << to_string(settings_build) << ','
        << comm.size() << ',' << halo_per_exchange << ',' << bytes_per_step << ',' << moved[3] << ',' << sum.snapshots
        << ',' << sum.snapshot_seconds << '\n';
    write_text_atomically(o.timing, csv.str());
  }
  if (ctx.progress)
    ctx.progress->report(std::to_string(sum.steps) + " steps to t = " + format_g(sum.final_time) + " s in " +
                             format_g(sum.wall_seconds) + " s: " + format_g(sum.particle_steps_per_second()) +
                             " particle-steps/s, " + format_g(sum.pairs_per_second()) + " pairs/s, " +
                             format_g(sum.mean_neighbours()) + " neighbours (" + to_string(settings_build) +
                             " pair loop)",
                         true);
  return sum;
}

}  // namespace solidus::sph
