#pragma once
// The entry points each build unit defines once per instruction-set build (an explicit
// specialisation for its PairLoopBuild: a strong symbol, one per build, never merged by the
// linker), called through in_build() by flow_rates.cpp after it checked that the processor
// runs that build.
#include "sph/flow_rates.hpp"

namespace solidus::sph {

// flow_unit.cpp
template <PairLoopBuild B>
void flow_rates_in(const FlowTermsConfig&, bool laminar, const CellList&, const PairView&, const Movers&, FlowRates&);
template <PairLoopBuild B>
void flow_and_heat_rates_in(const FlowTermsConfig&, bool laminar, const CellList&, const PairView&, const Movers&,
                            FlowRates&, HeatRates&, bool at_rest_from_movers);
// heat_unit.cpp
template <PairLoopBuild B>
void heat_rates_in(const PairLoopConfig&, const CellList&, const PairView&, HeatRates&);

}  // namespace solidus::sph
