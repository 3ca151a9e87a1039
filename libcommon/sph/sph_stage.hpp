#pragma once
/// @brief The SPH stage as a library function (solidus-sph's main() only parses options): builds
/// a scene from the options (or reads a seed checkpoint's particles), runs the flow solver to
/// the end time, and writes a Stage::sph checkpoint with particle snapshots, the "run" series
/// and the resume state /state/sph. A blow-up stops the run: the output keeps every snapshot
/// written so far, its status says why, and a RunError names criterion, particle and step.
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cli/tool.hpp"
#include "io/checkpoint.hpp"
#include "sph/scene.hpp"
#include "sph/solver.hpp"

namespace solidus::sph {

struct SphOptions {
  // Input / output.
  std::filesystem::path input;   // Stage::seed checkpoint (optional; else the scene options)
  std::filesystem::path output;  // Stage::sph checkpoint
  std::filesystem::path resume;  // continue from this output's last snapshot
  std::string species;           // default: "fluid" for scenes, "steel" for a seed input
  // Scene.
  int dimension = 3;
  double dp = 0.01;       // m
  double h_factor = 1.3;  // h = h_factor dp
  std::vector<std::string> fluid_blocks, boundary_tanks, boundary_plates, plate_motions;
  int wall_layers = 0;
  std::string velocity = "0 0 0";  // m/s
  double drop_height = 0.0;        // m
  double temperature_C = 20.0;     // degC, the scene particles' temperature
  std::vector<double> block_temperatures_C;  // degC, one per --fluid-block (empty: temperature_C)
  std::optional<double> wall_temperature_C;  // degC, tanks and plates (default: temperature_C)
  bool hydrostatic = true;
  std::string domain;              // "x0 y0 [z0] x1 y1 [z1]", m; empty: particles' box + margin
  double domain_margin = 0.25;     // of the largest extent, plus 4 h
  std::string outflow = "stop";    // a fluid particle leaving the domain: stop | remove
  // Physics.
  double rho_ref = 0.0;        // kg/m^3; 0: 1000 for a scene, the fluid particles' mean density for a seed input
  double sound_speed = 30.0;   // m/s
  std::string gravity;         // m/s^2; empty: -9.80665 along y (2D) or z (3D)
  std::string kernel = "wendland";
  double alpha = 0.1, beta = 0.0;
  double wall_viscosity_factor = 1.0;  // artificial viscosity between fluid and boundary particles, times alpha's
  double viscosity = 0.0;      // m^2/s, Morris laminar viscosity (0: off)
  std::string density_diffusion = "none";
  double delta = 0.1;
  std::string integrator = "auto";  // verlet, or symplectic with solidification
  int verlet_correction_every = 40;
  double cfl = 0.2;
  int reorder_every = 20;
  int cells_per_support = 1;
  std::string pair_loop = "auto";
  double max_density_deviation = 0.3;
  double dt_floor = 1e-9;  // s
  // Heat (off without a material): the enthalpy method, seed Eqs. 7-10.
  std::filesystem::path material, wall_material;
  std::string enthalpy_model = "tabulated";
  std::string wall_thermal = "conducting";
  double thermal_dt_factor = 0.1;
  double wall_conduction_interval = 0.0;  // s (HeatSettings; 0: every pair in every step)
  bool conduction_correction = true;  // 1 / lattice_conduction_moment on every conductivity
  std::vector<std::string> probes;  // "NAME:x,y,z" [m], virtual thermocouples (with --material)
  bool flow = true;  // false: heat alone, the particles held where they are
  // Solidification (heat and flow on): phase_change.hpp.
  bool solidification = true;
  double liquid_viscosity = 0.0;      // m^2/s (0: the material's mu / rho)
  double solid_viscosity = 0.0;       // m^2/s (0: h c0 / (8 CFL))
  double rigid_solid_fraction = 1.0;  // 1
  bool shrinkage = true;
  double cavitation_pressure = -101325.0;  // Pa, gauge
  // Heat-only stepping at rest (RestSettings; off at speed 0).
  double rest_speed = 0.0;            // m/s
  int rest_steps = 50;
  double rest_density_change = 1e-4;  // 1
  // The FE solid around a seed input's particle region (the hybrid stage, hybrid/hybrid_stage.hpp).
  std::string fe_solid = "auto";  // auto: on for a seed input with a mesh, with --material; on; off
  double fe_dt = 0.01;            // s
  std::string fe_radiation_tags = "lateral";
  double fe_emissivity = 0.85;
  double fe_ambient_C = 20.0;
  std::string fe_contact_tags = "grip_low grip_high";
  double fe_contact_h = 5000.0;   // W/(m^2 K)
  double fe_grip_C = 20.0;
  // Run control.
  double end_time = 1.0;              // s
  std::int64_t max_steps = 0;         // stop at this absolute step number (0: no limit)
  double snapshot_interval = 0.05;    // s (0: off)
  std::int64_t snapshot_every = 0;    // steps (0: off)
  std::int64_t series_every = 10;     // steps between rows of the "run" series
  int threads = 0;                    // OpenMP threads (0: OpenMP's default)
  std::filesystem::path timing;       // CSV of this run's wall-clock figures (empty: none)
};

/// Declares every option on a CLI11 app (the tool, and tests that parse case files).
void add_sph_options(CLI::App& app, SphOptions& options);

struct SphRunSummary {
  std::int64_t steps = 0;            // steps taken by this run
  std::int64_t final_step = 0;
  double final_time = 0.0;           // s
  std::size_t particles = 0, fluid = 0;
  std::int64_t pairs = 0;            // neighbour pairs gathered, all force evaluations
  std::int64_t force_evaluations = 0;
  double wall_seconds = 0.0;         // time stepping only (the snapshots on the way included)
  std::int64_t snapshots = 0;        // written by this run, the first and the last included
  double snapshot_seconds = 0.0;     // wall time writing them (on process 0: every process's part)
  double mean_neighbours() const {
    return force_evaluations ? double(pairs) / (double(force_evaluations) * double(particles)) : 0.0;
  }
  double particle_steps_per_second() const {
    return wall_seconds > 0 ? double(steps) * double(particles) / wall_seconds : 0.0;
  }
  double pairs_per_second() const { return wall_seconds > 0 ? double(pairs) / wall_seconds : 0.0; }
  int binding_counts[dt_criterion_count] = {};  // steps bound by each DtCriterion
};

/// The solver settings and initial particles the options describe (no file written).
struct SphSetup {
  SolverSettings settings;
  ParticleArrays particles;
  std::string species;
};
SphSetup setup_from(const SphOptions& options);

SphRunSummary run_sph(const SphOptions& options, const cli::ToolContext& context);

/// Checks --output and --timing before a run (InputError): a clash found at the end would cost
/// the run, or (the timing CSV written over the checkpoint) the run and its input.
void check_output_paths(const SphOptions& options);

/// The "run" series: its columns (heat, phase and outflow on add theirs), and a row of it for the
/// solver's present state after step report `r` (`pairs` gathered; probes at the points given).
void add_run_columns(io::Series& series, const SolverSettings& settings);
std::vector<double> run_row(const FlowSolver& solver, const StepReport& r, std::int64_t pairs,
                            const std::vector<std::array<double, 3>>& probes);

/// The resume state /state/sph of a solver (particles in id order, its history, the pair
/// loop's build), and the history back from one (InputError naming `file` if it does not fit).
io::SolverState flow_solver_state(const FlowSolver& solver);  // of a solver on one process
/// The same without the particles (their arrays come from save_state, one block per process).
io::SolverState solver_history_state(const FlowSolver& solver);
SolverHistory history_from_state(const io::SolverState& state, const std::filesystem::path& file);

}  // namespace solidus::sph
