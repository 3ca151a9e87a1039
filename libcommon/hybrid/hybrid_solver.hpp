#pragma once
/// @brief The hybrid FE + SPH solver: the FE solid (HeatingSimulation, its own implicit step, its
/// boundary losses, the current off) around the particle region (FlowSolver), advanced together
/// one FE step at a time (setup in the constructor, advance(), the state for output; no files
/// or options here). Each FE step t -> t + dt (explicit, staggered coupling):
///   1. the ghost particles take the FE temperature at t (shape functions; particle_region.hpp),
///      and the particles' boundary losses at t give each fluid particle its heat sink;
///   2. SPH sub-steps to exactly t + dt (its own adaptive steps, the last one shortened),
///      the ghosts holding their temperature, each counting the heat the fluid gave it;
///   3. that heat, over dt, returns to the ghosts' element nodes as nodal loads in the same
///      shape-function weights, and the FE takes its step to t + dt with them.
/// The exchange conserves energy by construction: what the fluid loses to a ghost (summed pair by
/// pair in the SPH step) is what the FE nodes gain; balance() sums both sides and the losses.
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "fem/heating_simulation.hpp"
#include "hybrid/particle_region.hpp"
#include "io/checkpoint.hpp"
#include "sph/solver.hpp"

namespace solidus::hybrid {

/// The energy account of a hybrid run from its start [J].
struct EnergyBalance {
  double fe_enthalpy_change = 0.0;        // sum M_i e(T_i) of the FE part, less its start
  double particle_enthalpy_change = 0.0;  // sum m H of the fluid particles, less its start
  double fe_losses = 0.0;                 // through the FE part's boundary faces (and held nodes)
  double particle_losses = 0.0;           // through the particle elements' boundary faces
  double interface_heat = 0.0;            // from the fluid to the FE, as the FE received it
  double interface_heat_sph = 0.0;        // the same, as the SPH side counted it (ghost walls)
  // Change of the total less what the boundaries took: 0 but for round-off.
  double error() const { return fe_enthalpy_change + particle_enthalpy_change + fe_losses + particle_losses; }
};

struct HybridReport {
  int sph_steps = 0;
  std::int64_t pairs = 0;
  int force_evaluations = 0;
  sph::StepReport last;  // the last SPH sub-step's
  fem::HeatingRow fe;    // the FE step's
};

class HybridSolver {
 public:
  /// `fe` describes the FE part (its excluded elements and faces, losses and initial nodal
  /// temperatures set; coupled_heat on; the current off); `region` the split; `sph` and
  /// `particles` the particle part as FlowSolver takes them (walls = the ghosts, held: WallThermal::fixed).
  HybridSolver(const mesh::TetMesh& mesh, const materials::Material& material,
               const materials::EnthalpyRelation& enthalpy, fem::HeatingSettings fe, ParticleRegion region,
               std::vector<fem::SurfaceLoss> losses, sph::SolverSettings sph, sph::ParticleArrays particles,
               sph::SolverHistory history = {});

  /// One FE step with its SPH sub-steps (at most `until`). A blow-up of the particles is returned
  /// (the state is then not to be trusted); an FE step that does not converge throws RunError.
  std::optional<sph::BlowUp> advance(HybridReport& report, double until);

  double time() const { return fe_.time(); }
  const fem::HeatingSimulation& fe() const { return fe_; }
  const sph::FlowSolver& sph() const { return *sph_; }
  const ParticleRegion& region() const { return region_; }
  EnergyBalance balance() const;
  /// The FE nodal fields (the nodes inside the particle region with the particles' temperature,
  /// a Shepard sum there) and the particles as `species`, at the present time and step.
  io::Snapshot snapshot(const std::string& species) const;
  /// Resume: the FE's state and series (HeatingSimulation::restore) and the particles' start
  /// enthalpy (the balance's reference). A resumed run equals an uninterrupted one when the first
  /// part ended on the FE step grid (its end a multiple of the FE step): the FE shortens the steps
  /// that land on an end.
  io::SolverState state() const;
  void restore(const io::SolverState& fe_state, const io::SolverState& hybrid_state, const io::Series& probes,
               const io::Series& energy, const io::Series& control, const std::string& what);

 private:
  void set_particle_losses();
  double fluid_enthalpy() const;

  const mesh::TetMesh& mesh_;
  const materials::Material& material_;
  ParticleRegion region_;
  std::vector<fem::SurfaceLoss> losses_;
  fem::HeatingSimulation fe_;
  std::unique_ptr<sph::FlowSolver> sph_;
  double fluid_enthalpy0_ = 0.0;   // J at the start
};

}  // namespace solidus::hybrid
