#pragma once
// Pair terms composed from a list of pieces into one vectorised row loop for gather_pairs
// (pair_loop.hpp), for one instruction-set build.
//
// A piece is one named term (continuity.hpp, pressure.hpp, laminar_viscosity.hpp,
// density_diffusion.hpp, heat_conduction.hpp, step_limits.hpp):
//   struct Sums;                                  // its per-lane partial sums
//   struct Row;                                   // i's values and j's columns for one row
//   bool gathers(std::size_t i) const;            // i has terms of this piece to gather
//   bool allows_subset(std::size_t i) const;      // i's terms with every particle outside the
//                                                 // movers subset vanish (or i has none)
//   Row row(std::size_t i, const PairView& j_columns) const;
//   void add(const PairBlock&, std::size_t j, const Row&, Sums&) const;   // one block of lanes
//   void finish(std::size_t i, const Sums&) const;  // store (or add) into its rate arrays
//   static constexpr bool observer = true;        // optional: takes every pair the loop visits
//                                                 // for i, never makes i gather by itself
//   static constexpr bool zero_unless_gathering = true;  // optional: its terms for an i it does
//                                                 // not gather are exactly zero, so it runs on
//                                                 // every row without a test (and keeps its sums
//                                                 // in registers)
// PairTerms<Dim, Kernel, Pieces...> computes the block's geometry once (block.hpp) and hands it
// to each piece in list order; a particle gathers when some piece gathers it, and gathers from
// the movers only when every piece allows it. A new term is one such piece and one entry in a
// list of a build unit (flow_unit.cpp, heat_unit.cpp).
//
// A row of cells [b, e) holds about 53 candidates in 3D with cells of side 2h (11 with cells of
// side h): a vector loop with a scalar remainder would spend much of its time in the remainder.
// So the row is taken in blocks of exactly `lanes` candidates, one vector each (simd.hpp), the
// last block reaching past e into the next particles of the cell order (PairView is padded at
// its end) with those lanes masked off. Each lane keeps its own partial sums across all rows of
// a particle, added in lane order at the end: the summation order depends only on the cell
// order, never on the thread count.
#include <tuple>
#include <utility>

#include "sph/pair_loop.hpp"
#include "sph/pair_terms/block.hpp"

namespace solidus::sph {
namespace {

template <class P>
constexpr bool is_observer = requires { requires P::observer; };
template <class P>
constexpr bool runs_on_every_row = is_observer<P> || requires { requires P::zero_unless_gathering; };

template <int Dim, class Kernel, class... Pieces>
struct PairTerms {
  static_assert(sizeof...(Pieces) > 0);
  using Index = std::index_sequence_for<Pieces...>;
  const PairGeometry<Dim, Kernel> geometry;
  const PairView& v;
  const PairView& movers;  // the subset's columns (unused when no piece allows it)
  const std::tuple<Pieces...> pieces;

  struct Sums {
    std::tuple<typename Pieces::Sums...> of;
  };

  PairTerms(double h, const PairView& view, const PairView& mover_view, Pieces... p)
      : geometry(h), v(view), movers(mover_view), pieces(std::move(p)...) {}

  Sums begin(std::size_t) const { return {}; }
  bool gathers(std::size_t i) const {
    if (v.halo[i]) return false;  // another process's: its owner gathers it
    return std::apply([i](const auto&... p) { return (... || gathers_for(p, i)); }, pieces);
  }
  bool from_subset(std::size_t i) const {
    return std::apply([i](const auto&... p) { return (... && p.allows_subset(i)); }, pieces);
  }

  [[gnu::flatten]] void row(std::size_t i, std::uint32_t b, std::uint32_t e, float xi, float yi, float zi,
                            bool subset, Sums& s) const {
    row_of(i, b, e, xi, yi, zi, subset ? movers : v, s, Index{});
  }

  void finish(std::size_t i, const Sums& s) const { finish_of(i, s, Index{}); }

 private:
  template <class P>
  static bool gathers_for(const P& p, std::size_t i) {
    if constexpr (is_observer<P>)
      return false;
    else
      return p.gathers(i);
  }

  template <std::size_t... K>
  [[gnu::always_inline]] void row_of(std::size_t i, std::uint32_t b, std::uint32_t e, float xi, float yi, float zi,
                                     const PairView& src, Sums& s, std::index_sequence<K...> k) const {
    const PairOrigin o = geometry.origin(v, i, xi, yi, zi);
    // Which pieces i gathers, and their rows: fixed for the whole row. When i gathers every
    // piece (a fluid particle of the flow), the loop has no test at all.
    const bool on[] = {(runs_on_every_row<Pieces> || std::get<K>(pieces).gathers(i))...};
    const std::tuple<typename Pieces::Row...> rows{std::get<K>(pieces).row(i, src)...};
    if ((on[K] && ...))
      blocks<true>(o, b, e, src, on, rows, s, k);
    else
      blocks<false>(o, b, e, src, on, rows, s, k);
  }

  template <bool AllOn, std::size_t... K>
  [[gnu::always_inline]] void blocks(const PairOrigin& o, std::uint32_t b, std::uint32_t e, const PairView& src,
                                     const bool* on, const std::tuple<typename Pieces::Row...>& rows, Sums& s,
                                     std::index_sequence<K...>) const {
    for (std::size_t j = b; j < e; j += lanes) {
      const PairBlock g = geometry.block(o, src, j, e);
      (((AllOn || on[K]) ? std::get<K>(pieces).add(g, j, std::get<K>(rows), std::get<K>(s.of)) : void()), ...);
    }
  }

  template <std::size_t... K>
  void finish_of(std::size_t i, const Sums& s, std::index_sequence<K...>) const {
    (std::get<K>(pieces).finish(i, std::get<K>(s.of)), ...);  // in list order: stores before adds
  }
};

/// One pass of the pair loop over the list `pieces`; `movers`: the subset wall particles at
/// rest may gather from (null: none).
template <int Dim, class Kernel, class... Pieces>
void gather_terms(double h, int reach, const CellList& cells, const PairView& v, const Movers* movers,
                  Pieces... pieces) {
  PairTerms<Dim, Kernel, Pieces...> terms(h, v, movers ? movers->view : v, std::move(pieces)...);
  gather_pairs<Dim>(cells, movers ? movers->start.data() : nullptr, reach, v.x.data(), v.y.data(), v.z.data(), terms);
}

/// The same over a tuple of pieces (a list assembled with listed_if).
template <int Dim, class Kernel, class... Pieces>
void gather_list(double h, int reach, const CellList& cells, const PairView& v, const Movers* movers,
                 std::tuple<Pieces...> pieces) {
  std::apply([&](Pieces&... p) { gather_terms<Dim, Kernel>(h, reach, cells, v, movers, std::move(p)...); }, pieces);
}

/// `piece` as a one-entry list when `Listed`, else an empty one: std::tuple_cat of these is the
/// list of an evaluation.
template <bool Listed, class P>
auto listed_if(P piece) {
  if constexpr (Listed)
    return std::tuple<P>{std::move(piece)};
  else
    return std::tuple<>{};
}

// Run-time choices made compile-time ones: call `f.template operator()<...>()` with the value
// (or type) the run asks for, so that each option is one line of a build unit.
template <class F>
void with_dim_and_kernel(int dim, KernelType kernel, F&& f) {
  if (dim == 2) {
    if (kernel == KernelType::wendland_c2) return f.template operator()<2, WendlandC2<2>>();
    return f.template operator()<2, CubicSpline<2>>();
  }
  if (kernel == KernelType::wendland_c2) return f.template operator()<3, WendlandC2<3>>();
  f.template operator()<3, CubicSpline<3>>();
}

template <class F>
void with_flag(bool flag, F&& f) {
  if (flag) return f.template operator()<true>();
  f.template operator()<false>();
}

template <class F>
void with_diffusion(DensityDiffusion d, F&& f) {
  switch (d) {
    case DensityDiffusion::none: return f.template operator()<DensityDiffusion::none>();
    case DensityDiffusion::molteni_colagrossi: return f.template operator()<DensityDiffusion::molteni_colagrossi>();
    case DensityDiffusion::fourtakas: return f.template operator()<DensityDiffusion::fourtakas>();
  }
}

}  // namespace
}  // namespace solidus::sph
