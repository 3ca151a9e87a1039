#pragma once
// A set of SPH particles as a structure of arrays (one contiguous array per quantity), the
// layout the checkpoint stores (openPMD records) and SIMD loops want. SI units.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace solidus::particles {

// What a particle is. Stored as int8 in the `kind` record.
enum class Kind : std::int8_t {
  fluid = 0,       // moves: continuity, momentum, energy
  boundary = 1,    // dynamic boundary particle (Crespo et al. 2007): continuity and EOS, no momentum
  fe_coupled = 2,  // fixed to an FE node (node_id), the seed's FE–SPH coupling
};

struct ParticleSet {
  std::vector<double> x, y, z;        // position, m
  std::vector<double> vx, vy, vz;     // velocity, m/s
  std::vector<double> mass;           // kg
  std::vector<double> density;        // kg/m^3
  std::vector<double> enthalpy;       // specific enthalpy, J/kg
  std::vector<double> temperature;    // K
  std::vector<double> smoothing_length;  // h, m
  std::vector<std::int8_t> kind;      // Kind
  std::vector<std::int64_t> node_id;  // FE node for fe_coupled particles, -1 otherwise
  std::vector<std::uint64_t> id;      // stable identity, survives reordering

  // Further per-particle scalars a stage adds (e.g. "pressure" [Pa], "solid_fraction" [1]),
  // each with the same length as x. The unit string goes into the file.
  struct Extra {
    std::string unit;
    std::vector<double> values;
  };
  std::map<std::string, Extra> extra;

  std::size_t size() const { return x.size(); }
  /// Calls visit(name, array) for every record but the extras, by the names the solvers'
  /// field lists use (sph::FieldInfo::record).
  template <class Self, class Visit>
  static void for_each_record(Self& s, Visit&& visit) {
    visit("x", s.x), visit("y", s.y), visit("z", s.z);
    visit("vx", s.vx), visit("vy", s.vy), visit("vz", s.vz);
    visit("mass", s.mass), visit("density", s.density), visit("enthalpy", s.enthalpy);
    visit("temperature", s.temperature), visit("smoothing_length", s.smoothing_length);
    visit("kind", s.kind), visit("node_id", s.node_id), visit("id", s.id);
  }
  void resize(std::size_t n);   // every array, node_id filled with -1, kind with fluid
  void reserve(std::size_t n);
  // Appends one particle (extras get 0).
  void push_back(double px, double py, double pz, double m, double rho, double h,
                 Kind k = Kind::fluid, std::int64_t node = -1);
  // Throws InputError naming `what` (a "file: dataset: " prefix) if array lengths differ or a
  // kind is not 0, 1 or 2.
  void validate(const std::string& what) const;
  // validate(), and what a file read as input must also hold: positive mass, density and
  // smoothing length, a temperature not below 0 K; node_id an FE node (below node_count, when known:
  // >= 0) for a kind-2 particle and -1 otherwise; no id twice.
  void validate_values(const std::string& what, std::int64_t node_count = -1) const;
};

}  // namespace solidus::particles
