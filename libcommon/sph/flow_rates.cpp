#include "sph/flow_rates.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "sph/pair_terms/entry_points.hpp"

namespace solidus::sph {

void PairView::resize(std::size_t n) {
  // Padded past the last particle: the pair loop's last block of a row may read up to
  // padding - 1 entries beyond it (masked off). Finite values there keep masked lanes finite.
  for (auto* a : {&x, &y, &z, &vx, &vy, &vz, &p_over_rho2, &mass, &sound_speed, &fluid, &nu, &temperature,
                  &conductivity})
    a->resize(n + padding, 0.0f);
  rho.resize(n + padding, 1.0f);
  gathers.resize(n, 1);
  halo.resize(n, 0);
}

void FlowRates::resize(std::size_t n) {
  for (auto* a : {&ax, &ay, &az, &drho, &visc_max}) a->resize(n);
  neighbours.resize(n);
}

void HeatRates::resize(std::size_t n) {
  dh_dt.resize(n);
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
    view.sound_speed[q] = all.sound_speed[k], view.fluid[q] = all.fluid[k], view.nu[q] = all.nu[k];
    view.temperature[q] = all.temperature[k], view.conductivity[q] = all.conductivity[k];
  }
}

namespace {

// Calls `call.template operator()<B>()` for the build B that `b` names, after checking that this
// processor runs it and that the view covers the cell list.
template <class Call>
void in_build(PairLoopBuild b, const CellList& cells, const PairView& view, Call&& call) {
  if (!pair_loop_build_supported(b))
    throw InputError("pair loop: the " + to_string(b) + " build does not run on this processor");
  if (view.x.size() < cells.order.size() + PairView::padding || view.halo.size() < cells.order.size())
    throw RunError("pair loop: the particle view holds fewer entries than the cell list needs");
#if defined(__x86_64__) && defined(SOLIDUS_SPH_X86_BUILDS)
  if (b == PairLoopBuild::avx512) return call.template operator()<PairLoopBuild::avx512>();
  if (b == PairLoopBuild::avx2) return call.template operator()<PairLoopBuild::avx2>();
#endif
  call.template operator()<PairLoopBuild::baseline>();
}

// The Morris term is listed only when some particle has a viscosity.
bool some_viscosity(const CellList& cells, const PairView& view) {
  const auto end = view.nu.begin() + std::ptrdiff_t(cells.order.size());
  return std::any_of(view.nu.begin(), end, [](float nu) { return nu > 0.0f; });
}

}  // namespace

void compute_flow_rates(const FlowTermsConfig& config, const CellList& cells, const PairView& view,
                        FlowRates& rates, Movers& movers) {
  in_build(config.build, cells, view, [&]<PairLoopBuild B>() {
    rates.resize(cells.order.size());
    movers.build(cells, view);
    flow_rates_in<B>(config, some_viscosity(cells, view), cells, view, movers, rates);
  });
}

std::int64_t compute_heat_rates(const PairLoopConfig& config, const CellList& cells, const PairView& view,
                                HeatRates& heat) {
  in_build(config.build, cells, view, [&]<PairLoopBuild B>() {
    heat.resize(cells.order.size());
    heat_rates_in<B>(config, cells, view, heat);
  });
  std::int64_t pairs = 0;
  for (const std::int32_t c : heat.neighbours) pairs += c;
  return pairs;
}

void compute_flow_and_heat_rates(const FlowTermsConfig& config, const CellList& cells, const PairView& view,
                                 FlowRates& rates, HeatRates& heat, Movers& movers, bool at_rest_from_movers) {
  in_build(config.build, cells, view, [&]<PairLoopBuild B>() {
    rates.resize(cells.order.size());
    heat.resize(cells.order.size());
    movers.build(cells, view);
    flow_and_heat_rates_in<B>(config, some_viscosity(cells, view), cells, view, movers, rates, heat, at_rest_from_movers);
  });
}

}  // namespace solidus::sph
