// The flow rates compiled for AVX-512 F/VL/DQ/BW (16 float lanes); chosen at run time by
// compute_flow_rates() when the processor has them.
#define SOLIDUS_SPH_LANES 16
#include "sph/flow_rates_impl.hpp"

void solidus::sph::compute_flow_rates_avx512(const FlowTermsConfig& c, const CellList& cells, const PairView& v,
                                            const Movers& mv, FlowRates& r) {
  compute_in_this_build(c, cells, v, mv, r);
}
