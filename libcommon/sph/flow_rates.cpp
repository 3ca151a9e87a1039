#include "sph/flow_rates.hpp"

#include "core/error.hpp"

#define SOLIDUS_SPH_LANES 4
#include "sph/flow_rates_impl.hpp"

namespace solidus::sph {

void PairView::resize(std::size_t n) {
  // Padded past the last particle: the pair loop's last block of a row may read up to
  // padding - 1 entries beyond it (masked off). Finite values there keep masked lanes finite.
  for (auto* a : {&x, &y, &z, &vx, &vy, &vz, &p_over_rho2, &mass, &sound_speed, &fluid})
    a->resize(n + padding, 0.0f);
  rho.resize(n + padding, 1.0f);
  gathers.resize(n, 1);
}

void FlowRates::resize(std::size_t n) {
  for (auto* a : {&ax, &ay, &az, &drho, &visc_max}) a->resize(n);
  neighbours.resize(n);
}


std::string to_string(PairLoopBuild b) {
  switch (b) {
    case PairLoopBuild::baseline: return "baseline";
    case PairLoopBuild::avx2: return "avx2";
    case PairLoopBuild::avx512: return "avx512";
  }
  return "?";
}

bool pair_loop_build_supported(PairLoopBuild b) {
  switch (b) {
    case PairLoopBuild::baseline: return true;
#if defined(__x86_64__) && defined(SOLIDUS_SPH_X86_BUILDS)
    case PairLoopBuild::avx2: return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case PairLoopBuild::avx512:
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
             __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512bw") &&
             __builtin_cpu_supports("fma");
#endif
    default: return false;
  }
}

PairLoopBuild pair_loop_build() {
  static const PairLoopBuild widest = pair_loop_build_supported(PairLoopBuild::avx512) ? PairLoopBuild::avx512
                                      : pair_loop_build_supported(PairLoopBuild::avx2) ? PairLoopBuild::avx2
                                                                                       : PairLoopBuild::baseline;
  return widest;
}

PairLoopBuild pair_loop_build_from_string(const std::string& s) {
  PairLoopBuild b;
  if (s == "auto") return pair_loop_build();
  if (s == "baseline")
    b = PairLoopBuild::baseline;
  else if (s == "avx2")
    b = PairLoopBuild::avx2;
  else if (s == "avx512")
    b = PairLoopBuild::avx512;
  else
    throw InputError("--pair-loop: '" + s + "' is not one of auto, baseline, avx2, avx512");
  if (!pair_loop_build_supported(b))
    throw InputError("--pair-loop: this processor cannot run the " + s + " build (the widest it runs is " +
                     to_string(pair_loop_build()) + ")");
  return b;
}

void Movers::build(const CellList& cells, const PairView& all) {
  // One pass in cell order: the movers keep the order of the cell list, cell by cell.
  const std::size_t nc = cells.cell_count();
  start.resize(nc + 1);
  from.clear();
  for (std::size_t c = 0; c < nc; ++c) {
    start[c] = std::uint32_t(from.size());
    for (std::uint32_t k = cells.start[c]; k < cells.start[c + 1]; ++k)
      if (all.moves(k)) from.push_back(k);
  }
  start[nc] = std::uint32_t(from.size());
  // Everyone moves (no wall at rest gathers from the movers): no copy is needed.
  const std::size_t m = from.size() == cells.order.size() ? 0 : from.size();
  view.resize(m);
#pragma omp parallel for schedule(static)
  for (std::size_t q = 0; q < m; ++q) {
    const std::uint32_t k = from[q];
    view.x[q] = all.x[k], view.y[q] = all.y[k], view.z[q] = all.z[k];
    view.vx[q] = all.vx[k], view.vy[q] = all.vy[k], view.vz[q] = all.vz[k];
    view.rho[q] = all.rho[k], view.p_over_rho2[q] = all.p_over_rho2[k], view.mass[q] = all.mass[k];
    view.sound_speed[q] = all.sound_speed[k], view.fluid[q] = all.fluid[k];
  }
}

void compute_flow_rates(const FlowTermsConfig& config, const CellList& cells, const PairView& view,
                        FlowRates& rates, Movers& movers) {
  const PairLoopBuild build = config.build;
  if (!pair_loop_build_supported(build))
    throw InputError("pair loop: the " + to_string(build) + " build does not run on this processor");
  if (view.x.size() < cells.order.size() + PairView::padding)
    throw RunError("pair loop: the particle view holds fewer entries than the cell list needs");
  rates.resize(cells.order.size());
  movers.build(cells, view);
#if defined(__x86_64__) && defined(SOLIDUS_SPH_X86_BUILDS)
  if (build == PairLoopBuild::avx512) return compute_flow_rates_avx512(config, cells, view, movers, rates);
  if (build == PairLoopBuild::avx2) return compute_flow_rates_avx2(config, cells, view, movers, rates);
#endif
  compute_in_this_build(config, cells, view, movers, rates);
}

}  // namespace solidus::sph
