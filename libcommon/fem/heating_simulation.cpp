#include "fem/heating_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/error.hpp"

namespace solidus::fem {

ControlOutput control_output_from_string(const std::string& s) {
  if (s == "power") return ControlOutput::power;
  if (s == "voltage") return ControlOutput::voltage;
  if (s == "current") return ControlOutput::current;
  throw InputError("--control-output: '" + s + "' is not one of power, voltage, current");
}

std::string to_string(ControlOutput c) {
  switch (c) {
    case ControlOutput::power: return "power";
    case ControlOutput::voltage: return "voltage";
    case ControlOutput::current: return "current";
  }
  return "?";
}

namespace {
TetGeometry without_elements(const TetGeometry& g, const mesh::TetMesh& mesh, const std::vector<std::uint8_t>& excluded) {
  if (excluded.empty()) return g;
  if (excluded.size() != mesh.tet_count())
    throw std::invalid_argument("HeatingSettings::excluded_elements: expected one value per element");
  TetGeometry out = g;
  std::fill(out.nodal_volume.begin(), out.nodal_volume.end(), 0.0);
  for (std::size_t e = 0; e < mesh.tet_count(); ++e) {
    if (excluded[e]) out.volume[e] = 0.0;
    for (auto n : mesh.tets[e]) out.nodal_volume[n] += 0.25 * out.volume[e];
  }
  return out;
}

PidGains with_limit(PidGains g, const HeatingSettings& s) {
  // The controller's own clamp; the voltage and current limits are applied afterwards.
  switch (s.control_output) {
    case ControlOutput::power: g.output_max = s.max_voltage * s.max_current; break;
    case ControlOutput::voltage: g.output_max = s.max_voltage; break;
    case ControlOutput::current: g.output_max = s.max_current; break;
  }
  return g;
}
}  // namespace

HeatingSimulation::HeatingSimulation(const mesh::TetMesh& mesh, const materials::Material& material,
                                     const materials::EnthalpyRelation& enthalpy, HeatingSettings settings)
    : mesh_(mesh),
      material_(material),
      s_(std::move(settings)),
      geometry_(TetGeometry::of(mesh, s_.mesh_name)),
      conduction_geometry_(without_elements(geometry_, mesh, s_.excluded_elements)),
      enthalpy_(material, enthalpy),
      losses_(mesh, s_.losses, s_.mesh_name, s_.excluded_faces),
      conduction_(mesh, conduction_geometry_, material, enthalpy_, losses_, s_.nonlinear),
      potential_(mesh, geometry_, s_.electrode_high, s_.electrode_low, s_.mesh_name),
      pid_(with_limit(s_.gains, s_)) {
  if (material_.resistivity.empty())
    throw InputError(material_.source.string() + ": the material has no resistivity column (needed for Joule heating)");
  if (!(s_.dt > 0) || !(s_.dt_min > 0) || s_.dt_min > s_.dt || !std::isfinite(s_.dt))
    throw InputError("--dt and --dt-min must be finite and satisfy 0 < dt-min <= dt");
  if (s_.fixed_voltage > 0) {
    if (!(s_.end_time > 0) || !std::isfinite(s_.end_time) || !std::isfinite(s_.fixed_voltage))
      throw InputError("--end-time must be positive and finite with --fixed-voltage");
  } else {
    programme_ = HeatingProgramme::parse(s_.programme, s_.initial_temperature);
  }
  control_probe_ = locate_probe(mesh, "control", s_.control_point, s_.probe_tolerance, "--control-point");
  // The names become series columns beside "time" and "control".
  check_probe_names(s_.probes, "--probe");
  for (const auto& [name, x] : s_.probes) probes_.push_back(locate_probe(mesh, name, x, s_.probe_tolerance, "--probe"));

  dt_nominal_ = s_.dt;
  t_.assign(mesh.node_count(), s_.initial_temperature);
  if (!s_.initial_nodal_temperature.empty()) {
    if (s_.initial_nodal_temperature.size() != mesh.node_count())
      throw std::invalid_argument("HeatingSettings::initial_nodal_temperature: expected one value per node");
    t_ = s_.initial_nodal_temperature;
  }
  if (!s_.excluded_faces.empty() && s_.excluded_faces.size() != mesh.faces.size())
    throw std::invalid_argument("HeatingSettings::excluded_faces: expected one value per boundary face");
  // Nodes inside the excluded part take part in no equation: held where they are.
  if (!s_.excluded_elements.empty()) {
    std::vector<mesh::Index> idle;
    for (std::size_t i = 0; i < mesh.node_count(); ++i)
      if (!(conduction_geometry_.nodal_volume[i] > 0.0)) idle.push_back(mesh::Index(i));
    std::vector<double> values;
    for (auto i : idle) values.push_back(t_[i]);
    conduction_.fix_temperature(idle, values);
  }
  enthalpy0_ = conduction_.enthalpy(t_);
  for (std::size_t l = 0; l < losses_.size(); ++l) {
    const auto& tag = losses_.loss(l).tag;
    auto it = std::find(loss_tags_.begin(), loss_tags_.end(), tag);
    if (it == loss_tags_.end()) {
      loss_tags_.push_back(tag);
      it = loss_tags_.end() - 1;
    }
    loss_tag_of_.push_back(static_cast<std::size_t>(it - loss_tags_.begin()));
  }
  loss_total_.assign(loss_tags_.size(), 0.0);
  last_power_density_.assign(mesh.tet_count(), 0.0);
  last_potential_.assign(mesh.node_count(), 0.0);

  probes_series_.add_column("time", "s");
  probes_series_.add_column("control", "K");
  for (const auto& p : probes_) probes_series_.add_column(p.name, "K");
  energy_series_.add_column("time", "s");
  energy_series_.add_column("joule_energy", "J");
  if (s_.coupled_heat) energy_series_.add_column("coupled_heat", "J");
  energy_series_.add_column("enthalpy_change", "J");
  for (const auto& tag : loss_tags_) energy_series_.add_column("loss_" + tag, "J");
  energy_series_.add_column("balance_error", "J");
  energy_series_.add_column("power", "W");
  energy_series_.add_column("voltage", "V");
  energy_series_.add_column("current", "A");
  control_series_.add_column("time", "s");
  control_series_.add_column("setpoint", "K");
  control_series_.add_column("control_temperature", "K");
  control_series_.add_column("error", "K");
  control_series_.add_column("dt", "s");
  control_series_.add_column("iterations", "1");

  // The initial state's row (a restore() replaces the series).
  row_.control_temperature = control_probe_.read(mesh_, t_);
  row_.setpoint = programme_ ? programme_->setpoint(0.0) : std::numeric_limits<double>::quiet_NaN();
  row_.error = row_.setpoint - row_.control_temperature;
  record(row_, StepReport{true, 0, 0.0, 0.0, 0.0, std::vector<double>(losses_.size(), 0.0), 0.0, 0.0}, 0.0);
}

double HeatingSimulation::end_time() const { return programme_ ? programme_->end_time() : s_.end_time; }

double HeatingSimulation::end_tolerance() const { return 1e-9 * std::max(1.0, end_time()); }

double HeatingSimulation::next_dt() const {
  // Land on segment boundaries and the end; avoid a sliver step just before one.
  const double boundary = programme_ ? programme_->next_boundary(time_) : end_time();
  double dt = std::min(dt_nominal_, boundary - time_);
  if (boundary - time_ - dt < 0.25 * dt && boundary - time_ > dt) dt = 0.5 * (boundary - time_);
  return dt;
}

long HeatingSimulation::factorizations() const { return conduction_.factorizations() + potential_.factorizations(); }
long HeatingSimulation::cg_iterations() const { return conduction_.cg_iterations() + potential_.cg_iterations(); }

io::Snapshot HeatingSimulation::snapshot() const {
  io::Snapshot s;
  s.step = step_;
  s.time = time_;
  s.dt = dt_;
  s.nodal["temperature"] = io::Field{"K", t_, 1};
  std::vector<double> fl(t_.size());
  for (std::size_t i = 0; i < t_.size(); ++i) fl[i] = material_.liquid_fraction(t_[i]);
  s.nodal["liquid_fraction"] = io::Field{"1", std::move(fl), 1};
  s.nodal["electric_potential"] = io::Field{"V", last_potential_, 1};
  s.element["joule_power_density"] = io::Field{"W/m^3", last_power_density_, 1};
  return s;
}

// `coupled` [J]: the part of rep.source that was the caller's extra nodal heat.
void HeatingSimulation::record(const HeatingRow& row, const StepReport& rep, double coupled) {
  std::vector<double> pr{row.time, row.control_temperature};
  for (const auto& p : probes_) pr.push_back(p.read(mesh_, t_));
  probes_series_.add_row(pr);
  // Without the extra source the Joule energy is the step's whole source, bit for bit as before.
  joule_ += s_.coupled_heat ? rep.source - coupled : rep.source;
  coupled_ += coupled;
  fixed_out_ += rep.fixed_outflow;
  for (std::size_t l = 0; l < rep.loss.size(); ++l) loss_total_[loss_tag_of_[l]] += rep.loss[l];
  const double dh = conduction_.enthalpy(t_) - enthalpy0_;
  double losses = fixed_out_;
  for (double l : loss_total_) losses += l;
  std::vector<double> er{row.time, joule_};
  if (s_.coupled_heat) er.push_back(coupled_);
  er.push_back(dh);
  er.insert(er.end(), loss_total_.begin(), loss_total_.end());
  er.push_back(s_.coupled_heat ? joule_ + coupled_ - dh - losses : joule_ - dh - losses);
  er.push_back(row.power);
  er.push_back(row.voltage);
  er.push_back(row.current);
  energy_series_.add_row(er);
  control_series_.add_row({row.time, row.setpoint, row.control_temperature, row.error, row.dt,
                           static_cast<double>(row.iterations)});
}

const HeatingRow& HeatingSimulation::advance(const std::vector<double>* extra_nodal_heat, double until) {
  if (extra_nodal_heat && (!s_.coupled_heat || extra_nodal_heat->size() != mesh_.node_count()))
    throw std::invalid_argument("HeatingSimulation::advance: an extra nodal heat needs HeatingSettings::coupled_heat and one value per node");
  double dt = next_dt();
  if (until > time_ && until - time_ < dt) dt = until - time_;

  // A step that fails for good leaves the linear solvers as it found them (below).
  const SparseCholesky::Carry conduction_before = conduction_.carry();
  const ElectricPotential::Carry potential_before = potential_.carry();

  // 1. Potential for 1 V with sigma at T^n.
  std::vector<double> sigma(mesh_.tet_count());
  for (std::size_t e = 0; e < mesh_.tet_count(); ++e)
    sigma[e] = material_.electrical_conductivity(tet_mean(mesh_, t_, e));
  const PotentialSolution pot = potential_.solve(sigma);
  const double g = pot.conductance;
  const double measured = control_probe_.read(mesh_, t_);

  StepReport rep;
  HeatingRow row;
  double coupled = 0.0;  // J over the step
  std::vector<double> t_new;
  const PidController saved = pid_;
  const double dt_nominal_before = dt_nominal_;
  const long iterations_before = newton_iterations_;
  for (;;) {
    // 2. Controller.
    double voltage = 0.0;
    row.setpoint = std::numeric_limits<double>::quiet_NaN();
    if (!programme_) {
      voltage = s_.fixed_voltage;
    } else if (programme_->power_on(time_)) {
      // The error now (setpoint and thermocouple at t_n); the row records the setpoint at
      // t_{n+1} against the thermocouple then.
      row.setpoint = programme_->setpoint(time_ + dt);
      const double u = pid_.update(programme_->setpoint(time_) - measured, measured, dt);
      switch (s_.control_output) {
        case ControlOutput::power: voltage = std::sqrt(u / g); break;
        case ControlOutput::voltage: voltage = u; break;
        case ControlOutput::current: voltage = u / g; break;
      }
    }
    voltage = std::min({voltage, s_.max_voltage, s_.max_current / g});
    row.voltage = voltage;
    row.current = voltage * g;
    row.power = voltage * voltage * g;
    std::vector<double> source(mesh_.node_count(), 0.0);
    for (std::size_t e = 0; e < mesh_.tet_count(); ++e) {
      const double q = 0.25 * voltage * voltage * pot.power_density[e] * conduction_geometry_.volume[e];
      for (auto n : mesh_.tets[e]) source[n] += q;
    }
    if (extra_nodal_heat) {
      // Summed as the conduction step sums its source, so that the Joule part is the rest.
      coupled = 0.0;
      for (std::size_t i = 0; i < source.size(); ++i) {
        source[i] += (*extra_nodal_heat)[i];
        coupled += dt * (*extra_nodal_heat)[i];
      }
    }
    // 3. Heat conduction.
    t_new = t_;
    rep = conduction_.step(t_, t_new, source, dt);
    newton_iterations_ += rep.iterations;
    if (rep.converged) break;
    if (dt * 0.5 < s_.dt_min) {
      // The state stays that of the last completed step, as an uninterrupted run with a
      // smaller dt_min saw it: a resume takes this step's cuts again from the same dt and
      // the same preconditioners.
      pid_ = saved;
      dt_nominal_ = dt_nominal_before;
      newton_iterations_ = iterations_before;
      conduction_.restore(conduction_before);
      potential_.restore(potential_before);
      throw RunError("heat conduction did not converge at t = " + std::to_string(time_) + " s even with dt = " +
                     std::to_string(dt) + " s (last update " + std::to_string(rep.last_update_K) + " K)");
    }
    dt *= 0.5;
    dt_nominal_ = dt;
    pid_ = saved;
  }
  t_.swap(t_new);
  time_ += dt;
  dt_ = dt;
  ++step_;
  for (std::size_t e = 0; e < mesh_.tet_count(); ++e)
    last_power_density_[e] = row.voltage * row.voltage * pot.power_density[e];
  for (std::size_t i = 0; i < mesh_.node_count(); ++i) last_potential_[i] = row.voltage * pot.potential[i];
  row.step = step_;
  row.time = time_;
  row.dt = dt;
  row.iterations = rep.iterations;
  row.control_temperature = control_probe_.read(mesh_, t_);
  row.error = row.setpoint - row.control_temperature;
  record(row, rep, coupled);
  dt_nominal_ = std::min(s_.dt, dt_nominal_ * 1.5);  // recover after a cut
  row_ = row;
  return row_;
}

io::SolverState HeatingSimulation::state() const {
  io::SolverState st;
  st.reals["temperature"] = t_;
  st.reals["time"] = {time_};
  st.reals["dt"] = {dt_};
  st.reals["dt_nominal"] = {dt_nominal_};
  st.reals["pid"] = {pid_.integral(), pid_.last_measurement(), pid_.primed() ? 1.0 : 0.0};
  st.reals["energy"] = {enthalpy0_, joule_, fixed_out_};
  if (s_.coupled_heat) st.reals["coupled_heat"] = {coupled_};
  st.reals["loss_totals"] = loss_total_;
  st.reals["joule_power_density"] = last_power_density_;
  st.reals["electric_potential"] = last_potential_;
  // The preconditioners (the matrices last factorised) and the potential's CG start: without
  // them a resumed run would take other CG iterates and differ in the last bits.
  const SparseCholesky::Carry heat = conduction_.carry();
  const ElectricPotential::Carry pot = potential_.carry();
  st.reals["conduction_factorised_matrix"] = heat.factorised_values;
  st.reals["potential_factorised_matrix"] = pot.factor.factorised_values;
  st.reals["potential_previous_solution"] = pot.previous;
  st.integers["step"] = {step_};
  st.integers["newton_iterations"] = {newton_iterations_};
  st.integers["factorisation_stale"] = {heat.stale ? 1 : 0, pot.factor.stale ? 1 : 0};
  st.text["loss_tags"] = [&] {
    std::string s;
    for (const auto& t : loss_tags_) s += (s.empty() ? "" : ",") + t;
    return s;
  }();
  return st;
}

namespace {
const std::vector<double>& take(const io::SolverState& st, const std::string& name, std::size_t size,
                                const std::string& what) {
  auto it = st.reals.find(name);
  if (it == st.reals.end()) throw InputError(what + ": /state/heat has no '" + name + "' (not a solidus-heat state)");
  if (size != 0 && it->second.size() != size)
    throw InputError(what + ": /state/heat/" + name + " holds " + std::to_string(it->second.size()) +
                     " values, expected " + std::to_string(size) + " (resume with the same mesh and options)");
  return it->second;
}
std::int64_t take_integer(const io::SolverState& st, const std::string& name, std::size_t index,
                          const std::string& what) {
  auto it = st.integers.find(name);
  if (it == st.integers.end() || it->second.size() <= index)
    throw InputError(what + ": /state/heat has no '" + name + "' (not a solidus-heat state)");
  return it->second[index];
}
// The rows of `old` up to time `end` (inclusive), into `series` (whose columns must match).
void keep_rows_until(const io::Series& old, double end, io::Series& series, const std::string& what) {
  if (old.names != series.names)
    throw InputError(what + ": its series columns differ from this run's (resume with the same options)");
  const auto& time = old.column("time");
  for (std::size_t c = 0; c < series.columns.size(); ++c) series.columns[c].clear();
  for (std::size_t row = 0; row < old.rows() && time[row] <= end; ++row)
    for (std::size_t c = 0; c < old.names.size(); ++c) series.columns[c].push_back(old.columns[c][row]);
}
}  // namespace

void HeatingSimulation::restore(const io::SolverState& st, const io::Series& probes, const io::Series& energy,
                                const io::Series& control, const std::string& what) {
  const std::size_t nodes = mesh_.node_count();
  std::string tags;
  for (const auto& t : loss_tags_) tags += (tags.empty() ? "" : ",") + t;
  if (auto it = st.text.find("loss_tags"); it == st.text.end() || it->second != tags)
    throw InputError(what + ": /state/heat was written with other loss tags (resume with the same options)");
  t_ = take(st, "temperature", nodes, what);
  time_ = take(st, "time", 1, what)[0];
  dt_ = take(st, "dt", 1, what)[0];
  dt_nominal_ = take(st, "dt_nominal", 1, what)[0];
  const auto& pid = take(st, "pid", 3, what);
  pid_.restore(pid[0], pid[1], pid[2] != 0.0);
  const auto& energy_totals = take(st, "energy", 3, what);
  enthalpy0_ = energy_totals[0], joule_ = energy_totals[1], fixed_out_ = energy_totals[2];
  if (s_.coupled_heat) coupled_ = take(st, "coupled_heat", 1, what)[0];
  loss_total_ = take(st, "loss_totals", loss_tags_.size(), what);
  last_power_density_ = take(st, "joule_power_density", mesh_.tet_count(), what);
  last_potential_ = take(st, "electric_potential", nodes, what);
  step_ = take_integer(st, "step", 0, what);
  if (step_ < 0 || !std::isfinite(time_) || time_ < 0.0)
    throw InputError(what + ": /state/heat: step " + std::to_string(step_) + " at t = " + std::to_string(time_) +
                     " s, expected a step and time of 0 or more");
  newton_iterations_ = long(take_integer(st, "newton_iterations", 0, what));
  // A factorisation that does not fit the mesh's matrix is a bad input, not a failed run.
  try {
    conduction_.restore({take(st, "conduction_factorised_matrix", 0, what), take_integer(st, "factorisation_stale", 0, what) != 0});
  } catch (const RunError& e) {
    throw InputError(what + ": /state/heat/reals/conduction_factorised_matrix: " + e.what());
  }
  try {
    potential_.restore({{take(st, "potential_factorised_matrix", 0, what), take_integer(st, "factorisation_stale", 1, what) != 0},
                        take(st, "potential_previous_solution", 0, what)});
  } catch (const RunError& e) {
    throw InputError(what + ": /state/heat/reals/potential_factorised_matrix: " + e.what());
  }
  keep_rows_until(probes, time_, probes_series_, what + " /series/probes");
  keep_rows_until(energy, time_, energy_series_, what + " /series/energy");
  keep_rows_until(control, time_, control_series_, what + " /series/control");
  // One row per step, and the first for the initial state.
  if (control_series_.rows() != std::size_t(step_) + 1)
    throw InputError(what + ": /state/heat is of step " + std::to_string(step_) + ", but /series/control holds " +
                     std::to_string(control_series_.rows()) + " rows up to its time, expected one per step and the first");
}

double HeatingSimulation::max_tracking_error(double settle) const {
  if (!programme_) return std::numeric_limits<double>::quiet_NaN();
  const auto& time = control_series_.column("time");
  const auto& err = control_series_.column("error");
  double worst = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (!std::isfinite(err[i]) || time[i] <= 0.0) continue;
    // The row at time t closes the step (t - dt, t]: it belongs to the segment active just before t.
    const auto& seg = programme_->segments()[programme_->segment_at(time[i] - 1e-9)];
    if (time[i] - seg.start < settle) continue;
    if (!(std::abs(err[i]) <= worst)) worst = std::abs(err[i]);
  }
  return worst;
}

}  // namespace solidus::fem
