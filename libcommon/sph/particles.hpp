#pragma once
/// @brief The SPH solver's particle arrays (structure of arrays, double precision: the state
/// that is integrated in time and saved for bit-exact resume) and the domain box.
///
/// The pair loop never reads these directly: each force evaluation gathers a float copy in
/// cell order (neighbour_search.hpp), so the solver keeps full precision where errors would
/// accumulate (positions, velocities and densities integrated over 1e5 steps) and single
/// precision where they do not (one evaluation of the rates).
/// Later stages add per-particle arrays (enthalpy, solid fraction) here; permute() is the one
/// place that must learn about them.
#include <array>
#include <cstdint>
#include <vector>

namespace solidus::sph {

/// An axis-aligned box; in 2D the z extent is ignored.
struct Box {
  std::array<double, 3> lo{0, 0, 0}, hi{0, 0, 0};
  bool contains(double x, double y, double z, int dim) const {
    return x >= lo[0] && x <= hi[0] && y >= lo[1] && y <= hi[1] &&
           (dim == 2 || (z >= lo[2] && z <= hi[2]));
  }
};

/// Kind codes, equal to particles::Kind (checkpoint `kind` record).
inline constexpr std::int8_t kind_fluid = 0;
inline constexpr std::int8_t kind_boundary = 1;
inline constexpr std::int8_t kind_fe_coupled = 2;  // fixed: treated as a fixed boundary particle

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
  std::vector<std::int8_t> kind;
  std::vector<std::uint64_t> id;
  std::vector<std::int64_t> node_id;  // FE node of fe_coupled particles (carried through)
  // Carried through from the seeding stage unchanged until the heat issue evolves them.
  std::vector<double> temperature, enthalpy;

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n);
  /// Reorders every array so that new index k holds old particle order[k].
  void permute(const std::vector<std::uint32_t>& order);
  std::size_t fluid_count() const;
};

}  // namespace solidus::sph
