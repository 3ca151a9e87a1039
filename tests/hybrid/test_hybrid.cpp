// The hybrid FE + SPH solver (libcommon/hybrid): a hot spot in a cylinder, split into a particle
// region (T above a threshold) and the FE solid around it, against the same problem on the FE
// mesh alone; the energy balance across the interface with radiation from both parts; and the
// hybrid stage end to end (mesh -> heat -> seed -> solidus-sph with the FE solid): both
// snapshots in one checkpoint, solidus-info reads it, --resume is bitwise, and so are 1 and 2
// threads.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <cstring>
#include <memory>

#include "fem/heating_simulation.hpp"
#include "fem_test_support.hpp"
#include "hybrid/hybrid_solver.hpp"
#include "hybrid/particle_region.hpp"
#include "io/checkpoint.hpp"
#include "meshing/generators.hpp"
#include "seeding/seeder.hpp"
#include "sph/particle_io.hpp"
#include "test_support.hpp"

using namespace solidus;

namespace {

// A cylinder `diameter` x 20 mm (axis z), grips 4 mm at each end.
mesh::TetMesh small_cylinder(double element = 0.001, double diameter = 0.010) {
  meshing::CylinderSpec spec;
  spec.diameter = diameter;
  spec.length = 0.020;
  spec.element_size = element;
  spec.grips = {{"grip_low", 0.0, 0.004}, {"grip_high", 0.016, 0.004}};
  return meshing::make_cylinder(spec);
}

// 600 K + 700 K exp(-|x - c|^2 / (2 s^2)), s = 3 mm, about the centre c = (0, 0, 10 mm).
std::vector<double> hot_spot(const mesh::TetMesh& mesh) {
  std::vector<double> t(mesh.node_count());
  for (std::size_t n = 0; n < t.size(); ++n) {
    const Eigen::Vector3d d = mesh.nodes[n] - Eigen::Vector3d(0, 0, 0.010);
    t[n] = 600.0 + 700.0 * std::exp(-d.squaredNorm() / (2.0 * 9e-6));
  }
  return t;
}

struct Problem {
  mesh::TetMesh mesh;
  std::shared_ptr<materials::Material> material;
  std::shared_ptr<materials::EnthalpyRelation> enthalpy;
  std::vector<double> t0;
  std::vector<fem::SurfaceLoss> losses;
  double end = 0.5, dt = 0.01;
};

Problem problem(std::vector<fem::SurfaceLoss> losses, double element = 0.001, double diameter = 0.010) {
  Problem p;
  p.mesh = small_cylinder(element, diameter);
  // Constant properties, no phase change below 3500 K: pure conduction.
  p.material = std::make_shared<materials::Material>(test::constant_material(7000.0, 700.0, 30.0));
  p.enthalpy = std::shared_ptr<materials::EnthalpyRelation>(p.material->enthalpy(materials::EnthalpyModel::tabulated));
  p.t0 = hot_spot(p.mesh);
  p.losses = std::move(losses);
  return p;
}

fem::HeatingSettings fe_settings(const Problem& p) {
  fem::HeatingSettings s;
  s.programme = "off " + std::to_string(p.end);
  s.initial_temperature = p.t0.front();
  s.initial_nodal_temperature = p.t0;
  s.dt = p.dt;
  s.dt_min = p.dt / 1024;
  s.losses = p.losses;
  s.control_point = p.mesh.nodes.front();
  return s;
}

// The hybrid solver of the problem, the particles where T >= threshold at dp.
std::unique_ptr<hybrid::HybridSolver> hybrid_of(const Problem& p, double threshold, double dp) {
  const seeding::TetLocator locator(p.mesh);
  seeding::SeedSpec spec;
  spec.spacing = dp;
  spec.region.kind = seeding::RegionKind::threshold;
  spec.region.threshold = threshold;
  const seeding::SeedResult seed = seeding::seed_particles(locator, p.t0, *p.material, *p.enthalpy, spec);
  sph::ParticleArrays particles = sph::particles_from_set(seed.particles);
  std::vector<double> in_region(seed.node_in_region.begin(), seed.node_in_region.end());
  const double h = 1.3 * dp;
  hybrid::ParticleRegion region = hybrid::split_particle_region(p.mesh, locator, p.t0, in_region, *p.material, *p.enthalpy,
                                                                dp, h, p.losses, particles, "test");
  for (std::size_t i = 0; i < particles.size(); ++i) particles.rho_ref[i] = particles.rho[i];
  sph::SolverSettings s;
  s.terms.dim = 3;
  s.terms.h = h;
  s.eos.rho_ref = 7000.0;
  s.flow = false;
  s.heat.fluid = {p.material, p.enthalpy};
  s.heat.wall = s.heat.fluid;
  s.heat.walls = sph::WallThermal::fixed;
  s.heat.conduction_factor = 1.0 / sph::lattice_conduction_moment(3, s.terms.kernel, h, dp);
  s.guard.domain.lo = {-0.01, -0.01, -0.01};
  s.guard.domain.hi = {0.01, 0.01, 0.03};
  s.guard.temperature_lo = 200.0;
  s.guard.temperature_hi = 1400.0;
  fem::HeatingSettings fe = fe_settings(p);
  fe.excluded_elements = region.elements;
  fe.excluded_faces = region.faces;
  fe.coupled_heat = true;
  return std::make_unique<hybrid::HybridSolver>(p.mesh, *p.material, *p.enthalpy, std::move(fe), std::move(region),
                                                p.losses, std::move(s), std::move(particles));
}

void run_to_end(hybrid::HybridSolver& h, double end) {
  hybrid::HybridReport r;
  while (h.time() < end - 1e-12) {
    const auto bad = h.advance(r, end);
    ASSERT_FALSE(bad.has_value()) << bad->message;
  }
}

}  // namespace

// Pure conduction (constant properties, no flow, no phase change): the hot spot in a 20 mm x
// 20 mm cylinder, 0.5 s, on the FE mesh alone (0.5 mm elements) and on the same mesh with the
// particles where T >= 1000 K (a ball of 3.2 mm radius), at two particle spacings. Two
// references: the FE-only run (the issue's), and the hot spot's own solution in an infinite
// medium, 600 + 700 (s^2/(s^2 + 2 a t))^{3/2} exp(-r^2 / (2 (s^2 + 2 a t))), which the insulated
// surfaces 10 mm away do not disturb within 6 mm of the centre over 0.5 s (the diffusion length
// is 1.7 mm). Differences over the largest temperature change of the FE-only run (376 K). The
// figures and the 1 % criterion: docs/verification/hybrid-gleeble-c45.md.
TEST(Hybrid, SplitConductionConvergesToTheFeOnlyAndExactTemperatures) {
  const Problem p = problem({}, 0.0005, 0.020);
  fem::HeatingSimulation fe_only(p.mesh, *p.material, *p.enthalpy, fe_settings(p));
  while (!fe_only.finished()) fe_only.advance();
  const auto& t_fe = fe_only.temperature();
  double largest_change = 0.0;
  for (std::size_t n = 0; n < t_fe.size(); ++n) largest_change = std::max(largest_change, std::abs(t_fe[n] - p.t0[n]));
  const double alpha = 30.0 / (7000.0 * 700.0), s2 = 9e-6 + 2.0 * alpha * p.end;
  auto exact = [&](std::size_t n) {
    const double r2 = (p.mesh.nodes[n] - Eigen::Vector3d(0, 0, 0.01)).squaredNorm();
    return 600.0 + 700.0 * std::pow(9e-6 / s2, 1.5) * std::exp(-r2 / (2.0 * s2));
  };
  auto near_centre = [&](std::size_t n) { return (p.mesh.nodes[n] - Eigen::Vector3d(0, 0, 0.01)).norm() < 6e-3; };
  double fe_exact = 0.0;
  for (std::size_t n = 0; n < t_fe.size(); ++n)
    if (near_centre(n)) fe_exact = std::max(fe_exact, std::abs(t_fe[n] - exact(n)) / largest_change);
  double to_fe[2] = {}, to_exact[2] = {};
  const double spacings[2] = {0.5e-3, 0.25e-3};
  for (int k = 0; k < 2; ++k) {
    auto h = hybrid_of(p, 1000.0, spacings[k]);
    ASSERT_GT(h->region().ghosts, 500u);
    run_to_end(*h, p.end);
    const io::Snapshot snap = h->snapshot("steel");
    const auto& t_h = snap.nodal.at("temperature").values;
    const auto& inside = snap.nodal.at("in_particle_region").values;
    std::size_t particle_nodes = 0;
    double kelvin = 0.0;
    for (std::size_t n = 0; n < t_fe.size(); ++n) {
      to_fe[k] = std::max(to_fe[k], std::abs(t_h[n] - t_fe[n]) / largest_change);
      kelvin = std::max(kelvin, std::abs(t_h[n] - t_fe[n]) / t_fe[n]);
      if (near_centre(n)) to_exact[k] = std::max(to_exact[k], std::abs(t_h[n] - exact(n)) / largest_change);
      particle_nodes += inside[n] > 0.5;
    }
    ASSERT_GT(particle_nodes, 50u);  // the particles did the work there
    std::printf("dp %.3g mm (%zu particles, %zu ghosts): from the FE-only run %.2f %% of the largest change %.1f K "
                "(%.2f %% of T in K); from the exact solution within 6 mm %.2f %% (the FE-only run's: %.2f %%)\n",
                1e3 * spacings[k], h->region().fluid, h->region().ghosts, 100 * to_fe[k], largest_change, 100 * kelvin,
                100 * to_exact[k], 100 * fe_exact);
  }
  // Both differences fall as the particles are refined.
  EXPECT_LT(to_fe[1], to_fe[0]);
  EXPECT_LT(to_exact[1], to_exact[0]);
}

TEST(Hybrid, EnergyIsConservedAcrossTheInterfaceWithLossesOnBothSides) {
  // Radiation from the whole lateral surface, contact at the grips; the particle region
  // (T >= 700 K) reaches the lateral surface, so both parts radiate.
  const Problem p = problem({{fem::LossKind::radiation, "lateral", 0.85, 293.15},
                             {fem::LossKind::contact, "grip_low", 5000.0, 293.15},
                             {fem::LossKind::contact, "grip_high", 5000.0, 293.15}});
  auto h = hybrid_of(p, 700.0, 0.5e-3);
  ASSERT_GT(h->region().surface.size(), 100u);
  run_to_end(*h, 0.2);
  const hybrid::EnergyBalance b = h->balance();
  std::printf("exchanged %.6g J (SPH side %.6g J); FE change %.6g J, particles %.6g J, losses FE %.6g J, particles "
              "%.6g J; error %.3g J\n",
              b.interface_heat, b.interface_heat_sph, b.fe_enthalpy_change, b.particle_enthalpy_change, b.fe_losses,
              b.particle_losses, b.error());
  EXPECT_GT(b.interface_heat, 1.0);
  EXPECT_GT(b.particle_losses, 0.1);
  EXPECT_GT(b.fe_losses, 0.1);
  // Both sides count the interface heat in double from the same per-ghost sums.
  EXPECT_LT(std::abs(b.interface_heat - b.interface_heat_sph), 1e-9 * b.interface_heat);
  // The whole balance: the FE's to its Newton tolerance (1e-5 K x capacity), the particles' to
  // the float rates of the pair loop; bound 1e-6 of the energy exchanged.
  EXPECT_LT(std::abs(b.error()), 1e-6 * b.interface_heat);
}

namespace {

// mesh -> heat -> seed of a 6 mm x 30 mm specimen with a molten core (the chain test's), once per run.
const std::filesystem::path& small_seed() {
  static test::TempDir dir;
  static const std::filesystem::path seed = [&] {
    std::string out;
    const std::string m = std::string(SOLIDUS_C45_FILE);
    const std::string cmds[] = {
        std::string(SOLIDUS_MESH_EXE) + " -q --diameter 0.006 --length 0.03 --element-size 0.0015 --grip-low-start 0 "
            "--grip-low-length 0.008 --grip-high-start 0.022 --grip-high-length 0.008 --output " + (dir / "mesh.h5").string(),
        std::string(SOLIDUS_HEAT_EXE) + " -q --input " + (dir / "mesh.h5").string() + " --material " + m +
            " --programme 'ramp 400 1460; hold 2' --dt 0.25 --control-point 0,0,0.015 --probe centre:0,0,0.015 --output " + (dir / "heat.h5").string(),
        std::string(SOLIDUS_SEED_EXE) + " -q --input " + (dir / "heat.h5").string() + " --material " + m +
            " --dp 5e-4 --output " + (dir / "seed.h5").string()};
    for (const auto& c : cmds) EXPECT_EQ(test::run_command(c, &out), 0) << c << "\n" << out;
    return dir / "seed.h5";
  }();
  return seed;
}

std::string hybrid_command(const std::filesystem::path& out, const std::string& extra) {
  return std::string(SOLIDUS_SPH_EXE) + " -q --input " + small_seed().string() + " --material " + SOLIDUS_C45_FILE +
         " --sound-speed 3 --rigid-solid-fraction 0.7 --gravity '0 -9.80665 0' --fe-dt 0.005 --snapshot-interval 0.005 "
         "--probe centre:0,0,0.015 --output " + out.string() + " " + extra;
}

}  // namespace

TEST(HybridStage, OneCheckpointHoldsBothPartsAndResumesBitwise) {
  test::TempDir dir;
  std::string out;
  ASSERT_EQ(test::run_command(hybrid_command(dir / "whole.h5", "--end-time 0.02"), &out), 0) << out;
  // solidus-info: both parts on the same snapshots, every series, the three states.
  ASSERT_EQ(test::run_command(std::string(SOLIDUS_INFO_EXE) + " " + (dir / "whole.h5").string(), &out), 0) << out;
  for (const char* want : {"stage:      sph", "snapshots:  5,", "temperature [node]", "in_particle_region [node]",
                           "FE-coupled", "hybrid_energy:", "energy:", "run:"})
    EXPECT_NE(out.find(want), std::string::npos) << want << " not in\n" << out;
  {
    io::CheckpointReader r(dir / "whole.h5", {io::Stage::sph});
    ASSERT_TRUE(r.has_mesh());
    for (const char* s : {"sph", "heat", "hybrid"}) EXPECT_TRUE(r.has_state(s)) << s;
    for (const auto& step : r.steps()) {
      const io::Snapshot snap = r.read_snapshot(step.step);
      EXPECT_EQ(snap.nodal.count("temperature"), 1u) << step.step;
      EXPECT_EQ(snap.particles.count("steel"), 1u) << step.step;
    }
    const io::Series b = r.read_series("hybrid_energy");
    const double exchanged = std::abs(b.column("interface_heat").back());
    EXPECT_GT(exchanged, 0.01);
    EXPECT_LT(std::abs(b.column("balance_error").back()), 1e-6 * exchanged);
  }
  // Stopped at 0.01 s and resumed to 0.02 s: the same file contents as the uninterrupted run.
  ASSERT_EQ(test::run_command(hybrid_command(dir / "part.h5", "--end-time 0.01"), &out), 0) << out;
  ASSERT_EQ(test::run_command(hybrid_command(dir / "resumed.h5", "--end-time 0.02 --resume " + (dir / "part.h5").string()), &out), 0)
      << out;
  for (const char* group : {"/data", "/series", "/state"})
    EXPECT_EQ(test::h5diff(dir / "whole.h5", dir / "resumed.h5", group, &out), 0) << group << "\n" << out.substr(0, 2000);
  // One thread gives the same as two.
  ASSERT_EQ(test::run_command(hybrid_command(dir / "one.h5", "--end-time 0.02 --threads 1"), &out), 0) << out;
  ASSERT_EQ(test::run_command(hybrid_command(dir / "two.h5", "--end-time 0.02 --threads 2"), &out), 0) << out;
  for (const char* group : {"/data", "/series", "/state"})
    EXPECT_EQ(test::h5diff(dir / "one.h5", dir / "two.h5", group, &out), 0) << group << "\n" << out.substr(0, 2000);
}

TEST(HybridStage, RefusesWhatItCannotCouple) {
  test::TempDir dir;
  std::string out;
  // --fe-solid on without a material, and walls of another material.
  EXPECT_NE(test::run_command(std::string(SOLIDUS_SPH_EXE) + " --input " + small_seed().string() +
                                  " --fe-solid on --output " + (dir / "a.h5").string(), &out), 0);
  EXPECT_NE(out.find("--fe-solid: on needs --material"), std::string::npos) << out;
  EXPECT_NE(test::run_command(hybrid_command(dir / "b.h5", "--end-time 0.01 --wall-thermal insulated"), &out), 0);
  EXPECT_NE(out.find("--wall-thermal: with the FE solid"), std::string::npos) << out;
  // A radiation tag the mesh lacks names the tag and the file.
  EXPECT_NE(test::run_command(hybrid_command(dir / "c.h5", "--end-time 0.01 --fe-radiation-tags nowhere"), &out), 0);
  EXPECT_NE(out.find("'nowhere'"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir / "c.h5"));
}
