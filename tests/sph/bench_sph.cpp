// bench_sph: throughput of the SPH flow solver on the 3D dam break (column a x a x 2a in an
// open tank 4a x a x 2a, a = 0.1 m, the scene of pipelines/benchmarks/pysph_vs_solidus.sh;
// Wendland C2, h = 1.3 dp, c0 = 20 m/s, CFL 0.2, Verlet), at several
// sizes up to one million fluid particles, for 1 and 2 threads. One benchmark iteration is one
// time step (one force evaluation). Counters:
//   particle_steps/s   particles (fluid + boundary) x steps per second
//   fluid_steps/s      fluid particles x steps per second
//   pairs/s            neighbour pairs gathered per second (each pair a particle gathers, once
//                      per force evaluation: i-j and j-i both count; wall particles at rest
//                      gather from the fluid and moving walls only)
//   neighbours         mean pairs per particle and evaluation
//   pairs/cpu_s        pairs per second of process CPU time (all threads): on a shared machine
//                      the wall-clock rates above depend on the load, this one much less
// Arguments: /<column cells a/dp>/<threads>/<neighbour-grid cells per support: 1 = cells of
// side 2h (the default), 2 = side h>. The first steps of the release are timed (after
// 2 warm-up steps), when the column has barely moved.
//
// Heat conduction (seed Eq. 8) on the same dam break, every particle conducting (k = 30 W/(m K),
// the column 60 K hotter than the tank), the pair loop alone (no step): BM_HeatOnly3D/<a/dp>/<threads>
// times compute_heat_rates(), BM_FlowAndHeat3D/<a/dp>/<threads>/<fused> the flow and heat of one
// evaluation in one pass (fused = 1, compute_flow_and_heat_rates()) or in two (0:
// compute_flow_rates() then compute_heat_rates()). pairs/s there counts each particle's pairs
// within the support once per evaluation (in two passes both terms take them: still once).
//
// Two reference kernels say what the machine itself gives a second thread, so that the dam
// break's 2-thread ratio can be read against them (docs/performance.md, "Why two threads give
// less than 2x"): BM_MachineFma/<threads> (independent multiply-add chains in registers, no
// memory traffic: flop/s) and BM_MachineStream/<MiB per array>/<threads> (a = 0.999 a + b over
// two float arrays: bytes/s, 3 per element and float).
// Run: build-*/tests/sph/bench_sph --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>
#include <omp.h>

#include <ctime>
#include <map>
#include <memory>
#include <vector>

#include "sph/sph_stage.hpp"

using namespace solidus::sph;

namespace {

SphOptions dam_break_3d(int cells) {
  const double a = 0.1, dp = a / cells;
  SphOptions o;
  o.dimension = 3;
  o.dp = dp;
  o.h_factor = 1.3;
  o.fluid_blocks = {"0 0 0 0.1 0.1 0.2"};
  o.boundary_tanks = {"0 0 0 0.4 0.1 0.2"};
  o.rho_ref = 1000.0;
  o.sound_speed = 20.0;
  o.alpha = 0.1;
  return o;
}

void BM_DamBreak3D(benchmark::State& state) {
  const int cells = int(state.range(0));
  const int threads = int(state.range(1));
  omp_set_num_threads(threads);
  SphOptions options = dam_break_3d(cells);
  options.cells_per_support = int(state.range(2));
  SphSetup setup = setup_from(options);
  const std::size_t fluid = setup.particles.fluid_count();
  FlowSolver solver(std::move(setup.settings), std::move(setup.particles));
  StepReport r;
  for (int i = 0; i < 2; ++i) solver.advance(r);
  std::int64_t pairs = 0, steps = 0;
  const std::clock_t cpu0 = std::clock();
  for (auto _ : state) {
    auto bad = solver.advance(r);
    if (bad) {
      state.SkipWithError(bad->message.c_str());
      break;
    }
    pairs += r.pairs;
    ++steps;
  }
  const double cpu_s = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
  const double n = double(solver.particles().size());
  state.counters["pairs/cpu_s"] = cpu_s > 0 ? double(pairs) / cpu_s : 0.0;
  state.counters["particle_steps/cpu_s"] = cpu_s > 0 ? n * double(steps) / cpu_s : 0.0;
  state.counters["particles"] = n;
  state.counters["fluid"] = double(fluid);
  state.counters["particle_steps/s"] = benchmark::Counter(n * double(steps), benchmark::Counter::kIsRate);
  state.counters["fluid_steps/s"] = benchmark::Counter(double(fluid) * double(steps), benchmark::Counter::kIsRate);
  state.counters["pairs/s"] = benchmark::Counter(double(pairs), benchmark::Counter::kIsRate);
  state.counters["neighbours"] = steps ? double(pairs) / (double(steps) * n) : 0.0;
}

// The solver's float view of the dam break's initial state, with a temperature and conductivity.
struct HeatScene {
  FlowTermsConfig terms;
  CellList cells;
  PairView view;
  explicit HeatScene(int cells_per_a) {
    SphSetup setup = setup_from(dam_break_3d(cells_per_a));
    terms = setup.settings.terms;
    const ParticleArrays& p = setup.particles;
    const Box& domain = setup.settings.guard.domain;
    cells.build(p, CellGrid(domain, 2.0 * terms.h / terms.cells_per_support, 3));
    view.resize(p.size());
    const TaitEos& eos = setup.settings.eos;
    for (std::size_t k = 0; k < p.size(); ++k) {
      const std::uint32_t m = cells.order[k];
      const bool fluid = p.kind[m] == Kind::fluid;
      view.x[k] = float(p.x[m] - domain.lo[0]), view.y[k] = float(p.y[m] - domain.lo[1]);
      view.z[k] = float(p.z[m] - domain.lo[2]);
      view.rho[k] = float(p.rho[m]), view.mass[k] = float(p.mass[m]);
      view.p_over_rho2[k] = float(eos.pressure(p.rho[m]) / (p.rho[m] * p.rho[m]));
      view.sound_speed[k] = float(eos.sound_speed(p.rho[m]));
      view.fluid[k] = fluid ? 1.0f : 0.0f;
      view.temperature[k] = fluid ? 60.0f : 0.0f;  // above the tank's temperature
      view.conductivity[k] = 30.0f;
    }
  }
};

void heat_counters(benchmark::State& state, std::int64_t pairs, std::clock_t cpu0, std::size_t n) {
  const double cpu_s = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
  state.counters["pairs/cpu_s"] = cpu_s > 0 ? double(pairs) / cpu_s : 0.0;
  state.counters["pairs/s"] = benchmark::Counter(double(pairs), benchmark::Counter::kIsRate);
  state.counters["particles"] = double(n);
}

void BM_HeatOnly3D(benchmark::State& state) {
  omp_set_num_threads(int(state.range(1)));
  HeatScene s(int(state.range(0)));
  HeatRates heat;
  std::int64_t pairs = 0;
  const std::clock_t cpu0 = std::clock();
  for (auto _ : state) pairs += compute_heat_rates(s.terms, s.cells, s.view, heat);
  heat_counters(state, pairs, cpu0, s.cells.order.size());
}

void BM_FlowAndHeat3D(benchmark::State& state) {
  omp_set_num_threads(int(state.range(1)));
  const bool fused = state.range(2) != 0;
  HeatScene s(int(state.range(0)));
  FlowRates flow;
  HeatRates heat;
  Movers movers;
  std::int64_t pairs = 0;
  const std::clock_t cpu0 = std::clock();
  for (auto _ : state) {
    if (fused) {
      compute_flow_and_heat_rates(s.terms, s.cells, s.view, flow, heat, movers);
    } else {
      compute_flow_rates(s.terms, s.cells, s.view, flow, movers);
      compute_heat_rates(s.terms, s.cells, s.view, heat);
    }
    // Every particle conducts, so it gathers whole rows: the pairs within its support, counted by
    // the heat pass (two passes) or the one pass.
    for (const std::int32_t c : fused ? flow.neighbours : heat.neighbours) pairs += c;
  }
  heat_counters(state, pairs, cpu0, s.cells.order.size());
}

void BM_MachineFma(benchmark::State& state) {
  const int threads = int(state.range(0));
  constexpr int chains = 8, rounds = 1 << 20;
  using V = float __attribute__((vector_size(16)));  // 4 lanes in every build of this file
  float sink = 0.0f;
  for (auto _ : state) {
#pragma omp parallel num_threads(threads) reduction(+ : sink)
    {
      V a[chains];
      for (int k = 0; k < chains; ++k) a[k] = V{} + (1.0f + 1e-3f * float(k + omp_get_thread_num()));
      for (int r = 0; r < rounds; ++r)
        for (int k = 0; k < chains; ++k) a[k] = a[k] * 0.999999f + 1e-7f;
      for (int k = 0; k < chains; ++k) sink += a[k][0] + a[k][1] + a[k][2] + a[k][3];
    }
  }
  benchmark::DoNotOptimize(sink);
  state.counters["flop/s"] = benchmark::Counter(2.0 * 4 * chains * double(rounds) * threads * double(state.iterations()),
                                                benchmark::Counter::kIsRate);
}

void BM_MachineStream(benchmark::State& state) {
  const std::size_t n = std::size_t(state.range(0)) << 18;  // MiB of floats
  const int threads = int(state.range(1));
  std::vector<float> a(n, 1.0f), b(n, 2.0f);
  for (auto _ : state) {
#pragma omp parallel for num_threads(threads) schedule(static)
    for (std::size_t i = 0; i < n; ++i) a[i] = a[i] * 0.999f + b[i];
    benchmark::DoNotOptimize(a.data());
  }
  state.counters["bytes/s"] = benchmark::Counter(3.0 * 4.0 * double(n) * double(state.iterations()),
                                                 benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(BM_MachineFma)->Arg(1)->Arg(2)->UseRealTime()->MinTime(1.0);
BENCHMARK(BM_MachineStream)->ArgsProduct({{4, 64, 512}, {1, 2}})->UseRealTime()->MinTime(1.0);

// a/dp = 20, 40, 63, 79: about 16 k, 128 k, 500 k and 1 M fluid particles.
BENCHMARK(BM_DamBreak3D)
    ->ArgsProduct({{20, 40, 63, 79}, {1, 2}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

BENCHMARK(BM_HeatOnly3D)->ArgsProduct({{20, 40}, {1, 2}})->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);
BENCHMARK(BM_FlowAndHeat3D)
    ->ArgsProduct({{20, 40}, {1, 2}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(1.0);

BENCHMARK_MAIN();
