// The flow rates compiled for AVX2 + FMA (8 float lanes); chosen at run time by
// compute_flow_rates() when the processor has them and not AVX-512.
#define SOLIDUS_SPH_LANES 8
#include "sph/flow_rates_impl.hpp"

void solidus::sph::compute_flow_rates_avx2(const FlowTermsConfig& c, const CellList& cells, const PairView& v,
                                            const Movers& mv, FlowRates& r) {
  compute_in_this_build(c, cells, v, mv, r);
}
