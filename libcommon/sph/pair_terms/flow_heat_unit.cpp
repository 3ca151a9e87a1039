// Build unit (compiled once per instruction-set build by solidus_pair_loop_units(),
// libcommon/sph/CMakeLists.txt): the flow and heat conduction in one pass. The flow's list
// with the heat piece appended: nothing else changes.
#include "sph/pair_terms/entry_points.hpp"
#include "sph/pair_terms/flow_list.hpp"
#include "sph/pair_terms/heat_conduction.hpp"

namespace solidus::sph {

template <>
void flow_and_heat_rates_in<SOLIDUS_SPH_BUILD>(const FlowTermsConfig& c, bool laminar, const CellList& cells,
                                               const PairView& v, const Movers& mv, FlowRates& r, HeatRates& heat,
                                               bool at_rest_from_movers) {
  with_flow_pieces(c, laminar, v, r, [&]<int Dim, class Kernel>(auto pieces) {
    gather_list<Dim, Kernel>(c.h, c.cells_per_support, cells, v, &mv,
                             std::tuple_cat(std::move(pieces), std::tuple{HeatConduction{v, heat, at_rest_from_movers}}));
  });
}

}  // namespace solidus::sph
