#pragma once
// The resistance-heating simulation in memory: electric potential -> Joule source -> enthalpy
// heat conduction, one implicit step at a time, with the PID controller driving the control
// thermocouple along the programme, virtual thermocouples and the energy balance. Shaped like
// deal.II's step-26: set up once, advance() one step at a time, read the state and series;
// no files, options or snapshot schedule inside. The solidus-heat stage (heating_stage.hpp)
// loops over it with files; the coupled solver calls advance() with its extra nodal heat;
// tests drive it directly.
//
// Each step n -> n+1 (operator split, sources lagged by one step):
//   1. sigma_e = 1/resistivity(T^n at the element mean), solve the potential for 1 V;
//   2. the controller sets the power for the step from the error between the setpoint and
//      the thermocouple at t_n (power, voltage or current as its output); the voltage and
//      current limits saturate it;
//   3. one enthalpy heat-conduction step with that Joule source (and the caller's extra nodal
//      heat); a step whose nonlinear iteration does not converge is retried with half the
//      time step (controller restored).
#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "fem/boundary_losses.hpp"
#include "fem/electric_potential.hpp"
#include "fem/heat_conduction.hpp"
#include "fem/heating_programme.hpp"
#include "fem/pid_controller.hpp"
#include "fem/probes.hpp"
#include "fem/tet_geometry.hpp"
#include "fem/volumetric_enthalpy.hpp"
#include "io/checkpoint.hpp"
#include "materials/material.hpp"
#include "mesh/tet_mesh.hpp"

namespace solidus::fem {

enum class ControlOutput { power, voltage, current };
ControlOutput control_output_from_string(const std::string& s);  // InputError
std::string to_string(ControlOutput c);

struct HeatingSettings {
  double initial_temperature = 293.15;  // K, uniform
  std::string programme;                // see heating_programme.hpp; empty with fixed_voltage
  double fixed_voltage = 0.0;           // V; > 0: open loop at this voltage, no controller
  double end_time = 0.0;                // s; used with fixed_voltage (else the programme's end)
  double dt = 0.2;                      // s, nominal step
  double dt_min = 1e-3;                 // s, smallest step before giving up
  NonlinearSettings nonlinear;
  std::vector<SurfaceLoss> losses;
  std::string electrode_high = "grip_high", electrode_low = "grip_low";
  ControlOutput control_output = ControlOutput::power;
  PidGains gains{80.0, 100.0, 0.0, 0.0};  // output_max is derived from the limits below
  double max_voltage = 10.0;             // V
  double max_current = 20000.0;          // A
  Eigen::Vector3d control_point{0.005, 0.0, 0.0625};  // m
  std::vector<std::pair<std::string, Eigen::Vector3d>> probes;
  // advance() takes an extra nodal heat source (the FE-SPH coupling): the energy series then has
  // a coupled_heat column [J], counted in balance_error, and the state its total.
  bool coupled_heat = false;
  // The FE-SPH coupling: elements (1 = the particles' own: neither conduction, heat capacity
  // nor surface losses there; the potential is solved on the whole mesh) and boundary faces
  // (1 = on such an element: their losses are the particles' too). Empty: none. Nodes that
  // touch no other element are held at their temperature (they belong to no FE equation).
  std::vector<std::uint8_t> excluded_elements, excluded_faces;
  // One temperature per node [K] to start from instead of initial_temperature (empty: uniform).
  std::vector<double> initial_nodal_temperature;
  double probe_tolerance = 2e-4;    // m: how far outside the faceted mesh a probe may lie
  std::string mesh_name = "the mesh";  // names the mesh (its file) in messages
};

// What a step reports to the caller (progress, series rows).
struct HeatingRow {
  std::int64_t step = 0;
  double time = 0.0, dt = 0.0;
  double setpoint = 0.0, control_temperature = 0.0, error = 0.0;
  double power = 0.0, voltage = 0.0, current = 0.0;
  int iterations = 0;
};

class HeatingSimulation {
 public:
  HeatingSimulation(const mesh::TetMesh& mesh, const materials::Material& material,
                    const materials::EnthalpyRelation& enthalpy, HeatingSettings settings);

  // Takes one completed step: the controller, the lagged Joule source and the dt halving on a
  // step that does not converge are inside. `extra_nodal_heat` [W per node, constant over the
  // step] is added to the heat equation's right-hand side; null: none (only with
  // HeatingSettings::coupled_heat may it be given, std::invalid_argument otherwise). A step that
  // does not converge even at dt_min throws RunError and leaves the simulation exactly at the
  // last completed step (state() then resumes from it). Returns the step's row.
  // `until` [s]: the step ends there if it would pass it (the coupled solver's sub-steps).
  const HeatingRow& advance(const std::vector<double>* extra_nodal_heat = nullptr,
                            double until = std::numeric_limits<double>::infinity());
  // Whether the end (the programme's, or end_time open loop) is reached.
  bool finished() const { return time_ >= end_time() - end_tolerance(); }
  double end_time() const;
  // How close below the end, or below a segment boundary, counts as there [s].
  double end_tolerance() const;
  // The step the next advance() tries first, before any halving, and the nominal step it
  // comes from: less than that when the next step lands on a segment boundary or the end.
  double next_dt() const;
  double nominal_dt() const { return dt_nominal_; }
  bool open_loop() const { return !programme_; }
  // The current state as a snapshot: nodal temperature, liquid fraction and potential, element
  // Joule power density, at step_count(), time(), with the last step's dt.
  io::Snapshot snapshot() const;

  const std::vector<double>& temperature() const { return t_; }
  double time() const { return time_; }
  std::int64_t step_count() const { return step_; }
  const io::Series& probe_series() const { return probes_series_; }
  const io::Series& energy_series() const { return energy_series_; }
  const io::Series& control_series() const { return control_series_; }
  const std::vector<Probe>& probes() const { return probes_; }
  const Probe& control_probe() const { return control_probe_; }
  // Everything the simulation carries from one step to the next, for a bit-exact resume:
  // fields, clocks, controller, energy accumulators and the linear solvers' preconditioners.
  // (The stage adds its snapshot schedule; restore() ignores keys it does not know.)
  io::SolverState state() const;
  // Continues from a state() of a run with the same mesh and settings, and from that run's
  // series (rows after the state's time are dropped). InputError, naming `what`, if the state
  // does not fit.
  void restore(const io::SolverState& state, const io::Series& probes, const io::Series& energy,
               const io::Series& control, const std::string& what);
  long factorizations() const;
  long cg_iterations() const;
  long newton_iterations() const { return newton_iterations_; }
  // Largest |error| of the control thermocouple after the first `settle` seconds of each
  // powered segment (K); NaN if there was no controlled segment.
  double max_tracking_error(double settle) const;

 private:
  void record(const HeatingRow& row, const StepReport& rep, double coupled);

  const mesh::TetMesh& mesh_;
  const materials::Material& material_;
  HeatingSettings s_;
  TetGeometry geometry_;
  TetGeometry conduction_geometry_;  // geometry_ with the excluded elements' volumes 0
  VolumetricEnthalpy enthalpy_;
  BoundaryLosses losses_;
  HeatConduction conduction_;
  ElectricPotential potential_;
  std::optional<HeatingProgramme> programme_;
  PidController pid_;
  std::vector<Probe> probes_;
  Probe control_probe_;

  std::vector<double> t_;
  double time_ = 0.0, dt_ = 0.0;
  double dt_nominal_ = 0.0;     // s: the step to try next (halved by a cut, recovers by 1.5x)
  std::int64_t step_ = 0;
  long newton_iterations_ = 0;
  double enthalpy0_ = 0.0, joule_ = 0.0, fixed_out_ = 0.0;
  double coupled_ = 0.0;  // J: the extra nodal heat so far (coupled_heat)
  HeatingRow row_;        // the last step's (or the initial state's)
  std::vector<double> loss_total_;
  std::vector<std::string> loss_tags_;          // distinct tags, in order of first loss
  std::vector<std::size_t> loss_tag_of_;        // per loss entry: index into loss_tags_
  std::vector<double> last_power_density_;      // W/m^3 per tet, of the last step
  std::vector<double> last_potential_;          // V, nodal
  io::Series probes_series_, energy_series_, control_series_;
};

}  // namespace solidus::fem
