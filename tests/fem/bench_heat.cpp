// Wall time of the heating stage per time step and per node for three mesh sizes: the first
// 10 s of the Gleeble programme (20 degC/s ramp, dt 0.2 s, 50 steps) on the C45 cylinder with
// the stage's default losses and controller. Counters: us_per_step, ns_per_step_node.
//   bench_heat --benchmark_repetitions=3
#include <benchmark/benchmark.h>

#include "fem/heating_stage.hpp"
#include "meshing/generators.hpp"

using namespace solidus;

static void BM_HeatingSteps(benchmark::State& state) {
  meshing::CylinderSpec spec;
  spec.element_size = 1e-6 * static_cast<double>(state.range(0));
  spec.grips = {{"grip_low", 0.0, 0.040}, {"grip_high", 0.085, 0.040}};
  const auto mesh = meshing::make_cylinder(spec);
  const auto mat = materials::load_material(SOLIDUS_C45_FILE);
  const auto rel = mat.enthalpy(materials::EnthalpyModel::tabulated);
  fem::HeatStageOptions o;
  o.programme = "ramp 20 220";
  const auto settings = fem::heating_settings(o);
  std::int64_t steps = 0;
  for (auto _ : state) {
    fem::HeatingSimulation sim(mesh, mat, *rel, settings);
    while (!sim.finished()) sim.advance();
    steps += sim.step_count();
  }
  state.counters["nodes"] = static_cast<double>(mesh.node_count());
  state.counters["us_per_step"] =
      benchmark::Counter(static_cast<double>(steps) * 1e-6, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["ns_per_step_node"] = benchmark::Counter(static_cast<double>(steps * mesh.node_count()) * 1e-9,
                                                          benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
// Element sizes in micrometres: R/3, R/4, R/5 (the default, 1 mm).
BENCHMARK(BM_HeatingSteps)->Arg(1667)->Arg(1250)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(1);

BENCHMARK_MAIN();
