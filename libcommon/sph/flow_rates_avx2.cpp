// The flow rates compiled for AVX2 + FMA; chosen at run time by compute_flow_rates() when the
// processor has them. Results differ from the baseline build in the last bits (fused
// multiply-add), but are the same for any thread count on a given machine.
#include "sph/flow_rates_impl.hpp"

namespace solidus::sph {

void compute_flow_rates_avx2(const FlowTermsConfig& config, const CellGrid& grid, const CellList& cells,
                             const PairView& view, FlowRates& rates) {
  if (config.dim == 2)
    by_kernel<2>(config, grid, cells, view, rates);
  else
    by_kernel<3>(config, grid, cells, view, rates);
}

}  // namespace solidus::sph
