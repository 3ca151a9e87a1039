// Build unit (compiled once per instruction-set build by solidus_pair_loop_units(),
// libcommon/sph/CMakeLists.txt): the flow's evaluation.
#include "sph/pair_terms/entry_points.hpp"
#include "sph/pair_terms/flow_list.hpp"

namespace solidus::sph {

template <>
void flow_rates_in<SOLIDUS_SPH_BUILD>(const FlowTermsConfig& c, bool laminar, const CellList& cells,
                                      const PairView& v, const Movers& mv, FlowRates& r) {
  with_flow_pieces(c, laminar, v, r, [&]<int Dim, class Kernel>(auto pieces) {
    gather_list<Dim, Kernel>(c.h, c.cells_per_support, cells, v, &mv, std::move(pieces));
  });
}

}  // namespace solidus::sph
