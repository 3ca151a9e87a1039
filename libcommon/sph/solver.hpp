#pragma once
/// @brief Weakly compressible SPH flow solver: one class that owns the particle state, the
/// cell grid and the scratch arrays, and advances the state one adaptive time step at a time
/// (setup in the constructor, advance(), and the state for output: no files or options here).
/// Physics: flow_rates.hpp; integration and time step: time_stepping.hpp; walls:
/// boundaries.hpp; self-diagnosis: blowup_guard.hpp. No allocation in the step loop once
/// the first step has sized the scratch arrays.
///
/// The integrator steps a list of first-order fields, dq/dt = rate (velocity, density; the
/// specific enthalpy when heat is on), each over its particles, and the positions from the
/// velocities: a new integrated field is one entry in that list, not a fourth copy of each branch.
#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "materials/material.hpp"
#include "parallel/communicator.hpp"
#include "sph/blowup_guard.hpp"
#include "sph/boundaries.hpp"
#include "sph/domain_decomposition.hpp"
#include "sph/eos.hpp"
#include "sph/flow_rates.hpp"
#include "sph/neighbour_search.hpp"
#include "sph/particles.hpp"
#include "sph/phase_change.hpp"
#include "sph/time_stepping.hpp"

namespace solidus::sph {

/// What the walls (boundary and fe_coupled particles) do in the heat exchange.
enum class WallThermal {
  conducting,  // they exchange heat with their own material and their temperature evolves
  insulated,   // k = 0: nothing crosses them
  fixed,       // they conduct but keep their temperature (a thermostat)
};
WallThermal wall_thermal_from_string(const std::string& s);  // conducting | insulated | fixed

/// What becomes of a fluid particle that leaves the domain box: the run stops (a blow-up, the
/// default: in a closed scene nothing should leave), or the particle leaves the scene, its mass
/// and enthalpy counted (SolverHistory::outflow_*), as steel running off a substrate's edge
/// falls away (DualSPHysics likewise excludes the particles that leave its domain). Walls that
/// leave it always stop the run.
enum class Outflow { stop, remove };
Outflow outflow_from_string(const std::string& s);  // stop | remove

/// A material's tables and its H(T) relation (seed or tabulated).
struct ThermalMaterial {
  std::shared_ptr<const materials::Material> table;
  std::shared_ptr<const materials::EnthalpyRelation> enthalpy;
};

/// Heat conduction by the enthalpy method (seed Eqs. 7-8): the specific enthalpy H is
/// integrated, T = T(H) after every (half) step, k(T) and dH/dT from the particle's material.
/// Off (nothing computed, nothing paid) without a fluid material.
struct HeatSettings {
  ThermalMaterial fluid, wall;  // wall: the fluid's unless another is given
  WallThermal walls = WallThermal::conducting;
  double dt_factor = 0.1;  // C of the thermal limit dt <= C rho c h^2/k (time_stepping.hpp)
  // Multiplies every conductivity in Eq. 8 (and the thermal limit): 1 / lattice_conduction_moment
  // of the particles' lattice makes the discrete operator exact for a quadratic temperature on
  // it, where Eq. 8 alone conducts 3.7 % too little at h = 1.3 dp in 2D (1 = Eq. 8 as it is).
  double conduction_factor = 1.0;
  // Multi-rate conduction: between two particles at rest (walls, rigid solids) no flow term acts,
  // only heat, whose own limit is orders of magnitude longer than the acoustic step. > 0: while
  // the flow is solved, those pairs are left out of each step and stepped apart, by forward
  // Euler over the time since, once this long has passed (or their thermal limit, if shorter), at
  // every `until` of advance() (a snapshot, the end) and before heat-only stepping; pairs with a
  // mover stay in every step. In the seed's free fall they are 93 % of the pairs once the steel
  // has run off. 0: every pair in every step.
  double wall_conduction_interval = 0.0;  // s
  bool on() const { return fluid.enthalpy != nullptr; }
};

/// Heat-only stepping of a flow at rest (model no more than the scene needs): after `steps` full
/// steps in which no fluid particle is faster than `speed`, the fluid is set at rest and only heat
/// is solved, at the thermal time step; full physics returns as soon as something could drive a
/// flow: a particle's reference density (shrinkage, thermal expansion) moving by more than
/// `density_change` from its value at rest. Nothing else can: gravity is balanced at rest and
/// walls with prescribed motion keep the solver out of it. Off at speed 0.
struct RestSettings {
  double speed = 0.0;             // m/s
  int steps = 50;                 // 1
  double density_change = 1e-4;   // 1, relative
  bool on() const { return speed > 0.0; }
};

/// Where a run stands between steps (the resume state holds it, so that a resumed run continues
/// exactly): step and time, the walls' heat so far, and the heat-only regime.
struct SolverHistory {
  std::int64_t step = 0;
  double time = 0.0;               // s
  double wall_heat = 0.0;          // J (per metre in 2D)
  double source_heat = 0.0;        // J (per metre in 2D): what set_heat_source() put in (< 0: taken out)
  bool heat_only = false;          // RestSettings: stepping heat alone at present
  std::int64_t calm_steps = 0;     // consecutive full steps under the rest speed
  // Outflow::remove: what has left the domain so far.
  std::int64_t outflow_particles = 0;
  double outflow_mass = 0.0;       // kg (per metre in 2D)
  double outflow_enthalpy = 0.0;   // J (per metre in 2D), sum m H (heat on; else 0)
  // HeatSettings::wall_conduction_interval: the time whose conduction between particles at rest
  // is still to be stepped.
  double wall_conduction_lag = 0.0;  // s
};

/// Eq. 8's operator on the simple lattice of spacing dp in `dim` dimensions, applied to
/// T = |x|^2 / 2 about a lattice point, over k dim (the exact value): 1 when the lattice sum
/// equals the integral. -(1/dim) sum_j V F_ij r^4 / (r^2 + eta^2), V = dp^dim, F = W'/r of `kernel`
/// at h. 0.963 for the Wendland kernel at h = 1.3 dp in 2D, 0.985 at 1.5 dp.
double lattice_conduction_moment(int dim, KernelType kernel, double h, double dp);

struct SolverSettings {
  FlowTermsConfig terms;                   // dimension, kernel, h, viscosity, density diffusion
  // c0 and gamma = 7. Its rho_ref is the scene's, from which setup gives each particle its
  // own (ParticleArrays::rho_ref): the solver reads only the particles'.
  TaitEos eos;
  std::array<double, 3> gravity{0, 0, -9.80665};  // m/s^2
  Integrator integrator = Integrator::verlet;
  int verlet_correction_every = 40;        // steps
  double cfl = 0.2;
  int reorder_every = 20;                  // steps between space-filling-curve reorders
  GuardSettings guard;                     // domain box, density band, dt floor
  Outflow outflow = Outflow::stop;         // a fluid particle leaving the domain box
  std::vector<PrescribedMotion> motions;   // indexed by ParticleArrays::motion
  HeatSettings heat;
  // Solidification of the fluid (heat and flow on): viscosity, rigid solids, shrinkage and
  // cavitation from each particle's phase (phase_change.hpp).
  PhaseChangeSettings phase;
  // false: positions, velocities and densities stay as they are and only heat is solved (a
  // scene with nothing to flow; dt is then the thermal limit alone).
  bool flow = true;
  RestSettings rest;
  // The processes that share the particles (domain_decomposition.hpp); one by default. With more,
  // each holds the particles of its box, and every member below that reads the whole state
  // (summaries, probes, particles_in_id_blocks, check) is collective.
  parallel::Communicator comm;
};

/// What one step did (for the run series and the progress line).
struct StepReport {
  double dt = 0.0;
  DtCriterion binding = DtCriterion::acoustic_viscous;
  std::int64_t pairs = 0;        // neighbour pairs gathered, summed over the step's force evaluations
  int force_evaluations = 0;
  bool heat_only = false;        // the step solved heat alone (RestSettings)
};

/// Whole-state summaries (parallel::ReproducibleSums: the same for any order, thread or process count).
struct StateSummary {
  double kinetic_energy = 0.0;  // J (fluid), per metre of depth in 2D
  double max_speed = 0.0;       // m/s (fluid)
  double min_density = 0.0, max_density = 0.0;  // kg/m^3 (all particles)
};

/// The heat summaries (heat on; all particles unless said otherwise; reproducible sums).
struct HeatSummary {
  double min_temperature = 0.0, max_temperature = 0.0;  // K
  double total_enthalpy = 0.0;   // J, sum m H (per metre of depth in 2D)
  double liquid_fraction = 0.0;  // 1, mass-weighted over the fluid particles
  double solid_fraction = 0.0;   // 1, mass-weighted over the fluid particles
  double mushy_volume = 0.0;     // m^3 (m^2 in 2D), sum m/rho over T_s < T < T_l of each one's material
  double void_volume = 0.0;      // m^3 (m^2 in 2D), sum of void_fraction m/rho (fluid)
  double wall_heat = 0.0;        // J (per metre in 2D): heat the walls took from the start (stepped rates)
};

class FlowSolver {
 public:
  FlowSolver(SolverSettings settings, ParticleArrays particles, SolverHistory history = {});

  /// Advances one step. Returns the blow-up if the guard fired (the state is then not to be
  /// trusted; the caller keeps its last snapshot). A heat-only step (RestSettings), up to a
  /// thousand acoustic ones long, ends at `until` (the next snapshot or the end) if it would
  /// pass it; full steps are never shortened, unless `land` (the coupled solver's sub-steps, which
  /// must end on its own step).
  std::optional<BlowUp> advance(StepReport& report, double until = std::numeric_limits<double>::infinity(),
                                bool land = false);

  /// A coupled solver's hooks, between steps (heat on; particles named by id, a vector indexed by
  /// id): the temperature of each wall particle whose value is not NaN (its enthalpy follows from
  /// its material; with WallThermal::fixed it keeps it); a heat source per fluid particle [W,
  /// < 0 a loss], held until changed; and the heat each wall took since the last take [J].
  void set_wall_temperatures(const std::vector<double>& by_id);
  void set_heat_source(std::vector<double> by_id);
  std::vector<double> take_wall_heat_by_id();

  /// This process's particles (all of them on one process), in memory order.
  const ParticleArrays& particles() const { return p_; }
  /// This process's block of the particles in id order (BoxDecomposition::in_id_blocks; all of
  /// them on one process) and its first row among all of them (ids have gaps where particles
  /// left the domain); collective.
  struct IdBlock {
    ParticleArrays particles;
    std::int64_t first_row = 0, total = 0;
  };
  IdBlock particles_in_id_blocks() const;
  std::size_t particle_count() const { return total_; }  // over every process
  /// The decomposition over processes (null on one).
  const BoxDecomposition* decomposition() const { return boxes_ ? &*boxes_ : nullptr; }
  std::int64_t step() const { return h_.step; }
  double time() const { return h_.time; }
  const SolverHistory& history() const { return h_; }
  const SolverSettings& settings() const { return s_; }
  StateSummary summary() const;
  HeatSummary heat_summary() const;  // heat on only
  /// A virtual thermocouple at `x`: the Shepard interpolation sum V_j T_j W / sum V_j W (V = m/rho)
  /// over every particle within the kernel's support, with the run's kernel; NaN where none is.
  double probe_temperature(const std::array<double, 3>& x) const;
  /// Checks the state as it is (the initial state, before the first step).
  std::optional<BlowUp> check() const;
  /// A blow-up found on some process, on every process (the first process's that found one).
  std::optional<BlowUp> agree(std::optional<BlowUp> local) const;

 private:
  // With several processes: this process's particles, then the halo (attach_halo), the scratch
  // arrays sized to them; drop_halo() leaves this process's particles alone again.
  void attach_halo();
  void drop_halo();
  void size_scratch();
  // Builds the cell list, gathers the float view, runs the pair loop and scatters the rates
  // (plus gravity) to ax_, ay_, az_, drho_ in memory order. Returns the pairs gathered.
  std::int64_t evaluate_rates();
  // The float view of the particles in cell order (positions, velocities, density, pressure...).
  void fill_view();
  // HeatSettings::wall_conduction_interval: this step leaves the pairs between particles at rest
  // out; conduct_at_rest() steps them over the lag (collective) and returns the pairs gathered.
  bool conducts_at_rest_apart() const;
  std::int64_t conduct_at_rest();
  // Flags the boundary particles that have a fluid or moving particle within reach.
  void mark_gathering_particles();
  DtCriteria criteria(std::size_t* binding_particle) const;
  // Heat: the particle's material; fills the view's temperature (less the evaluation's minimum)
  // and conductivity columns; the thermal limit; T = T(H) where H is integrated.
  const ThermalMaterial& material_of(std::size_t i) const;
  bool conducts(std::size_t i) const;
  // A fluid particle that is not rigid: it solves momentum and its position moves.
  bool moves(std::size_t i) const { return p_.kind[i] == Kind::fluid && !p_.rigid[i]; }
  // Solid fraction, viscosity, reference density, rigidity and void fraction from T and rho.
  void update_phase();
  // Adds dt * sum over walls of m dH/dt (the heat the walls take in this step) to wall_heat_,
  // and the coupled solver's sources to source_heat (with_sources).
  void count_wall_heat(double dt, bool with_sources = true);
  // dh_ += the coupled solver's heat source / mass (fluid particles).
  void add_heat_sources();
  // The flow is solved in this step: on, and not in a heat-only stretch.
  bool flowing() const { return s_.flow && !h_.heat_only; }
  // RestSettings: enters or leaves the heat-only regime after a step.
  void update_regime();
  // Outflow::remove: takes the fluid particles outside the domain box out of this process's.
  void remove_outflow();
  void fill_heat_view();
  // The thermal limit over the particles that conduct (the first attaining it at `at`); at_rest:
  // over those that are not moving fluid.
  double thermal_limit(std::size_t* at, double* at_rest = nullptr) const;
  void update_temperatures();

  // A field dq/dt = rate that the integrator steps: value and previous (Verlet's n-1) are the
  // particles', rate and start (the symplectic scheme's q^n) the solver's scratch. A field
  // without `previous` takes Verlet's first-order step q^n + dt rate^n every step: the
  // leapfrog q^{n-1} + 2 dt rate^n is unstable for a diffusion equation (enthalpy).
  struct IntegratedField {
    std::vector<double> ParticleArrays::*value;
    std::vector<double> ParticleArrays::*previous;  // null: first order in Verlet
    std::vector<double> FlowSolver::*rate;
    std::vector<double> FlowSolver::*start;
    // Which particles step it: all; the fluid (enthalpy with walls that keep theirs); the
    // particles that move (momentum: neither walls nor rigid solids solve it).
    enum class Over { all, fluid, moving } over;
    bool steps(const ParticleArrays& p, std::size_t i) const {
      return over == Over::all || (over == Over::fluid ? p.kind[i] == Kind::fluid : p.kind[i] == Kind::fluid && !p.rigid[i]);
    }
    // Density: the symplectic corrector q^n (2 - eps)/(2 + eps), eps = -(rate/q)^{n+1/2} dt,
    // which conserves mass exactly for a linear rate; others: q^n + dt rate^{n+1/2}.
    bool corrected_as_density;
  };
  // The fields this solver integrates (fixed at construction), positions aside: they follow
  // the velocity fields.
  std::vector<IntegratedField> fields_;
  void verlet_step(double dt);
  void symplectic_step(double dt, StepReport& report);
  // The walls' prescribed motion at time t and their density floor; the temperatures.
  void update_derived_state(double t);

  SolverSettings s_;
  ParticleArrays p_;
  SolverHistory h_;
  CellGrid grid_;
  CellList cells_;
  PairView view_;
  FlowRates rates_;
  HeatRates heat_rates_;
  Movers movers_;  // the rows wall particles at rest gather from (flow_rates.hpp)
  std::vector<std::uint8_t> cell_active_, cell_near_;  // mark_gathering_particles()
  std::vector<double> ax_, ay_, az_, drho_, visc_max_, dh_;
  std::vector<double> x0_, y0_, z0_, vx0_, vy0_, vz0_, rho0_, h0_;  // symplectic: state at n
  std::vector<double> wall_heat_by_id_, source_by_id_;  // the coupled solver's (by particle id)
  std::optional<BoxDecomposition> boxes_;  // several processes
  std::size_t owned_ = 0;                   // p_'s first owned_ particles are this process's; the halo follows
  std::size_t total_ = 0;                   // particles over every process
  std::int64_t id_end_ = 0;                 // every id is below it (particles_in_id_blocks)
  std::vector<std::int64_t> work_;          // pairs each owned particle gathered (rebalancing)
  mutable bool binding_here_ = true;        // criteria(): this process holds the binding particle
  mutable double rest_limit_ = 0.0;         // criteria(): the thermal limit of the particles at rest (every process's)
  parallel::ReproducibleSums wall_sums_{2};  // count_wall_heat(), every step
};

}  // namespace solidus::sph
