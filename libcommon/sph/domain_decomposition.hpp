#pragma once
/// @brief The SPH particles over the processes of an MPI run: slabs of cell planes along one
/// axis of the cell grid (the domain box's longest), each process owning the particles of its
/// planes, with a halo of every particle within `reach` planes (the kernel support) of the planes
/// its own particles occupy.
///
/// Why slabs of whole cells, and why the halo is recomputed at every force evaluation: a process
/// then holds, for each cell its own particles gather from, exactly the particles that cell holds
/// in a run on one process. The cell list orders each cell's particles by id (neighbour_search.hpp)
/// and the pair loop sums a particle's rows of cells in cell order, so each particle's rates are
/// the same sums, in the same order, on any number of processes: the particles are bitwise those
/// of the serial run. Between migrations a particle may stray out of its owner's planes; the halo
/// follows the planes the particles occupy, not the cuts, so it never misses a neighbour.
///
/// Migration (particles to the owner of their plane) and rebalancing (cuts moved so that each
/// process has an equal share of the work: pairs gathered plus one per particle) happen at the
/// solver's reorders, between steps. Every call is collective.
#include <cstdint>
#include <vector>

#include "parallel/communicator.hpp"
#include "sph/neighbour_search.hpp"
#include "sph/particles.hpp"

namespace solidus::sph {

/// What the decomposition moved, for the communication report (counts over the run so far,
/// this process).
struct DecompositionTraffic {
  std::int64_t halo_particles = 0;  // received into halos
  std::int64_t migrated = 0;        // sent to their new owner
  std::int64_t bytes_sent = 0;      // halo and migration
  std::int64_t halo_exchanges = 0;
};

class SlabDecomposition {
 public:
  SlabDecomposition() = default;
  /// Slabs of the planes of `grid` along its longest axis; `reach`: cells either side that a
  /// particle's neighbours occupy (cells per support).
  SlabDecomposition(parallel::Communicator comm, const CellGrid& grid, int reach);

  const parallel::Communicator& comm() const { return comm_; }
  int axis() const { return axis_; }
  int planes() const { return planes_; }
  /// Process q owns the planes [cuts()[q], cuts()[q + 1]).
  const std::vector<int>& cuts() const { return cuts_; }
  int plane_of(const ParticleArrays& p, std::size_t i) const;
  int owner_of_plane(int plane) const;

  /// From every particle (the same on each process: the whole input or resume state) to this
  /// process's: cuts that balance the particle count, and the particles of this process's planes.
  void distribute(ParticleArrays& all);
  /// New cuts for `work` (one entry per particle of `owned`), then migrate().
  void rebalance(ParticleArrays& owned, const std::vector<std::int64_t>& work);
  /// Each particle to the process owning its plane; the rest keep their order.
  void migrate(ParticleArrays& owned);
  /// Appends to `p` (this process's particles) the other processes' particles within reach of
  /// the planes p's particles occupy. Returns how many it appended.
  std::size_t attach_halo(ParticleArrays& p);
  /// Every process's particles on process 0, in id order (empty elsewhere).
  ParticleArrays gather(const ParticleArrays& owned) const;

  const DecompositionTraffic& traffic() const { return traffic_; }

 private:
  void cut_for(const std::vector<std::int64_t>& work_by_plane);
  parallel::Communicator comm_;
  CellGrid grid_;
  int axis_ = 0, planes_ = 1, reach_ = 1;
  std::vector<int> cuts_;
  DecompositionTraffic traffic_;
};

/// Every field of particles `which` of p, one record after another (bytes).
void pack_particles(const ParticleArrays& p, const std::vector<std::uint32_t>& which, std::vector<char>& out);
/// Appends the particles of `bytes` (pack_particles' records) to p.
void unpack_particles(ParticleArrays& p, const std::vector<char>& bytes);
/// The permutation that sorts p by id.
std::vector<std::uint32_t> id_order(const ParticleArrays& p);

}  // namespace solidus::sph
