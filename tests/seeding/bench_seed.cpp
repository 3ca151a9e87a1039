// Seeding one million particles into the Gleeble specimen (10 mm x 125 mm cylinder mesh, the
// whole volume, simple cubic lattice) and the parts of that run: building the spatial index,
// seeding, and the FE integrals of the mass/enthalpy check. Figures in docs/performance.md ("Seeding").
#include <benchmark/benchmark.h>

#include <cmath>

#include "materials/material.hpp"
#include "meshing/generators.hpp"
#include "seeding/region_integrals.hpp"
#include "seeding/seeder.hpp"
#include "seeding/tet_locator.hpp"

using namespace solidus;
using namespace solidus::seeding;

namespace {

struct Specimen {
  mesh::TetMesh mesh;
  std::vector<double> t;
  materials::Material material = materials::load_material(SOLIDUS_C45_FILE);
  std::unique_ptr<materials::EnthalpyRelation> enthalpy = material.enthalpy(materials::EnthalpyModel::tabulated);
  Specimen() {
    meshing::CylinderSpec cs;  // 10 mm x 125 mm, 1 mm elements
    mesh = meshing::make_cylinder(cs);
    for (const auto& x : mesh.nodes) {
      const double r2 = x.x() * x.x() + x.y() * x.y(), dz = x.z() - 0.0625;
      t.push_back(273.15 + 1421.5 - 41.5 * r2 / 25e-6 - 2.0e4 * dz * dz);
    }
  }
  double volume() const {
    double v = 0.0;
    for (std::size_t e = 0; e < mesh.tets.size(); ++e) v += mesh::tet_volume(mesh, e);
    return v;
  }
  SeedSpec whole(double particles) const {
    SeedSpec s;
    s.spacing = std::cbrt(volume() / particles);
    s.region.kind = RegionKind::whole;
    return s;
  }
};

const Specimen& specimen() {
  static const Specimen s;
  return s;
}

void BM_LocatorBuild(benchmark::State& state) {
  const auto& s = specimen();
  double per_cell = 0.0;
  for (auto _ : state) {
    TetLocator locator(s.mesh);
    per_cell = locator.mean_tets_per_cell();
    benchmark::DoNotOptimize(per_cell);
  }
  state.counters["tets"] = double(s.mesh.tets.size());
  state.counters["tets_per_cell"] = per_cell;
}

void BM_SeedWholeSpecimen(benchmark::State& state) {
  const auto& s = specimen();
  const SeedSpec spec = s.whole(double(state.range(0)));
  std::size_t n = 0;
  for (auto _ : state) {
    const TetLocator locator(s.mesh);  // part of every real run
    const auto r = seed_particles(locator, s.t, s.material, *s.enthalpy, spec);
    n = r.particles.size();
    benchmark::DoNotOptimize(r.particles.mass.data());
  }
  state.counters["particles"] = double(n);
  state.counters["dp_mm"] = spec.spacing * 1e3;
  state.counters["particles_per_s"] = benchmark::Counter(double(n), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_FeIntegralsThresholdRegion(benchmark::State& state) {
  const auto& s = specimen();
  RegionSpec r;
  r.kind = RegionKind::threshold;
  r.threshold = s.material.solidus - 20.0;
  const Region region(r);
  for (auto _ : state) {
    const auto fe = integrate_region(s.mesh, s.t, region, s.material, *s.enthalpy);
    benchmark::DoNotOptimize(fe.mass);
  }
}

}  // namespace

BENCHMARK(BM_LocatorBuild)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SeedWholeSpecimen)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FeIntegralsThresholdRegion)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
