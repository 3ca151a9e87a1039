#include "sph/flow_rates.hpp"

#include "sph/flow_rates_impl.hpp"

namespace solidus::sph {

void PairView::resize(std::size_t n) {
  for (auto* a : {&x, &y, &z, &vx, &vy, &vz, &rho, &p_over_rho2, &mass, &sound_speed, &fluid})
    a->resize(n);
  gathers.resize(n, 1);
}

void FlowRates::resize(std::size_t n) {
  for (auto* a : {&ax, &ay, &az, &drho, &visc_max}) a->resize(n);
  neighbours.resize(n);
}

#if defined(__x86_64__) && defined(SOLIDUS_SPH_AVX2)
// flow_rates_avx2.cpp: the same code compiled for AVX2 + FMA (8 floats per instruction).
void compute_flow_rates_avx2(const FlowTermsConfig&, const CellGrid&, const CellList&, const PairView&, FlowRates&);
#endif

bool flow_rates_use_avx2() {
#if defined(__x86_64__) && defined(SOLIDUS_SPH_AVX2)
  static const bool yes = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return yes;
#else
  return false;
#endif
}

void compute_flow_rates(const FlowTermsConfig& config, const CellGrid& grid, const CellList& cells,
                        const PairView& view, FlowRates& rates) {
  rates.resize(cells.order.size());
#if defined(__x86_64__) && defined(SOLIDUS_SPH_AVX2)
  if (flow_rates_use_avx2()) return compute_flow_rates_avx2(config, grid, cells, view, rates);
#endif
  if (config.dim == 2)
    by_kernel<2>(config, grid, cells, view, rates);
  else
    by_kernel<3>(config, grid, cells, view, rates);
}

}  // namespace solidus::sph
