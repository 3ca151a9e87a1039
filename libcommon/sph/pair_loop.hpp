#pragma once
/// @brief The one neighbour loop: for each particle (in cell order, OpenMP over particles),
/// visit every particle of the (2 reach + 1)^dim neighbouring cells and let a `Terms` object gather its
/// own sums. No particle writes to another's sums, so there are no atomics, and each sum is
/// taken in the same order for any thread count: results are bitwise thread-count independent.
///
/// `Terms` is the physics (flow_rates.hpp today; heat conduction and solidification add their
/// own Terms later):
///   struct Sums;                                    // per-particle accumulators
///   Sums begin(std::size_t i) const;                // i: sorted index
///   void row(std::size_t i, std::uint32_t b, std::uint32_t e, float xi, float yi, float zi,
///            bool subset, Sums&) const;             // gather from sorted particles [b, e),
///                                                   // of the subset's order when `subset`
///   void finish(std::size_t i, const Sums&);        // store the sums of particle i
///   bool gathers(std::size_t i) const;              // false: finish(i, begin(i)) without a loop
///   bool from_subset(std::size_t i) const;          // gather from the subset only
/// `row` visits every j of a row of cells, including j = i and pairs beyond the support; terms
/// must vanish there (the kernel gradient is 0 beyond 2h and every term carries r_ij), which
/// keeps the inner loop branch-free so the compiler can vectorise it.
///
/// A subset (`subset_start`: cell starts, over the same cells, of some of the particles in the
/// same order) lets a particle whose terms with everyone outside the subset vanish skip those:
/// the flow's fixed wall particles gather only from the particles that move.
#include <cstddef>

#include "sph/neighbour_search.hpp"

namespace solidus::sph {

/// `reach`: how many cells either side cover the support (cells of side support / reach).
/// `subset_start`: null, or cell_count() + 1 starts of the subset's rows.
template <int Dim, class Terms>
void gather_pairs(const CellList& cells, const std::uint32_t* subset_start, int reach, const float* x,
                  const float* y, const float* z, Terms& terms) {
  const std::size_t n = cells.order.size();
  const int nx = cells.nx(), ny = cells.ny(), nz = cells.nz();
#pragma omp parallel for schedule(dynamic, 128)
  for (std::size_t i = 0; i < n; ++i) {
    typename Terms::Sums s = terms.begin(i);
    if (!terms.gathers(i)) {  // nothing to gather: store the empty sums
      terms.finish(i, s);
      continue;
    }
    int ix, iy, iz;
    cells.coords(cells.cell[i], ix, iy, iz);
    const int x0 = ix > reach ? ix - reach : 0, x1 = ix + reach < nx ? ix + reach : nx - 1;
    const int y0 = iy > reach ? iy - reach : 0, y1 = iy + reach < ny ? iy + reach : ny - 1;
    const int z0 = Dim == 3 ? (iz > reach ? iz - reach : 0) : iz;
    const int z1 = Dim == 3 ? (iz + reach < nz ? iz + reach : nz - 1) : iz;
    const float xi = x[i], yi = y[i], zi = Dim == 3 ? z[i] : 0.0f;
    const bool subset = subset_start && terms.from_subset(i);
    const std::uint32_t* start = subset ? subset_start : cells.start.data();
    for (int cz = z0; cz <= z1; ++cz)
      for (int cy = y0; cy <= y1; ++cy) {
        const std::size_t row = std::size_t(nx) * (std::size_t(cy) + std::size_t(ny) * std::size_t(cz));
        const std::uint32_t b = start[row + std::size_t(x0)], e = start[row + std::size_t(x1) + 1];
        terms.row(i, b, e, xi, yi, zi, subset, s);
      }
    terms.finish(i, s);
  }
}

}  // namespace solidus::sph
