#pragma once
/// @brief Neighbour search: a cell-linked list over a fixed grid of cells of side 2h / reach
/// (`--cells-per-support`; 1 by default: cells of side 2h, the kernel support, so the 3^dim
/// cells around a particle cover it; 2: cells of side h, 5^dim cells, fewer candidates but
/// more, shorter rows), built each force evaluation by a counting sort by cell, then by id within
/// each cell, and the periodic
/// reordering of the particle arrays along a space-filling (Morton / Z-order) curve of cells.
///
/// Cells are numbered x-fastest, so the cells of a neighbourhood row (dx = -reach .. reach) are
/// one contiguous range of the cell-sorted arrays: (2 reach + 1)^(dim - 1) ranges per particle.
/// CellList numbers only the window of cells its particles occupy.
/// The Morton reorder keeps particles that are close in space close in memory, so the gather
/// into cell order and the scatter back are cache-friendly. The cell order (cell, then id) does
/// not depend on the memory order, so every sum is the same for any thread count, after any
/// reorder, and on any number of processes (domain_decomposition.hpp).
#include <cstdint>
#include <vector>

#include "sph/particles.hpp"

namespace solidus::sph {

class CellGrid {
 public:
  CellGrid() = default;
  /// Cells of side at least `cell_size` covering `domain`; in 2D one layer in z.
  CellGrid(const Box& domain, double cell_size, int dim);
  int dim() const { return dim_; }
  int nx() const { return n_[0]; }
  int ny() const { return n_[1]; }
  int nz() const { return n_[2]; }
  std::size_t cell_count() const { return std::size_t(n_[0]) * n_[1] * n_[2]; }
  /// Cell coordinate along axis a of position p (clamped to the grid: the blow-up guard stops
  /// a run before a particle leaves the domain).
  int coord(int a, double p) const {
    int c = int((p - lo_[a]) * inv_cell_[a]);
    return c < 0 ? 0 : (c >= n_[a] ? n_[a] - 1 : c);
  }
  std::uint32_t linear(int ix, int iy, int iz) const {
    return std::uint32_t(ix + n_[0] * (iy + n_[1] * iz));
  }
  std::uint32_t cell_of(double x, double y, double z) const {
    return linear(coord(0, x), coord(1, y), dim_ == 3 ? coord(2, z) : 0);
  }

 private:
  int dim_ = 3;
  int n_[3] = {1, 1, 1};
  double lo_[3] = {0, 0, 0};
  double inv_cell_[3] = {1, 1, 1};
};

/// Particles sorted by cell: sorted position k holds master particle `order[k]`; the
/// particles of cell c are sorted positions [start[c], start[c+1]).
///
/// The cells are those of the grid's lattice inside the window of grid cells the particles
/// occupy (recomputed by every build), numbered x-fastest within the window. The window follows
/// the particles rather than the whole domain box, which the blow-up guard keeps large (a
/// 3D dam break's domain box has ten times the cells its particles fill): the counting sort, its
/// start array and the passes over cells then cost in proportion to the occupied volume. The
/// window is aligned to the grid, so the order of particles, and every sum over it, is the same
/// as over the whole grid.
class CellList {
 public:
  std::vector<std::uint32_t> order;  // sorted -> master index
  std::vector<std::uint32_t> start;  // cell_count() + 1 entries
  std::vector<std::uint32_t> cell;   // window cell of each sorted position
  void build(const ParticleArrays& p, const CellGrid& grid);

  int nx() const { return n_[0]; }
  int ny() const { return n_[1]; }
  int nz() const { return n_[2]; }
  std::size_t cell_count() const { return std::size_t(n_[0]) * n_[1] * n_[2]; }
  /// Linear index of window cell (ix, iy, iz), window coordinates.
  std::uint32_t linear(int ix, int iy, int iz) const {
    return std::uint32_t(ix + n_[0] * (iy + n_[1] * iz));
  }
  /// Window coordinates of window cell c. Always inlined: the pair loop's instruction-set
  /// builds call it, and must not emit it out of line (tests/sph/isa_objects_share_no_code.sh).
  [[gnu::always_inline]] void coords(std::uint32_t c, int& ix, int& iy, int& iz) const {
    ix = int(c % std::uint32_t(n_[0]));
    iy = int(c / std::uint32_t(n_[0]) % std::uint32_t(n_[1]));
    iz = int(c / (std::uint32_t(n_[0]) * std::uint32_t(n_[1])));
  }
  /// The window cell of a position inside the window (as of the last build).
  std::uint32_t cell_of(const CellGrid& grid, double x, double y, double z) const {
    return linear(grid.coord(0, x) - lo_[0], grid.coord(1, y) - lo_[1],
                  grid.dim() == 3 ? grid.coord(2, z) - lo_[2] : 0);
  }

 private:
  int lo_[3] = {0, 0, 0};  // window origin, grid coordinates
  int n_[3] = {1, 1, 1};
  std::vector<std::uint32_t> scratch_;  // grid cell of each master particle
  std::vector<std::uint32_t> fill_;
};

/// The permutation that orders particles along the Morton curve of their cells, by id within a cell.
std::vector<std::uint32_t> space_filling_order(const ParticleArrays& p, const CellGrid& grid);

}  // namespace solidus::sph
