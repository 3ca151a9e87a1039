// Verification of the porosity stage against synthetic particle sets whose voids are known
// exactly (spheres cut out of a lattice): every void found, volumes and centroids against the
// analytic spheres, no pores in a dense lattice, open voids rejected, and the .vdb read back by
// OpenVDB and by Debian's vdb_print.
#include <gtest/gtest.h>
#include <omp.h>
#include <openvdb/openvdb.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

#include "core/error.hpp"
#include "core/sha256.hpp"
#include "io/checkpoint.hpp"
#include "pores/pore_closure.hpp"
#include "pores/pores_stage.hpp"
#include "pores/porosity.hpp"
#include "solidification/solidification_history.hpp"
#include "synthetic.hpp"

namespace {

using namespace solidus;
using namespace solidus::pores;
using namespace solidus::solidification;
using synthetic::LatticeSpec;
using synthetic::make_lattice;

constexpr double dp = 1e-3;

double sphere_volume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }

// The pore whose centroid is nearest to x.
const Pore& nearest(const PorosityResult& r, const Eigen::Vector3d& x) {
  const Pore* best = &r.pores.front();
  for (const Pore& p : r.pores)
    if ((p.centroid - x).norm() < (best->centroid - x).norm()) best = &p;
  return *best;
}

// One scratch folder per test process (ctest runs the tests as parallel processes), removed
// when the process ends.
std::filesystem::path scratch_dir() {
  static const auto dir = std::filesystem::temp_directory_path() /
                          ("solidus-pores-tests-" + std::to_string(::getpid()));
  return dir;
}
std::filesystem::path scratch(const std::string& name) {
  std::filesystem::create_directories(scratch_dir());
  return scratch_dir() / name;
}
struct RemoveScratch : ::testing::Environment {
  void TearDown() override { std::filesystem::remove_all(scratch_dir()); }
};
const auto* const remove_scratch = ::testing::AddGlobalTestEnvironment(new RemoveScratch);

TEST(Porosity, DenseCylinderHasNoPores) {
  LatticeSpec s;
  s.dp = dp;
  s.radius = 12 * dp;
  s.length = 30 * dp;
  const auto p = make_lattice(s);
  const PorosityResult r = extract_porosity(p, nullptr, nullptr, {});
  EXPECT_TRUE(r.pores.empty());
  EXPECT_EQ(r.total_porosity_percent, 0.0);
  // Kernel summation on a lattice is 1 to within a fraction of a percent (away from the free
  // surface, where the kernel is truncated).
  EXPECT_LT(r.core_void_fraction, 0.005);
  // The closed cloud's volume against the lattice's own volume (one dp^3 per particle).
  const double lattice_volume = double(p.size()) * dp * dp * dp;
  std::printf("dense cylinder: %zu particles, envelope %.4g m^3 vs lattice %.4g m^3 (%+.2f %%), "
              "mean void fraction %.3g %% (envelope), %.3g %% (core)\n",
              p.size(), r.envelope_volume, lattice_volume,
              100.0 * (r.envelope_volume / lattice_volume - 1.0), 100.0 * r.mean_void_fraction,
              100.0 * r.core_void_fraction);
  EXPECT_NEAR(r.envelope_volume / lattice_volume, 1.0, 1e-12) << "no pores: the envelope is the particles' volume";
  EXPECT_NEAR(r.envelope_voxel_volume / lattice_volume, 1.0, 0.03);
}

// The porosity's denominator must not depend on where the voxel grid falls: on a 30^3 lattice
// with a central void (R = 5 dp, 552 particles removed) the closed cloud's voxel count swings
// by 5 % between two voxel sizes one ulp apart; the envelope (particle volume + pores) does not.
TEST(Porosity, EnvelopeDoesNotDependOnTheGridPlacement) {
  LatticeSpec s;
  s.dp = dp;
  s.box_size = Eigen::Vector3d(30, 30, 30) * dp;
  s.voids = {{Eigen::Vector3d(15, 15, 15) * dp, 5.0 * dp}};
  const auto p = make_lattice(s);
  ASSERT_EQ(p.size(), 27000u - 552u);
  ExtractOptions a, b;
  a.voxel_size = 0.5 * dp;
  b.voxel_size = std::nextafter(0.5 * dp, 0.0);
  const PorosityResult ra = extract_porosity(p, nullptr, nullptr, a);
  const PorosityResult rb = extract_porosity(p, nullptr, nullptr, b);
  std::printf("envelope %.6g / %.6g mm^3 (voxel count %.6g / %.6g mm^3), porosity %.5g / %.5g %% (lattice 2.0444 %%)\n",
              ra.envelope_volume * 1e9, rb.envelope_volume * 1e9, ra.envelope_voxel_volume * 1e9,
              rb.envelope_voxel_volume * 1e9, ra.total_porosity_percent, rb.total_porosity_percent);
  // The set-up does show the grid's effect (else this test would check nothing).
  EXPECT_GT(std::abs(ra.envelope_voxel_volume / rb.envelope_voxel_volume - 1.0), 0.01);
  EXPECT_NEAR(ra.envelope_volume / rb.envelope_volume, 1.0, 1e-9);
  EXPECT_NEAR(ra.total_porosity_percent / rb.total_porosity_percent, 1.0, 1e-9);
  const double particle_volume = double(p.size()) * dp * dp * dp;
  EXPECT_NEAR(ra.envelope_volume, particle_volume + ra.pore_volume, 1e-12 * particle_volume);
  EXPECT_NEAR(ra.total_porosity_percent, 100.0 * 552.0 / 27000.0, 0.01);
}

TEST(Porosity, SphericalVoidsFoundWithVolumeAndCentroid) {
  LatticeSpec s;
  s.dp = dp;
  s.radius = 20 * dp;
  s.length = 48 * dp;
  s.voids = {{Eigen::Vector3d(-8.25, 0.3, 12.2) * dp, 3.0 * dp},
             {Eigen::Vector3d(6.1, 5.8, 24.35) * dp, 4.5 * dp},
             {Eigen::Vector3d(0.2, -7.3, 36.15) * dp, 6.0 * dp},
             // Cut through the lateral surface: a dent open to the outside, not a pore.
             {Eigen::Vector3d(0.1, 19.5, 12.0) * dp, 5.0 * dp}};
  const auto p = make_lattice(s);
  const PorosityResult r = extract_porosity(p, nullptr, nullptr, {});
  ASSERT_EQ(r.pores.size(), 3u) << "every enclosed void, no more, no fewer";
  EXPECT_GE(r.rejected_open_voids, 1);
  const double voxel = r.fields.box.voxel_size;
  for (int v = 0; v < 3; ++v) {
    const auto& sv = s.voids[v];
    const Pore& pore = nearest(r, sv.centre);
    const double exact = sphere_volume(sv.radius);
    const double dv = pore.volume / exact - 1.0;
    const double dc = (pore.centroid - sv.centre).norm();
    std::printf("void r = %.1f dp: volume %.4g m^3 vs %.4g m^3 (%+.2f %%; voxel count %+.2f %%), "
                "centroid off by %.3f voxel, d_eq %.3f dp\n",
                sv.radius / dp, pore.volume, exact, 100.0 * dv, 100.0 * (pore.voxel_volume / exact - 1.0),
                dc / voxel, pore.equivalent_diameter / dp);
    EXPECT_LT(std::abs(dv), 0.10) << "void of radius " << sv.radius / dp << " dp";
    EXPECT_LT(dc, voxel) << "void of radius " << sv.radius / dp << " dp";
    EXPECT_NEAR(pore.equivalent_diameter, std::cbrt(6.0 * pore.volume / std::numbers::pi), 1e-12);
    for (int d = 0; d < 3; ++d) {
      EXPECT_NEAR(pore.bbox_min[d], sv.centre[d] - sv.radius, 2 * voxel);
      EXPECT_NEAR(pore.bbox_max[d], sv.centre[d] + sv.radius, 2 * voxel);
    }
  }
  // Pore ids by decreasing volume; the porosity is their total over the envelope.
  EXPECT_GT(r.pores[0].volume, r.pores[1].volume);
  EXPECT_GT(r.pores[1].volume, r.pores[2].volume);
  EXPECT_NEAR(r.total_porosity_percent, 100.0 * r.pore_volume / r.envelope_volume, 1e-12);
}

TEST(Porosity, VoidWithChannelToOutsideIsNotAPore) {
  LatticeSpec s;
  s.dp = dp;
  s.radius = 12 * dp;
  s.length = 24 * dp;
  s.voids = {{Eigen::Vector3d(0.2, 0.1, 12.3) * dp, 5.0 * dp}};
  {
    const PorosityResult closed = extract_porosity(make_lattice(s), nullptr, nullptr, {});
    ASSERT_EQ(closed.pores.size(), 1u) << "control: the same void without its channel";
  }
  // A channel of radius 3 dp (wider than the 2 dp closing radius) from the void to the surface.
  s.channels = {{Eigen::Vector3d(0.2, 0.1, 12.3) * dp, 3.0 * dp}};
  const PorosityResult open = extract_porosity(make_lattice(s), nullptr, nullptr, {});
  EXPECT_TRUE(open.pores.empty());
  EXPECT_GE(open.rejected_open_voids, 1);
  EXPECT_EQ(open.total_porosity_percent, 0.0);
}

TEST(Porosity, InterpolatedFieldsReproduceLinearTemperatureAndConstantDensity) {
  LatticeSpec s;
  s.dp = dp;
  s.radius = 10 * dp;
  s.length = 20 * dp;
  s.t0 = 1700.0;
  s.gradient = {2000.0, -1000.0, 500.0};  // K/m
  const auto p = make_lattice(s);
  std::vector<double> fs(p.size());
  for (std::size_t j = 0; j < p.size(); ++j) fs[j] = std::clamp((1750.0 - p.temperature[j]) / 50.0, 0.0, 1.0);
  const PorosityResult r = extract_porosity(p, nullptr, &fs, {});
  const auto& f = r.fields;
  double worst_t = 0.0, worst_rho = 0.0;
  std::size_t checked = 0;
  // Interior voxels (farther than the kernel support from the surface): Shepard
  // interpolation of a linear field on a symmetric lattice neighbourhood is exact.
  for (std::int64_t k = 0; k < f.box.dims[2]; ++k)
    for (std::int64_t j = 0; j < f.box.dims[1]; ++j)
      for (std::int64_t i = 0; i < f.box.dims[0]; ++i) {
        const Eigen::Vector3d x = f.box.centre(i, j, k);
        const double rr = std::hypot(x.x(), x.y());
        if (rr > s.radius - 3 * dp || x.z() < 3 * dp || x.z() > s.length - 3 * dp) continue;
        const std::size_t c = f.box.index(i, j, k);
        worst_t = std::max(worst_t, std::abs(f.temperature[c] - (s.t0 + s.gradient.dot(x))));
        worst_rho = std::max(worst_rho, std::abs(f.density[c] - s.density));
        ++checked;
      }
  std::printf("linear T: %zu interior voxels, max |T - T_exact| = %.3g K over a range of %.3g K\n",
              checked, worst_t, s.gradient.norm() * 2 * s.radius);
  ASSERT_GT(checked, 1000u);
  EXPECT_LT(worst_t, 1e-3);     // float storage of ~1700 K resolves ~1e-4 K
  EXPECT_LT(worst_rho, 1e-2);   // kg/m^3, float storage of 7000
  ASSERT_EQ(f.solid_fraction.size(), f.box.count());
}

// A box mesh (8 nodes, 12 outward triangles, 5 tets): only the boundary faces matter here.
mesh::TetMesh box_mesh(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  mesh::TetMesh m;
  for (int c = 0; c < 8; ++c)
    m.nodes.emplace_back(c & 1 ? hi.x() : lo.x(), c & 2 ? hi.y() : lo.y(), c & 4 ? hi.z() : lo.z());
  m.tets = {{0, 1, 3, 5}, {0, 3, 2, 6}, {0, 4, 5, 6}, {3, 6, 5, 7}, {0, 3, 6, 5}};  // positive volumes
  m.faces = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
             {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  m.face_tags.assign(12, 0);
  m.tag_names = {"surface"};
  return m;
}

TEST(Porosity, MeshSurfaceBoundsTheEnvelope) {
  LatticeSpec s;
  s.dp = dp;
  s.box_size = Eigen::Vector3d(30, 30, 30) * dp;
  s.voids = {{Eigen::Vector3d(15.2, 14.9, 12.1) * dp, 5.0 * dp}};
  const auto p = make_lattice(s);
  // The specimen ends at z = 22 dp although particles fill up to 30 dp.
  const auto m = box_mesh({0, 0, 0}, Eigen::Vector3d(30, 30, 22) * dp);
  const PorosityResult r = extract_porosity(p, &m, nullptr, {});
  EXPECT_EQ(r.envelope_source, EnvelopeSource::mesh);
  const double v = 30.0 * 30.0 * 22.0 * dp * dp * dp;
  EXPECT_NEAR(r.envelope_volume / v, 1.0, 1e-12) << "the specimen volume is the mesh's";
  double region = 0;
  for (auto b : r.particle_region) region += b;
  region *= std::pow(r.fields.box.voxel_size, 3);
  std::printf("particle region inside the mesh: %.5g m^3 (%+.2f %% of the mesh box)\n", region, 100.0 * (region / v - 1.0));
  EXPECT_NEAR(region / v, 1.0, 0.03);
  ASSERT_EQ(r.pores.size(), 1u);
  EXPECT_NEAR(r.pores[0].volume / sphere_volume(5.0 * dp), 1.0, 0.10);
}

TEST(Porosity, MeshWithoutParticlesIsDenseFeSolid) {
  // The hybrid case: particles only in the middle of a larger mesh (the seeded melt).
  LatticeSpec s;
  s.dp = dp;
  s.box_size = Eigen::Vector3d(20, 20, 20) * dp;
  s.voids = {{Eigen::Vector3d(10.2, 9.9, 10.1) * dp, 4.0 * dp}};
  particles::ParticleSet p = make_lattice(s);
  for (std::size_t j = 0; j < p.size(); ++j) p.z[j] += 10 * dp;  // particles at z in [10, 30] dp
  const auto m = box_mesh(Eigen::Vector3d(-10, -10, 0) * dp, Eigen::Vector3d(30, 30, 40) * dp);
  const PorosityResult r = extract_porosity(p, &m, nullptr, {});
  const double v = 40.0 * 40.0 * 40.0 * dp * dp * dp;
  EXPECT_NEAR(r.envelope_volume / v, 1.0, 1e-12);
  ASSERT_EQ(r.pores.size(), 1u) << "the FE solid around the particles is not void";
  EXPECT_NEAR(r.pores[0].volume / sphere_volume(4.0 * dp), 1.0, 0.10);
  EXPECT_NEAR(r.total_porosity_percent, 100.0 * r.pores[0].volume / v, 1e-9);
  // The FE-only part of the mesh adds no void: the void volume over the specimen equals the
  // void volume of the same particles without a mesh (whose mean is over the envelope's voxels).
  const PorosityResult alone = extract_porosity(p, nullptr, nullptr, {});
  EXPECT_NEAR(r.mean_void_fraction * r.envelope_volume / (alone.mean_void_fraction * alone.envelope_voxel_volume),
              1.0, 1e-9);
}

TEST(Porosity, ResultsDoNotDependOnThreadCount) {
  LatticeSpec s;
  s.dp = dp;
  s.radius = 12 * dp;
  s.length = 24 * dp;
  s.voids = {{Eigen::Vector3d(0.2, 0.1, 12.3) * dp, 4.0 * dp}, {Eigen::Vector3d(5, 5, 5) * dp, 2.5 * dp}};
  s.gradient = {1000.0, 0, 0};
  const auto p = make_lattice(s);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const PorosityResult a = extract_porosity(p, nullptr, nullptr, {});
  omp_set_num_threads(std::max(2, threads));
  const PorosityResult b = extract_porosity(p, nullptr, nullptr, {});
  omp_set_num_threads(threads);
  const auto same = [](const std::vector<float>& x, const std::vector<float>& y) {
    return x.size() == y.size() && std::memcmp(x.data(), y.data(), x.size() * sizeof(float)) == 0;
  };
  EXPECT_TRUE(same(a.fields.volume_fraction, b.fields.volume_fraction));
  EXPECT_TRUE(same(a.fields.temperature, b.fields.temperature));
  EXPECT_EQ(a.envelope, b.envelope);
  EXPECT_EQ(pores_csv(a), pores_csv(b));
}

// --- solidification history: linear cooling T = T0 + G.x - R t, known exactly -----------

struct LinearCooling {
  double solidus = 1412.42 + 273.15;  // K, C45 (cases/materials/c45.csv)
  Eigen::Vector3d gradient{3000.0, 0.0, 4000.0};  // K/m, |G| = 5000 K/m
  double rate = 100.0;                             // K/s
  double t0 = 0.0;                                 // K at x = 0, t = 0
  LatticeSpec lattice;
  LinearCooling() {
    lattice.dp = dp;
    lattice.radius = 8 * dp;
    lattice.length = 16 * dp;
    lattice.voids = {{Eigen::Vector3d(0.2, 0.1, 8.1) * dp, 3.0 * dp}};
    t0 = solidus + 24.0 + 5.0;  // the coldest particle starts 5 K above the solidus
  }
  double temperature(const Eigen::Vector3d& x, double t) const { return t0 + gradient.dot(x) - rate * t; }
  double crossing(const Eigen::Vector3d& x) const { return (t0 + gradient.dot(x) - solidus) / rate; }
  particles::ParticleSet at(double t) const {
    particles::ParticleSet p = make_lattice(lattice);
    for (std::size_t j = 0; j < p.size(); ++j) p.temperature[j] = temperature({p.x[j], p.y[j], p.z[j]}, t);
    return p;
  }
  static constexpr int snapshots = 27;  // t = 0, 0.05, ..., 1.3 s
  static double time(int k) { return 0.05 * k; }
};

TEST(Niyama, LinearCoolingGivesExactCrossingTimesGradientAndNiyama) {
  const LinearCooling lc;
  const particles::ParticleSet last = lc.at(LinearCooling::time(LinearCooling::snapshots - 1));
  SolidusTracker tracker(last, lc.solidus);
  for (int k = 0; k < LinearCooling::snapshots; ++k) tracker.add(LinearCooling::time(k), lc.at(LinearCooling::time(k)));
  const SolidusCrossings& x = tracker.crossings();
  const double g = lc.gradient.norm(), ny = g / std::sqrt(lc.rate);
  double worst_t = 0, worst_g = 0, worst_rate = 0;
  for (std::size_t j = 0; j < last.size(); ++j) {
    const Eigen::Vector3d xj(last.x[j], last.y[j], last.z[j]);
    ASSERT_FALSE(std::isnan(x.time[j])) << "every particle crosses within the series";
    worst_t = std::max(worst_t, std::abs(x.time[j] - lc.crossing(xj)));
    worst_g = std::max(worst_g, std::abs(x.gradient[j] / g - 1.0));
    worst_rate = std::max(worst_rate, std::abs(x.cooling_rate[j] / lc.rate - 1.0));
    EXPECT_NEAR(x.niyama[j] / ny, 1.0, 1e-4);
  }
  std::printf("linear cooling, %zu particles: max |t* - exact| = %.3g s, max rel. error of G %.3g, "
              "of Tdot %.3g; Ny = %.1f K^0.5 s^0.5/m = %.3f (degC min)^0.5/cm\n",
              last.size(), worst_t, worst_g, worst_rate, ny, ny * niyama_si_to_celsius_minute_cm);
  EXPECT_LT(worst_t, 1e-9);
  EXPECT_LT(worst_g, 1e-4);  // renormalised gradient: exact for linear fields, float kernel
  EXPECT_LT(worst_rate, 1e-9);

  // The niyama grid and the pore's closure time.
  ParticleScalars extra{{"niyama", {niyama_unit, x.niyama}}};
  PorosityResult r = extract_porosity(last, nullptr, nullptr, {}, &extra);
  ASSERT_EQ(r.pores.size(), 1u);
  const auto& grid = r.fields.extra.at("niyama").values;
  std::size_t finite = 0;
  for (float v : grid)
    if (!std::isnan(v)) {
      ++finite;
      EXPECT_NEAR(v / ny, 1.0, 1e-4);
    }
  EXPECT_GT(finite, 1000u);
  assign_closure_times(r, last, x.time);
  const Pore& pore = r.pores[0];
  const Eigen::Vector3d c = lc.lattice.voids[0].centre;
  const double radius = lc.lattice.voids[0].radius, support = 2 * 1.3 * dp, voxel = r.fields.box.voxel_size;
  // The wall's last particle to solidify is the hottest one within a kernel support of the
  // pore, so between the pore surface and one support (plus a voxel) beyond it on the hot side.
  std::printf("closure time %.4f s, bracket [%.4f, %.4f] s\n", pore.closure_time,
              lc.crossing(c) + g * (radius - dp) / lc.rate,
              lc.crossing(c) + g * (radius + support + voxel) / lc.rate);
  EXPECT_GE(pore.closure_time, lc.crossing(c) + g * (radius - dp) / lc.rate);
  EXPECT_LE(pore.closure_time, lc.crossing(c) + g * (radius + support + voxel) / lc.rate);
}

TEST(Niyama, StageWritesNiyamaGridAndClosureTimes) {
  const LinearCooling lc;
  const auto input = scratch("cooling.h5");
  {
    io::Header h;
    h.stage = io::Stage::sph;
    h.tool = "synthetic";
    io::CheckpointWriter w(input, h);
    for (int k = 0; k < LinearCooling::snapshots; ++k) {
      io::Snapshot snap;
      snap.step = k;
      snap.time = LinearCooling::time(k);
      snap.particles["melt"] = lc.at(snap.time);
      w.write_snapshot(snap);
    }
    w.commit();
  }
  PoresOptions o;
  o.input = input;
  o.output = scratch("cooling-pores.vdb");
  o.niyama = true;
  EXPECT_THROW(run_pores(o, {}), InputError) << "--niyama without --material";
  o.material = SOLIDUS_C45_MATERIAL;
  const PoresReport rep = run_pores(o, {});
  ASSERT_EQ(rep.result.pores.size(), 1u);
  EXPECT_FALSE(std::isnan(rep.result.pores[0].closure_time));
  openvdb::initialize();
  openvdb::io::File file(rep.vdb.string());
  file.open();
  auto grid = openvdb::gridPtrCast<openvdb::FloatGrid>(file.readGrid("niyama"));
  file.close();
  ASSERT_TRUE(grid);
  EXPECT_EQ(grid->metaValue<std::string>("unit"), niyama_unit);
  const double ny = lc.gradient.norm() / std::sqrt(lc.rate);
  EXPECT_NEAR(grid->tree().getValue(openvdb::Coord(0, 0, 4)) / ny, 1.0, 1e-4);
  io::CheckpointReader summary(rep.summary, {io::Stage::pores});
  EXPECT_NEAR(summary.read_series("pores").column("closure_time")[0], rep.result.pores[0].closure_time, 1e-12);
}

// --- the stage end to end, through files -------------------------------------------------

std::string run_command(const std::string& cmd, int* rc) {
  std::string out;
  FILE* pipe = popen((cmd + " 2>&1").c_str(), "r");
  if (!pipe) return out;
  std::array<char, 4096> buf;
  while (std::fgets(buf.data(), int(buf.size()), pipe)) out += buf.data();
  *rc = pclose(pipe);
  return out;
}

std::string file_bytes(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

class PoresStage : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    LatticeSpec s;
    s.dp = dp;
    s.radius = 10 * dp;
    s.length = 24 * dp;
    s.voids = {{Eigen::Vector3d(0.3, -0.2, 12.1) * dp, 4.0 * dp}};
    particles::ParticleSet fluid = make_lattice(s);
    auto& fs = fluid.extra["solid_fraction"];
    fs.unit = "1";
    fs.values.assign(fluid.size(), 0.75);
    fluid_count = fluid.size();
    // A plate of dynamic boundary particles under the specimen: walls, not specimen.
    for (int i = -12; i <= 12; ++i)
      for (int j = -12; j <= 12; ++j)
        fluid.push_back(i * dp, j * dp, -1.5 * dp, 7000 * dp * dp * dp, 7000, 1.3 * dp,
                        particles::Kind::boundary);
    input = scratch("sph.h5");
    io::Header h;
    h.stage = io::Stage::sph;
    h.tool = "synthetic";
    io::CheckpointWriter w(input, h);
    for (std::int64_t step : {0, 40}) {
      io::Snapshot snap;
      snap.step = step;
      snap.time = 0.01 * double(step);
      snap.dt = 0.01;
      snap.particles["melt"] = fluid;
      w.write_snapshot(snap);
    }
    w.commit();
  }
  static inline std::filesystem::path input;
  static inline std::size_t fluid_count = 0;
};

TEST_F(PoresStage, WritesGridsTableAndSummary) {
  PoresOptions o;
  o.input = input;
  o.output = scratch("pores.vdb");
  cli::ToolContext ctx;
  ctx.tool = "solidus-pores";
  ctx.config = "voxel-size=0\n";
  const PoresReport rep = run_pores(o, ctx);
  EXPECT_EQ(rep.step, 40);
  EXPECT_EQ(rep.particles, fluid_count) << "boundary particles are not specimen";
  ASSERT_EQ(rep.result.pores.size(), 1u);
  std::printf("%s\n", rep.text.c_str());

  // Read back with OpenVDB: names, classes, metadata.
  openvdb::initialize();
  openvdb::io::File file(rep.vdb.string());
  file.open();
  const auto grids = file.getGrids();
  const auto meta = file.getMetadata();
  file.close();
  std::map<std::string, openvdb::GridBase::Ptr> by_name;
  for (const auto& g : *grids) by_name[g->getName()] = g;
  for (const char* name : {"porosity", "pores", "temperature", "density", "solid_fraction"})
    ASSERT_TRUE(by_name.count(name)) << name;
  EXPECT_EQ(by_name["porosity"]->getGridClass(), openvdb::GRID_FOG_VOLUME);
  EXPECT_EQ(by_name["pores"]->getGridClass(), openvdb::GRID_LEVEL_SET);
  EXPECT_EQ(by_name["temperature"]->metaValue<std::string>("unit"), "K");
  EXPECT_EQ(by_name["density"]->metaValue<std::string>("unit"), "kg/m^3");
  const std::string sha = sha256_of_file(input);
  for (const auto& [name, g] : by_name) {
    EXPECT_EQ(g->metaValue<std::string>("source_sha256"), sha) << name;
    EXPECT_NEAR(g->voxelSize()[0], 0.5 * dp, 1e-12) << name;
    EXPECT_EQ(g->metaValue<std::string>("void_threshold [1]"), "0.5") << name;
    EXPECT_TRUE(g->transform().isLinear());
  }
  EXPECT_EQ(meta->metaValue<std::string>("source_sha256"), sha);
  // The pore level set is negative at the pore's centroid, positive in the solid.
  auto pores = openvdb::gridPtrCast<openvdb::FloatGrid>(by_name["pores"]);
  const auto& c = rep.result.pores[0].centroid;
  const openvdb::Coord at = openvdb::Coord::round(pores->worldToIndex(openvdb::Vec3d(c.x(), c.y(), c.z())));
  EXPECT_LT(pores->tree().getValue(at), 0.0f);
  EXPECT_GT(pores->tree().getValue(at.offsetBy(int(std::round(8.0 * dp / (0.5 * dp))), 0, 0)), 0.0f);
  auto fs = openvdb::gridPtrCast<openvdb::FloatGrid>(by_name["solid_fraction"]);
  EXPECT_NEAR(fs->tree().getValue(at.offsetBy(12, 0, 0)), 0.75f, 1e-5f);

  // Debian's vdb_print reads it too.
  int rc = -1;
  const std::string printed = run_command("vdb_print -l -m '" + rep.vdb.string() + "'", &rc);
  EXPECT_EQ(rc, 0) << printed;
  for (const char* name : {"porosity", "pores", "temperature", "density", "solid_fraction",
                           "source_sha256", "fog volume", "level set"})
    EXPECT_NE(printed.find(name), std::string::npos) << name << " missing in:\n" << printed;

  // The table and the HDF5 summary.
  const std::string csv = file_bytes(rep.table);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 2);  // header + one pore
  io::CheckpointReader summary(rep.summary, {io::Stage::pores});
  const io::Series table = summary.read_series("pores");
  ASSERT_EQ(table.rows(), 1u);
  EXPECT_NEAR(table.column("volume")[0], rep.result.pores[0].volume, 1e-18);
  const io::Series totals = summary.read_series("porosity");
  EXPECT_NEAR(totals.column("total_porosity")[0], rep.result.total_porosity_percent, 1e-12);
  bool found = false;
  for (const auto& e : summary.provenance()) found = found || e.sha256 == sha;
  EXPECT_TRUE(found) << "the summary's provenance carries the input's SHA-256";

  // Equal runs give byte-identical files (OpenVDB's random UUID replaced).
  PoresOptions again = o;
  again.output = scratch("pores-again.vdb");
  run_pores(again, ctx);
  EXPECT_EQ(file_bytes(rep.vdb), file_bytes(again.output));
  EXPECT_EQ(file_bytes(rep.table), file_bytes(again.output.parent_path() / "pores-again.csv"));
}

TEST_F(PoresStage, BadInputsAreInputErrors) {
  PoresOptions o;
  o.input = input;
  o.output = scratch("x.txt");
  EXPECT_THROW(run_pores(o, {}), InputError);  // not .vdb
  o.output = scratch("x.vdb");
  o.species = "nope";
  EXPECT_THROW(run_pores(o, {}), InputError);
  o.species.clear();
  o.step = 7;
  EXPECT_THROW(run_pores(o, {}), InputError);
  o.step = -1;
  // Values no CLI validator lets through, when the library is called directly: refused, and an
  // absurd closing radius is not cast to an integer (undefined behaviour) on the way.
  o.extract.voxel_size = std::nan("");
  EXPECT_THROW(run_pores(o, {}), InputError);
  o.extract.voxel_size = 0.0;
  o.extract.closing_radius = 1e300;
  EXPECT_THROW(run_pores(o, {}), InputError);
  o.extract.closing_radius = 0.0;
  o.input = scratch("missing.h5");
  EXPECT_THROW(run_pores(o, {}), InputError);
  EXPECT_FALSE(std::filesystem::exists(scratch("x.vdb")));
}

TEST_F(PoresStage, CommandLineTool) {
  int rc = -1;
  const std::string help = run_command(std::string(SOLIDUS_PORES_EXE) + " --help", &rc);
  EXPECT_EQ(rc, 0);
  for (const char* opt : {"--voxel-size", "--void-threshold", "--closing-radius", "--min-pore-volume", "[m]"})
    EXPECT_NE(help.find(opt), std::string::npos) << opt;
  const std::string out = run_command(std::string(SOLIDUS_PORES_EXE) + " --quiet -i '" + input.string() +
                                          "' -o '" + scratch("cli.vdb").string() + "'", &rc);
  EXPECT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("Found 1 pore"), std::string::npos) << out;
  run_command(std::string(SOLIDUS_PORES_EXE) + " -i /nonexistent.h5 -o " + scratch("y.vdb").string(), &rc);
  EXPECT_EQ(WEXITSTATUS(rc), 2);
}

// The names in a folder, sorted: a refused run leaves nothing, not even a temporary file.
std::vector<std::string> listing(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// A folder holding only a copy of the input, in.h5.
std::filesystem::path folder_with_input(const std::string& name, const std::filesystem::path& input) {
  const auto dir = scratch(name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(input, dir / "in.h5");
  return dir;
}

// solidus-pores run in `dir`, so that the paths are spelt as a user types them.
std::string pores_in(const std::filesystem::path& dir, const std::string& args, int* rc) {
  const std::string out =
      run_command("cd '" + dir.string() + "' && " + std::string(SOLIDUS_PORES_EXE) + " -q " + args, rc);
  *rc = WEXITSTATUS(*rc);
  return out;
}

// Outputs that are the input (however spelt), the same file as each other, or in a missing
// folder: exit 2 with one line naming the options, before any work, nothing written.
TEST_F(PoresStage, ClashingOrUnwritableOutputsAreRefusedUpFront) {
  const auto dir = folder_with_input("clash", input);
  const std::string before = file_bytes(dir / "in.h5");
  const std::pair<const char*, const char*> cases[] = {
      {"-i in.h5 -o x.vdb --table ./in.h5", "./in.h5: --table is the same file as --input (in.h5)"},
      {"-i ./in.h5 -o x.vdb --summary in.h5", "in.h5: --summary is the same file as --input (./in.h5)"},
      {"-i in.h5 -o y.vdb --table y.vdb", "y.vdb: --table is the same file as --output (y.vdb)"},
      {"-i in.h5 -o z.vdb --summary z.vdb", "z.vdb: --summary is the same file as --output (z.vdb)"},
      {"-i in.h5 -o s.vdb --summary s.csv", "s.csv: --summary is the same file as the default --table (s.csv)"},
      {"-i in.h5 -o t.vdb --table t.pores.h5",
       "t.pores.h5: the default --summary is the same file as --table (t.pores.h5); name that file with --summary"},
      {"-i in.h5 -o u.vdb --table in.h5.xmf", "--table is the same file as the --input's XDMF file"},
      {"-i in.h5 -o w.vdb --summary /nonexistent/w.h5", "/nonexistent/w.h5: output directory '/nonexistent' does not exist"},
      {"-i in.h5 -o missing/w.vdb", "missing/w.vdb: output directory 'missing' does not exist"}};
  for (const auto& [args, message] : cases) {
    int rc = -1;
    const std::string out = pores_in(dir, args, &rc);
    EXPECT_EQ(rc, 2) << args << "\n" << out;
    EXPECT_NE(out.find(message), std::string::npos) << args << "\n" << out;
    EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << args << ": one line\n" << out;
    EXPECT_EQ(listing(dir), std::vector<std::string>{"in.h5"}) << args << ": nothing written";
    EXPECT_EQ(file_bytes(dir / "in.h5"), before) << args << ": the input changed";
  }
}

// `-i in.h5 -o in.vdb`, the natural call, runs: the summary's default name is in.pores.h5. The
// same command in another folder writes byte-identical files (the .vdb names its source as given).
TEST_F(PoresStage, DefaultNamesBesideTheInputDoNotClashAndDoNotDependOnTheFolder) {
  std::vector<std::filesystem::path> dirs;
  for (const char* name : {"natural-a", "natural-b"}) {
    const auto dir = folder_with_input(name, input);
    int rc = -1;
    const std::string out = pores_in(dir, "-i ./in.h5 -o in.vdb", &rc);
    ASSERT_EQ(rc, 0) << out;
    EXPECT_EQ(listing(dir), (std::vector<std::string>{"in.csv", "in.h5", "in.pores.h5", "in.pores.h5.xmf", "in.vdb"}));
    io::CheckpointReader summary(dir / "in.pores.h5", {io::Stage::pores});
    EXPECT_EQ(summary.file().attr_string("/", "vdb_file"), "in.vdb");
    dirs.push_back(dir);
  }
  EXPECT_EQ(file_bytes(dirs[0] / "in.vdb"), file_bytes(dirs[1] / "in.vdb"));
  EXPECT_EQ(file_bytes(dirs[0] / "in.csv"), file_bytes(dirs[1] / "in.csv"));
  // A summary in another folder names the .vdb relative to itself.
  std::filesystem::create_directories(dirs[0] / "sum");
  int rc = -1;
  const std::string out = pores_in(dirs[0], "-i in.h5 -o in.vdb --summary sum/s.h5", &rc);
  ASSERT_EQ(rc, 0) << out;
  EXPECT_EQ(io::CheckpointReader(dirs[0] / "sum/s.h5").file().attr_string("/", "vdb_file"), "../in.vdb");
}

// Values that would give nonsense or undefined behaviour: exit 2, naming the option at fault.
TEST_F(PoresStage, AbsurdValuesAreRefused) {
  const auto dir = folder_with_input("absurd", input);
  const std::pair<const char*, const char*> cases[] = {
      {"--voxel-size inf", "--voxel-size: expected a finite number >= 0, got 'inf'"},
      {"--voxel-size nan", "--voxel-size: expected a finite number >= 0, got 'nan'"},
      {"--voxel-size 1e300", "--voxel-size 1e+300 m: larger than the particle spacing dp = 0.001 m"},
      {"--voxel-size 0.0011", "--voxel-size 0.0011 m: larger than the particle spacing dp = 0.001 m"},
      {"--closing-radius inf", "--closing-radius: expected a finite number >= 0, got 'inf'"},
      {"--closing-radius 1", "choose a smaller closing radius"},
      {"--closing-radius 1e300", "--closing-radius: its margin of"},
      {"--min-pore-volume inf", "--min-pore-volume: expected a finite number >= 0"},
      {"--void-threshold 0", "--void-threshold: expected a number strictly between 0 and 1, got '0'"},
      {"--void-threshold 1", "--void-threshold: expected a number strictly between 0 and 1, got '1'"}};
  for (const auto& [args, message] : cases) {
    int rc = -1;
    const std::string out = pores_in(dir, std::string("-i in.h5 -o a.vdb ") + args, &rc);
    EXPECT_EQ(rc, 2) << args << "\n" << out;
    EXPECT_NE(out.find(message), std::string::npos) << args << "\n" << out;
    EXPECT_EQ(listing(dir), std::vector<std::string>{"in.h5"}) << args << ": nothing written";
  }
  // The bound is the spacing itself: voxel = dp is accepted.
  int rc = -1;
  const std::string out = pores_in(dir, "-i in.h5 -o a.vdb --voxel-size 0.001", &rc);
  EXPECT_EQ(rc, 0) << out;
  const std::string help = run_command(std::string(SOLIDUS_PORES_EXE) + " --help", &rc);
  EXPECT_NE(help.find("--void-threshold FLOAT:strictly between 0 and 1=0.5"), std::string::npos) << help;
  EXPECT_NE(help.find("at most the particle spacing dp"), std::string::npos) << help;
}

// A 2D run (particles in the x-y plane, masses per metre of depth) has no porosity volume.
TEST(PoresInput, TwoDimensionalCheckpointsAreRefused) {
  const auto write = [](const std::filesystem::path& file, int dimension, double z_extent) {
    particles::ParticleSet p;
    for (int i = 0; i < 10; ++i)
      for (int j = 0; j < 10; ++j)
        for (int k = 0; k < (z_extent > 0 ? 10 : 1); ++k)
          p.push_back(i * dp, j * dp, k * dp, 7000 * dp * dp * (z_extent > 0 ? dp : 1.0), 7000, 1.3 * dp);
    io::Header h;
    h.stage = io::Stage::sph;
    h.tool = "synthetic";
    h.dimension = dimension;
    io::CheckpointWriter w(file, h);
    io::Snapshot snap;
    snap.particles["fluid"] = p;
    w.write_snapshot(snap);
    w.commit();
  };
  const auto message = [](const std::filesystem::path& file) {
    PoresOptions o;
    o.input = file;
    o.output = scratch("flat.vdb");
    try {
      run_pores(o, {});
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no InputError");
  };
  write(scratch("dim2.h5"), 2, 1.0);
  EXPECT_NE(message(scratch("dim2.h5")).find("dim2.h5: a 2D checkpoint (root attribute dimension); porosity needs a 3D checkpoint"),
            std::string::npos)
      << message(scratch("dim2.h5"));
  // Written as 3D but flat (as files from before the attribute are): every z = 0.
  write(scratch("flat.h5"), 3, 0.0);
  EXPECT_NE(message(scratch("flat.h5")).find("all 100 particles lie in the plane z = 0 (a 2D run?); porosity needs a 3D checkpoint"),
            std::string::npos)
      << message(scratch("flat.h5"));
  EXPECT_FALSE(std::filesystem::exists(scratch("flat.vdb")));
}

}  // namespace
