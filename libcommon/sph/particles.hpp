#pragma once
/// @brief The SPH solver's particle arrays (structure of arrays, double precision: the state
/// that is integrated in time and saved for bit-exact resume) and the domain box.
///
/// The pair loop never reads these directly: each force evaluation gathers a float copy in
/// cell order (neighbour_search.hpp), so the solver keeps full precision where errors would
/// accumulate (positions, velocities and densities integrated over 1e5 steps) and single
/// precision where they do not (one evaluation of the rates).
///
/// Every per-particle array is listed once, in for_each_field(): resize, permute, the resume
/// state, the seed import and the snapshots all walk that list, so a new field (the heat
/// issue's conductivity, heat capacity, solid fraction) is one member and one line there.
#include <array>
#include <cstdint>
#include <vector>

#include "particles/particle_set.hpp"

namespace solidus::sph {

/// An axis-aligned box; in 2D the z extent is ignored.
struct Box {
  std::array<double, 3> lo{0, 0, 0}, hi{0, 0, 0};
  bool contains(double x, double y, double z, int dim) const {
    return x >= lo[0] && x <= hi[0] && y >= lo[1] && y <= hi[1] &&
           (dim == 2 || (z >= lo[2] && z <= hi[2]));
  }
};

/// The one particle kind enumeration (the checkpoint's `kind` record). An fe_coupled particle
/// is held fixed like a boundary particle.
using particles::Kind;

/// How a per-particle array travels through files.
struct FieldInfo {
  /// Its dataset in the resume state /state/sph (reals/ for floating point, integers/ else).
  const char* state_name;
  /// Its record in a snapshot's particle set (particles::ParticleSet::for_each_record), or
  /// null when it is not written there (solver history, prescribed-motion data, material
  /// state derived from the scene or the phase).
  const char* record;
  const char* unit;
};

struct ParticleArrays {
  // Integrated state at step n.
  std::vector<double> x, y, z, vx, vy, vz, rho;
  // Verlet: velocity and density at step n-1 (symplectic: unused, kept equal to step n).
  std::vector<double> vx_prev, vy_prev, vz_prev, rho_prev;
  std::vector<double> mass;
  // Prescribed motion of boundary particles: the position at t = 0 and the motion's index
  // (-1: none; fluid particles always -1).
  std::vector<double> x_ref, y_ref, z_ref;
  std::vector<std::int32_t> motion;
  std::vector<Kind> kind;
  std::vector<std::uint64_t> id;
  std::vector<std::int64_t> node_id;  // FE node of fe_coupled particles (carried through)
  // Heat on: the specific enthalpy is integrated and T = T(H) follows; off, both are carried
  // through from the seeding stage unchanged.
  std::vector<double> temperature, enthalpy;
  // Material state, per particle because solidification makes it vary from particle to
  // particle: the equation of state's reference density (the solid's where a particle has
  // frozen, so that freezing steel contracts) and the kinematic viscosity of the laminar term
  // (rising by orders of magnitude through the mushy zone).
  std::vector<double> rho_ref;  // kg/m^3
  std::vector<double> nu;       // m^2/s
  // Solidification (phase_change.hpp): the solid fraction of T, the void fraction of unfed
  // shrinkage, and whether the particle is rigid (held at rest, out of the momentum solve).
  std::vector<double> solid_fraction, void_fraction;  // 1
  std::vector<std::uint8_t> rigid;
  // The reference density when the flow last came to rest (heat-only stepping, solver.hpp).
  std::vector<double> rest_rho_ref;  // kg/m^3

  /// Calls visit(info, array) for every per-particle array, in a fixed order.
  template <class Self, class Visit>
  static void for_each_field(Self& p, Visit&& visit) {
    visit(FieldInfo{"x", "x", "m"}, p.x);
    visit(FieldInfo{"y", "y", "m"}, p.y);
    visit(FieldInfo{"z", "z", "m"}, p.z);
    visit(FieldInfo{"vx", "vx", "m/s"}, p.vx);
    visit(FieldInfo{"vy", "vy", "m/s"}, p.vy);
    visit(FieldInfo{"vz", "vz", "m/s"}, p.vz);
    visit(FieldInfo{"density", "density", "kg/m^3"}, p.rho);
    visit(FieldInfo{"vx_prev", nullptr, "m/s"}, p.vx_prev);
    visit(FieldInfo{"vy_prev", nullptr, "m/s"}, p.vy_prev);
    visit(FieldInfo{"vz_prev", nullptr, "m/s"}, p.vz_prev);
    visit(FieldInfo{"density_prev", nullptr, "kg/m^3"}, p.rho_prev);
    visit(FieldInfo{"mass", "mass", "kg"}, p.mass);
    visit(FieldInfo{"x_ref", nullptr, "m"}, p.x_ref);
    visit(FieldInfo{"y_ref", nullptr, "m"}, p.y_ref);
    visit(FieldInfo{"z_ref", nullptr, "m"}, p.z_ref);
    visit(FieldInfo{"temperature", "temperature", "K"}, p.temperature);
    visit(FieldInfo{"enthalpy", "enthalpy", "J/kg"}, p.enthalpy);
    visit(FieldInfo{"reference_density", nullptr, "kg/m^3"}, p.rho_ref);
    visit(FieldInfo{"kinematic_viscosity", nullptr, "m^2/s"}, p.nu);
    visit(FieldInfo{"solid_fraction", nullptr, "1"}, p.solid_fraction);
    visit(FieldInfo{"void_fraction", nullptr, "1"}, p.void_fraction);
    visit(FieldInfo{"rigid", nullptr, "1"}, p.rigid);
    visit(FieldInfo{"rest_reference_density", nullptr, "kg/m^3"}, p.rest_rho_ref);
    visit(FieldInfo{"kind", "kind", "1"}, p.kind);
    visit(FieldInfo{"motion", nullptr, "1"}, p.motion);
    visit(FieldInfo{"id", "id", "1"}, p.id);
    visit(FieldInfo{"node_id", "node_id", "1"}, p.node_id);
  }

  std::size_t size() const { return x.size(); }
  /// Every array to n particles; new ones are fluid at rest, of no motion, node_id -1.
  void resize(std::size_t n);
  /// Appends one particle at rest at (x, y, z), its reference position there, of no motion;
  /// its id is its index.
  void push_back(double px, double py, double pz, double m, double density, Kind k);
  /// Reorders every array so that new index k holds old particle order[k].
  void permute(const std::vector<std::uint32_t>& order);
  /// Starts the integrator's history from the present state: the previous step's velocity and
  /// density equal the present ones, and the reference position of prescribed motion is the
  /// present position.
  void start_history();
  std::size_t fluid_count() const;
};

}  // namespace solidus::sph
