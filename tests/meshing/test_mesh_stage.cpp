// The solidus-mesh tool end to end: writes a mesh checkpoint that the reader accepts as
// Stage::mesh with the tags the heating stage needs; bad options exit with code 2.
#include <gtest/gtest.h>

#include "io/checkpoint.hpp"
#include "test_support.hpp"

using namespace solidus;

TEST(MeshTool, WritesACylinderCheckpoint) {
  test::TempDir dir;
  std::string out;
  const auto path = dir / "mesh.h5";
  ASSERT_EQ(test::run_command(std::string(SOLIDUS_MESH_EXE) + " -q -o " + path.string() +
                                  " --element-size 0.0025 --grip-low-length 0.03 --grip-high-start 0.095 --grip-high-length 0.03",
                              &out),
            0)
      << out;
  EXPECT_NE(out.find("smallest dihedral angle"), std::string::npos) << out;
  io::CheckpointReader r(path, {io::Stage::mesh});
  const auto m = r.read_mesh();
  EXPECT_GE(m.tag_index("grip_low"), 0);
  EXPECT_GE(m.tag_index("grip_high"), 0);
  EXPECT_GE(m.tag_index("lateral"), 0);
}

TEST(MeshTool, BadOptionsExitWithTwo) {
  test::TempDir dir;
  std::string out;
  EXPECT_EQ(test::run_command(std::string(SOLIDUS_MESH_EXE) + " -o " + (dir / "m.h5").string() + " --shape sphere", &out), 2);
  EXPECT_EQ(test::run_command(std::string(SOLIDUS_MESH_EXE) + " -o " + (dir / "m.h5").string() + " --shape gmsh", &out), 2)
      << out;
  EXPECT_NE(out.find("--gmsh"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir / "m.h5"));
}
