// Voxelising particle sets with the porosity stage: a 100^3 simple cubic lattice (1e6
// particles, h = 1.3 dp) at voxel sizes dp and dp/2, and the whole extraction (kernel sums,
// envelope closing, segmentation). Figures in docs/performance.md ("Porosity"). Run:
//   build/tests/pores/bench_pores --benchmark_min_time=0.01 --benchmark_repetitions=2
#include <benchmark/benchmark.h>

#include "pores/porosity.hpp"
#include "pores/voxelize.hpp"
#include "synthetic.hpp"

namespace {

using namespace solidus::pores;

const solidus::particles::ParticleSet& cube(long n) {
  static std::map<long, solidus::particles::ParticleSet> sets;
  auto it = sets.find(n);
  if (it == sets.end()) {
    synthetic::LatticeSpec s;
    s.dp = 1e-3;
    s.box_size = Eigen::Vector3d::Constant(double(n) * s.dp);
    s.voids = {{Eigen::Vector3d::Constant(0.5 * double(n) * s.dp), 0.1 * double(n) * s.dp}};
    it = sets.emplace(n, synthetic::make_lattice(s)).first;
  }
  return it->second;
}

// range(0): lattice points per edge; range(1): dp / voxel size.
void BM_Voxelize(benchmark::State& state) {
  const auto& p = cube(state.range(0));
  VoxelizeOptions o;
  o.voxel_size = 1e-3 / double(state.range(1));
  std::size_t voxels = 0;
  for (auto _ : state) {
    const KernelFields f = voxelize(p, nullptr, o);
    voxels = f.box.count();
    benchmark::DoNotOptimize(f.volume_fraction.data());
  }
  state.counters["particles"] = double(p.size());
  state.counters["voxels"] = double(voxels);
  state.counters["particles/s"] = benchmark::Counter(double(p.size()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Voxelize)->Args({100, 1})->Args({100, 2})->Args({50, 2})->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ExtractPorosity(benchmark::State& state) {
  const auto& p = cube(state.range(0));
  ExtractOptions o;
  o.voxel_size = 1e-3 / double(state.range(1));
  std::size_t pores = 0;
  for (auto _ : state) {
    const PorosityResult r = extract_porosity(p, nullptr, nullptr, o);
    pores = r.pores.size();
    benchmark::DoNotOptimize(r.total_porosity_percent);
  }
  state.counters["particles"] = double(p.size());
  state.counters["pores"] = double(pores);
}
BENCHMARK(BM_ExtractPorosity)->Args({100, 1})->Args({100, 2})->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
