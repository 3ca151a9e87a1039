// Build unit (compiled once per instruction-set build by solidus_pair_loop_units(),
// libcommon/sph/CMakeLists.txt): heat conduction alone, for a heat-only evaluation.
#include "sph/pair_terms/compose.hpp"
#include "sph/pair_terms/entry_points.hpp"
#include "sph/pair_terms/heat_conduction.hpp"
#include "sph/pair_terms/step_limits.hpp"

namespace solidus::sph {

template <>
void heat_rates_in<SOLIDUS_SPH_BUILD>(const PairLoopConfig& c, const CellList& cells, const PairView& v,
                                      HeatRates& heat) {
  with_dim_and_kernel(c.dim, c.kernel, [&]<int Dim, class Kernel>() {
    gather_terms<Dim, Kernel>(c.h, c.cells_per_support, cells, v, nullptr, HeatConduction{v, heat},
                              NeighbourCount{heat.neighbours});
  });
}

}  // namespace solidus::sph
