#include "sph/neighbour_search.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/error.hpp"

namespace solidus::sph {

CellGrid::CellGrid(const Box& domain, double cell_size, int dim) : dim_(dim) {
  for (int a = 0; a < 3; ++a) {
    lo_[a] = domain.lo[a];
    if (a == 2 && dim == 2) {
      n_[a] = 1;
      inv_cell_[a] = 0.0;
      continue;
    }
    const double len = domain.hi[a] - domain.lo[a];
    const double n = std::max(1.0, std::floor(len / cell_size));
    if (n > 1.0e6)
      throw InputError("domain box: too many cells of side " + std::to_string(cell_size) +
                       " m along axis " + std::to_string(a) + " (expected a box under 1e6 h)");
    n_[a] = int(n);
    // Cells at least cell_size wide, so the 3x3(x3) neighbourhood covers the support. A box
    // flat along an axis (a 2D snapshot, a single particle) has one cell there.
    inv_cell_[a] = len > 0.0 ? n / len : 0.0;
  }
  if (double(n_[0]) * n_[1] * n_[2] > 2.0e9)
    throw InputError("domain box: more than 2e9 cells (expected a smaller --domain)");
}

void CellList::build(const ParticleArrays& p, const CellGrid& grid) {
  const std::size_t n = p.size();
  scratch_.resize(n);
  cell.resize(n);
  order.resize(n);
  // Grid coordinates of each particle (packed in scratch_ for the pass below) and their range.
  int lo0 = grid.nx(), lo1 = grid.ny(), lo2 = grid.nz(), hi0 = -1, hi1 = -1, hi2 = -1;
  const bool three = grid.dim() == 3;
#pragma omp parallel for schedule(static) reduction(min : lo0, lo1, lo2) reduction(max : hi0, hi1, hi2)
  for (std::size_t i = 0; i < n; ++i) {
    const int cx = grid.coord(0, p.x[i]), cy = grid.coord(1, p.y[i]), cz = three ? grid.coord(2, p.z[i]) : 0;
    scratch_[i] = grid.linear(cx, cy, cz);
    lo0 = std::min(lo0, cx), hi0 = std::max(hi0, cx);
    lo1 = std::min(lo1, cy), hi1 = std::max(hi1, cy);
    lo2 = std::min(lo2, cz), hi2 = std::max(hi2, cz);
  }
  if (n == 0) lo0 = lo1 = lo2 = hi0 = hi1 = hi2 = 0;
  lo_[0] = lo0, lo_[1] = lo1, lo_[2] = lo2;
  n_[0] = hi0 - lo0 + 1, n_[1] = hi1 - lo1 + 1, n_[2] = hi2 - lo2 + 1;
  // Grid cell -> window cell.
  const std::uint32_t gnx = std::uint32_t(grid.nx()), gny = std::uint32_t(grid.ny());
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t g = scratch_[i];
    scratch_[i] = linear(int(g % gnx) - lo0, int(g / gnx % gny) - lo1, int(g / (gnx * gny)) - lo2);
  }
  // Stable counting sort by window cell.
  const std::size_t nc = cell_count();
  start.assign(nc + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++start[scratch_[i] + 1];
  for (std::size_t c = 0; c < nc; ++c) start[c + 1] += start[c];
  fill_.assign(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t c = scratch_[i];
    const std::uint32_t k = fill_[c]++;
    order[k] = std::uint32_t(i);
    cell[k] = c;
  }
  // Each cell's particles by id, whatever their memory order: a particle's sums then run over
  // the same particles in the same order on any number of processes (domain_decomposition.hpp)
  // and after any reordering. Insertion sort: a cell holds a few tens of particles, and after
  // a space-filling reorder (which keeps ids in order within a cell) they are nearly sorted.
  // (A list of positions alone, without ids, keeps memory order within a cell.)
  const std::uint64_t* id = p.id.data();
  if (p.id.size() != n) return;
#pragma omp parallel for schedule(static)
  for (std::size_t c = 0; c < nc; ++c)
    for (std::uint32_t k = start[c] + 1; k < start[c + 1]; ++k) {
      const std::uint32_t m = order[k];
      std::uint32_t j = k;
      for (; j > start[c] && id[order[j - 1]] > id[m]; --j) order[j] = order[j - 1];
      order[j] = m;
    }
}

namespace {
// Spreads the low 21 bits of v so that two zero bits separate each (3D Morton interleave).
std::uint64_t spread3(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}
// Spreads the low 32 bits of v so that one zero bit separates each (2D interleave).
std::uint64_t spread2(std::uint64_t v) {
  v &= 0xffffffffULL;
  v = (v | v << 16) & 0x0000ffff0000ffffULL;
  v = (v | v << 8) & 0x00ff00ff00ff00ffULL;
  v = (v | v << 4) & 0x0f0f0f0f0f0f0f0fULL;
  v = (v | v << 2) & 0x3333333333333333ULL;
  v = (v | v << 1) & 0x5555555555555555ULL;
  return v;
}
}  // namespace

std::vector<std::uint32_t> space_filling_order(const ParticleArrays& p, const CellGrid& grid) {
  const std::size_t n = p.size();
  std::vector<std::uint64_t> key(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint64_t ix = std::uint64_t(grid.coord(0, p.x[i]));
    const std::uint64_t iy = std::uint64_t(grid.coord(1, p.y[i]));
    key[i] = grid.dim() == 3
                 ? spread3(ix) | spread3(iy) << 1 | spread3(std::uint64_t(grid.coord(2, p.z[i]))) << 2
                 : spread2(ix) | spread2(iy) << 1;
  }
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  // Ties (one cell) by id, the order the cell list keeps within a cell.
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return key[a] < key[b] || (key[a] == key[b] && p.id[a] < p.id[b]);
  });
  return order;
}

}  // namespace solidus::sph
