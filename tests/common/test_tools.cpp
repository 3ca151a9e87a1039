// The command-line convention, checked on solidus-info (every tool shares cli::run_tool).
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>

#include "io/checkpoint.hpp"
#include "test_support.hpp"

using namespace solidus;
using solidus::test::run_command;
using solidus::test::TempDir;

namespace {
const std::string info = SOLIDUS_INFO_EXE;

void write_sample(const std::filesystem::path& file) {
  io::CheckpointWriter w(file, {io::Stage::seed, "solidus-test", "a = 1\n", {}});
  mesh::TetMesh m;
  m.nodes = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.tets = {{0, 1, 2, 3}};
  m.faces = {{0, 2, 1}};
  m.face_tags = {0};
  m.tag_names = {"lateral"};
  w.write_mesh(m);
  io::Snapshot s;
  s.step = 3;
  s.time = 1.5;
  s.nodal["temperature"] = {"K", {1, 2, 3, 4}, 1};
  particles::ParticleSet p;
  p.push_back(0.1, 0.1, 0.1, 1, 7000, 0.01);
  p.push_back(0.2, 0.1, 0.1, 1, 7000, 0.01, particles::Kind::fe_coupled, 1);
  s.particles["steel"] = p;
  w.write_snapshot(s);
  io::Series series;
  series.add_column("time", "s");
  series.add_row({1.5});
  w.write_series("probes", series);
  w.commit();
}
}  // namespace

TEST(SolidusInfo, DescribesACheckpoint) {
  TempDir dir;
  write_sample(dir / "s.h5");
  std::string out;
  ASSERT_EQ(run_command(info + " " + (dir / "s.h5").string(), &out), 0) << out;
  EXPECT_NE(out.find("stage:      seed"), std::string::npos) << out;
  EXPECT_NE(out.find("4 nodes, 1 tetrahedra, 1 boundary faces"), std::string::npos) << out;
  EXPECT_NE(out.find("particles 'steel' (last): 2 (1 fluid, 0 boundary, 1 FE-coupled)"), std::string::npos) << out;
  EXPECT_NE(out.find("probes: 1 rows; time [s]"), std::string::npos) << out;
  EXPECT_NE(out.find("steps 3..3, t = 1.5 .. 1.5 s"), std::string::npos) << out;
}

TEST(SolidusInfo, ExitsTwoOnAFileThatIsNotACheckpoint) {
  TempDir dir;
  std::ofstream(dir / "x.h5") << "hello";
  std::string out;
  EXPECT_EQ(run_command(info + " " + (dir / "x.h5").string(), &out), 2);
  EXPECT_NE(out.find("not an HDF5 file"), std::string::npos) << out;
  EXPECT_EQ(run_command(info + " " + (dir / "absent.h5").string(), &out), 2);
}

// Every readable file is described even when one before it is bad; each bad one is one line
// on stderr and the exit code is 2 at the end.
TEST(SolidusInfo, DescribesEveryReadableFileAndReportsEachBadOne) {
  TempDir dir;
  write_sample(dir / "a.h5");
  write_sample(dir / "b.h5");
  std::ofstream(dir / "help.txt") << "not a checkpoint";
  std::string out;
  EXPECT_EQ(run_command(info + " " + (dir / "a.h5").string() + " " + (dir / "help.txt").string() + " " +
                            (dir / "absent.h5").string() + " " + (dir / "b.h5").string(),
                        &out),
            2)
      << out;
  EXPECT_NE(out.find((dir / "a.h5").string() + ": Solidus checkpoint"), std::string::npos) << out;
  EXPECT_NE(out.find((dir / "b.h5").string() + ": Solidus checkpoint"), std::string::npos) << out;
  EXPECT_NE(out.find("solidus-info: " + (dir / "help.txt").string() + ": not an HDF5 file"), std::string::npos) << out;
  EXPECT_NE(out.find("solidus-info: " + (dir / "absent.h5").string() + ": no such file"), std::string::npos) << out;
  EXPECT_NE(out.find("2 of 4 files are not readable checkpoints"), std::string::npos) << out;
}

// A pores checkpoint's result, not only its column names.
TEST(SolidusInfo, DescribesThePorosityOfAPoresCheckpoint) {
  TempDir dir;
  {
    io::CheckpointWriter w(dir / "p.pores.h5", {io::Stage::pores, "solidus-test", "", {}});
    io::Series totals;
    for (const char* c : {"total_porosity", "pore_count", "pore_volume", "envelope_volume"}) totals.add_column(c, "1");
    totals.add_row({2.044, 3, 5.5e-7, 2.7e-5});
    w.write_series("porosity", totals);
    w.file().set_attr("/", "total_porosity_percent", 2.044);
    w.file().set_attr("/", "vdb_file", std::string("p.vdb"));
    w.file().set_attr("/", "envelope", std::string("closed particle cloud"));
    w.file().set_attr("/", "source_step", std::int64_t{40});
    w.commit();
  }
  std::string out;
  ASSERT_EQ(run_command(info + " " + (dir / "p.pores.h5").string(), &out), 0) << out;
  EXPECT_NE(out.find("porosity:   2.044 % total, 3 pores, 550 mm^3 in an envelope of 27000 mm^3 "
                     "(closed particle cloud), step 40"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("grids: p.vdb"), std::string::npos) << out;
}

TEST(ToolConvention, HelpVersionConfigAndUsageErrors) {
  std::string out;
  EXPECT_EQ(run_command(info + " --help", &out), 0);
  EXPECT_NE(out.find("--config"), std::string::npos) << out;
  EXPECT_NE(out.find("--quiet"), std::string::npos) << out;
  EXPECT_EQ(run_command(info + " --version", &out), 0);
  EXPECT_NE(out.find("solidus-info 0."), std::string::npos) << out;
  EXPECT_EQ(run_command(info + " --no-such-option x", &out), 2);
  EXPECT_EQ(run_command(info, &out), 2);  // the file argument is required
  // --config reads the same options from a file.
  TempDir dir;
  write_sample(dir / "s.h5");
  std::ofstream(dir / "c.ini") << "files = \"" << (dir / "s.h5").string() << "\"\nverbose = true\n";
  EXPECT_EQ(run_command(info + " --config " + (dir / "c.ini").string(), &out), 0) << out;
  EXPECT_NE(out.find("configuration:"), std::string::npos) << out;
}
