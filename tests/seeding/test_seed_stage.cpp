// The seeding stage end to end: a heating checkpoint in, a seed checkpoint out (through the
// library function and through the tool), with the mesh and FE state carried forward.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/error.hpp"
#include "core/units.hpp"
#include "io/checkpoint.hpp"
#include "meshing/generators.hpp"
#include "seeding/seed_stage.hpp"
#include "test_support.hpp"

using namespace solidus;
using namespace solidus::seeding;

namespace {

// A small Gleeble-like specimen whose core is above the C45 solidus at the last step.
std::filesystem::path write_heat_checkpoint(const std::filesystem::path& dir) {
  meshing::CylinderSpec cs;
  cs.diameter = 0.010;
  cs.length = 0.020;
  cs.element_size = 0.001;
  const auto mesh = meshing::make_cylinder(cs);
  const auto path = dir / "heat.h5";
  io::Header header;
  header.stage = io::Stage::heat;
  header.tool = "test-heat";
  io::CheckpointWriter w(path, header);
  w.write_mesh(mesh);
  for (int step = 0; step < 2; ++step) {
    io::Snapshot s;
    s.step = step * 10;
    s.time = 5.0 * step;
    s.dt = 0.5;
    std::vector<double> t, q;
    for (const auto& x : mesh.nodes) {
      const double r2 = x.x() * x.x() + x.y() * x.y();
      const double dz = x.z() - 0.010;
      // Centre 1421.5 °C, surface 1380 °C at mid-length (the seed's end-of-heating figures).
      const double tc = step == 0 ? 1000.0 : 1421.5 - 41.5 * r2 / 25e-6 - 2.0e5 * dz * dz;
      t.push_back(units::celsius_to_kelvin(tc));
      q.push_back(1e8);
    }
    s.nodal["temperature"] = io::Field{"K", t, 1};
    s.nodal["heat_source"] = io::Field{"W/m^3", q, 1};
    w.write_snapshot(s);
  }
  io::SolverState st;
  st.reals["controller"] = {1.0, 2.0};
  w.write_state("heat", st);
  w.commit();
  return path;
}

SeedStageOptions default_options(const std::filesystem::path& dir) {
  SeedStageOptions o;
  o.input = dir / "heat.h5";
  o.output = dir / "seed.h5";
  o.material = SOLIDUS_C45_FILE;
  o.dp = 0.3e-3;
  return o;
}

}  // namespace

TEST(SeedStage, WritesParticlesWithTheMeshAndFeStateCarriedForward) {
  test::TempDir dir;
  write_heat_checkpoint(dir.path());
  const auto o = default_options(dir.path());
  const auto s = run_seed_stage(o, cli::ToolContext{"solidus-seed", "dp = 3e-4\n", true, nullptr});
  EXPECT_GT(s.fluid, 1000u);
  EXPECT_GT(s.coupled, 10u);
  ASSERT_TRUE(std::filesystem::exists(o.output));
  EXPECT_TRUE(std::filesystem::exists(o.output.string() + ".xmf"));

  const io::CheckpointReader in(o.input), out(o.output, {io::Stage::seed});
  EXPECT_EQ(out.tool(), "solidus-seed");
  const auto m_in = in.read_mesh(), m_out = out.read_mesh();
  EXPECT_EQ(m_in.nodes, m_out.nodes);
  EXPECT_EQ(m_in.tets, m_out.tets);
  // The last heating snapshot's fields, as /data/0.
  EXPECT_EQ(out.read_nodal(0, "temperature").values, in.read_nodal(10, "temperature").values);
  EXPECT_EQ(out.read_nodal(0, "heat_source").values, in.read_nodal(10, "heat_source").values);
  EXPECT_EQ(out.file().attr_int("/data/0", "source_step"), 10);
  EXPECT_TRUE(out.has_state("heat"));
  EXPECT_EQ(out.read_state("heat").reals.at("controller"), (std::vector<double>{1.0, 2.0}));

  const auto p = out.read_particles(0, "steel");
  ASSERT_EQ(p.size(), s.fluid + s.coupled);
  const auto mat = materials::load_material(SOLIDUS_C45_FILE);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] == static_cast<std::int8_t>(particles::Kind::fluid)) {
      EXPECT_GE(p.temperature[i], mat.solidus - 20.0 - 1e-9);
    } else {
      EXPECT_LT(p.temperature[i], mat.solidus - 20.0);
    }
    EXPECT_EQ(p.vx[i], 0.0);
  }
  const auto balance = out.read_series("seed_balance");
  EXPECT_NEAR(balance.column("particle_mass")[0] / balance.column("fe_mass")[0], 1.0, 0.02);
  EXPECT_NEAR(s.particles.mass / s.fe.mass, 1.0, 0.02);
}

TEST(SeedStage, SeedsTheSnapshotAskedFor) {
  test::TempDir dir;
  write_heat_checkpoint(dir.path());
  auto o = default_options(dir.path());
  o.step = 0;  // 1000 °C everywhere: nothing reaches the default threshold
  EXPECT_THROW(run_seed_stage(o, cli::ToolContext{"solidus-seed", "", true, nullptr}), InputError);
  EXPECT_FALSE(std::filesystem::exists(o.output));
  o.region = "whole";
  o.dp = 0.5e-3;
  const auto s = run_seed_stage(o, cli::ToolContext{"solidus-seed", "", true, nullptr});
  EXPECT_EQ(s.coupled, 0u);
  const io::CheckpointReader out(o.output);
  EXPECT_EQ(out.file().attr_int("/data/0", "source_step"), 0);
  const auto p = out.read_particles(0, "steel");
  for (double t : p.temperature) EXPECT_NEAR(t, units::celsius_to_kelvin(1000.0), 1e-9);
}

TEST(SeedStage, RejectsBadInput) {
  test::TempDir dir;
  write_heat_checkpoint(dir.path());
  const cli::ToolContext ctx{"solidus-seed", "", true, nullptr};
  auto o = default_options(dir.path());
  o.temperature_C = 1500.0;  // only for a mesh-stage input
  EXPECT_THROW(run_seed_stage(o, ctx), InputError);
  o = default_options(dir.path());
  o.region = "box";
  o.box_lower = {0.0, 0.0};
  EXPECT_THROW(run_seed_stage(o, ctx), InputError);
  o = default_options(dir.path());
  o.output = o.input;
  EXPECT_THROW(run_seed_stage(o, ctx), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "seed.h5"));
}

TEST(SeedTool, HelpGivesUnitsAndBadInputExitsWithTwo) {
  std::string out;
  ASSERT_EQ(test::run_command(std::string(SOLIDUS_SEED_EXE) + " --help", &out), 0);
  for (const char* s : {"--dp", "[m]", "--threshold-C", "[degC]", "--margin-K", "[K]", "--h-factor", "1.3"}) {
    EXPECT_NE(out.find(s), std::string::npos) << s;
  }
  test::TempDir dir;
  write_heat_checkpoint(dir.path());
  const std::string base = std::string(SOLIDUS_SEED_EXE) + " --quiet --input " + (dir / "heat.h5").string() +
                           " --material " + SOLIDUS_C45_FILE + " --output " + (dir / "seed.h5").string();
  EXPECT_EQ(test::run_command(base + " --dp -1", &out), 2) << out;
  EXPECT_EQ(test::run_command(base + " --dp 4e-4 --threshold-C 1600", &out), 2) << out;
  EXPECT_NE(out.find("--threshold-C"), std::string::npos) << out;
  EXPECT_EQ(test::run_command(base + " --dp 4e-4 --lattice hcp", &out), 0) << out;
  {
    const io::CheckpointReader r(dir / "seed.h5", {io::Stage::seed});
    EXPECT_GT(r.read_particles(0, "steel").size(), 100u);
  }
  // A clip box given as x,y,z text; a malformed point is a usage error naming the option.
  const std::string box = base + " --dp 4e-4 --region box --box-lower -0.003,-0.003,0.005 --box-upper 0.003,0.003,0.015";
  EXPECT_EQ(test::run_command(box, &out), 0) << out;
  {
    const io::CheckpointReader r(dir / "seed.h5", {io::Stage::seed});
    const auto p = r.read_particles(0, "steel");
    EXPECT_GT(p.size(), 1000u);
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] != static_cast<std::int8_t>(particles::Kind::fluid)) continue;
      EXPECT_TRUE(p.x[i] >= -0.003 && p.x[i] <= 0.003 && p.z[i] >= 0.005 && p.z[i] <= 0.015);
    }
  }
  EXPECT_EQ(test::run_command(base + " --dp 4e-4 --region box --box-lower 0,0 --box-upper 1,1,1", &out), 2) << out;
  EXPECT_NE(out.find("--box-lower"), std::string::npos) << out;
}

TEST(SeedStage, ParsesPoints) {
  EXPECT_EQ(parse_optional_point("1e-3, -2,3.5", "--p"), (std::vector<double>{1e-3, -2.0, 3.5}));
  EXPECT_TRUE(parse_optional_point("", "--p").empty());
  EXPECT_THROW(parse_optional_point("1,2", "--p"), InputError);
  EXPECT_THROW(parse_optional_point("1,2,x", "--p"), InputError);
  EXPECT_THROW(parse_optional_point("1,2,3,4", "--p"), InputError);
}

namespace {
// run_seed_stage's InputError message, or "(no error)".
std::string seed_error(const SeedStageOptions& o) {
  try {
    run_seed_stage(o, cli::ToolContext{"solidus-seed", "", true, nullptr});
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}
}  // namespace

TEST(SeedStage, RefusesToOverwriteItsMaterial) {
  test::TempDir dir;
  write_heat_checkpoint(dir.path());
  auto o = default_options(dir.path());
  const auto material = dir / "m.csv";
  std::filesystem::copy_file(SOLIDUS_C45_FILE, material);
  const auto size = std::filesystem::file_size(material);
  o.material = material;
  o.output = material;
  EXPECT_NE(seed_error(o).find("--output is the same file as --material"), std::string::npos) << seed_error(o);
  EXPECT_EQ(std::filesystem::file_size(material), size);
  o.output = dir.path() / "." / "heat.h5";
  EXPECT_NE(seed_error(o).find("--output is the same file as --input"), std::string::npos) << seed_error(o);
}

// Options of another region (or a threshold with a margin) would be ignored: refused.
TEST(SeedStage, RefusesOptionsTheRegionDoesNotUse) {
  test::TempDir dir;
  write_heat_checkpoint(dir.path());
  auto o = default_options(dir.path());
  o.region = "whole";
  o.threshold_C = 1400.0;
  EXPECT_NE(seed_error(o).find("--threshold-C: only with --region threshold (not whole)"), std::string::npos) << seed_error(o);
  o = default_options(dir.path());
  o.box_lower = {0.0, 0.0, 0.0};
  EXPECT_NE(seed_error(o).find("--box-lower: only with --region box (not threshold)"), std::string::npos) << seed_error(o);
  o = default_options(dir.path());
  o.cylinder_radius = 0.002;
  EXPECT_NE(seed_error(o).find("--cylinder-radius: only with --region cylinder"), std::string::npos) << seed_error(o);
  o = default_options(dir.path());
  o.threshold_C = 1400.0;
  o.margin_K = 10.0;
  EXPECT_NE(seed_error(o).find("--margin-K: not used with --threshold-C"), std::string::npos) << seed_error(o);
  o.margin_K = SeedStageOptions{}.margin_K;  // the default, as in every stored configuration
  EXPECT_EQ(seed_error(o), "(no error)");
  o = default_options(dir.path());
  o.threshold_C = -400.0;
  EXPECT_NE(seed_error(o).find("--threshold-C: expected a finite temperature >= -273.15 degC"), std::string::npos)
      << seed_error(o);
  o = default_options(dir.path());
  o.species = "a/b";
  EXPECT_NE(seed_error(o).find("--species: species name 'a/b' must be"), std::string::npos) << seed_error(o);
}

TEST(SeedStage, RefusesAStepForAMeshStageInput) {
  test::TempDir dir;
  meshing::CylinderSpec cs;
  cs.diameter = 0.004;
  cs.length = 0.004;
  cs.element_size = 0.001;
  io::Header header;
  header.stage = io::Stage::mesh;
  header.tool = "test-mesh";
  {
    io::CheckpointWriter w(dir / "mesh.h5", header);
    w.write_mesh(meshing::make_cylinder(cs));
    w.commit();
  }
  SeedStageOptions o;
  o.input = dir / "mesh.h5";
  o.output = dir / "seed.h5";
  o.material = SOLIDUS_C45_FILE;
  o.dp = 0.5e-3;
  o.region = "whole";
  o.temperature_C = 1500.0;
  o.step = 3;
  EXPECT_NE(seed_error(o).find("--step: " + o.input.string() + " is a mesh-stage input"), std::string::npos) << seed_error(o);
  o.temperature_C = -300.0;
  o.step = -1;
  EXPECT_NE(seed_error(o).find("--temperature-C: expected a finite temperature"), std::string::npos) << seed_error(o);
  o.temperature_C = 1500.0;
  EXPECT_EQ(seed_error(o), "(no error)");
}

TEST(SeedTool, RefusesBadNumbersAndSpeciesNames) {
  test::TempDir dir;
  write_heat_checkpoint(dir.path());
  std::string out;
  const std::string base = std::string(SOLIDUS_SEED_EXE) + " --quiet --input " + (dir / "heat.h5").string() +
                           " --material " + SOLIDUS_C45_FILE + " --output " + (dir / "seed.h5").string() + " --dp 4e-4 ";
  for (const char* bad : {"--h-factor inf", "--support-factor inf", "--region cylinder --cylinder-base 0,0,0 "
                          "--cylinder-axis 0,0,0.01 --cylinder-radius inf", "--threshold-C -400", "--temperature-C -300",
                          "--species ''", "--species a/b", "--region whole --threshold-C 1400"}) {
    EXPECT_EQ(test::run_command(base + bad, &out), 2) << bad << ": " << out;
  }
  EXPECT_NE(out.find("--threshold-C"), std::string::npos) << out;
  EXPECT_EQ(test::run_command(base + "--species a/b", &out), 2) << out;
  EXPECT_NE(out.find("--species"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir / "seed.h5"));
}
