// Gmsh MSH 4.1 import: a unit cube in six tetrahedra written by hand in the MSH 4.1 layout
// (entities with physical groups, node and element blocks), read back with its volume,
// physical surface and volume names; malformed files are refused with file:line messages.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "core/error.hpp"
#include "mesh_checks.hpp"
#include "meshing/generators.hpp"
#include "test_support.hpp"

using namespace solidus;

namespace {
// Cube [0,1]^3, Kuhn split into 6 tets; the bottom face (z = 0) is physical surface 1
// "bottom" (two triangles), the volume is physical volume 2 "steel".
const char* cube_msh = R"($MeshFormat
4.1 0 8
$EndMeshFormat
$PhysicalNames
2
2 1 "bottom"
3 2 "steel"
$EndPhysicalNames
$Entities
0 0 1 1
5 0 0 0 1 1 0 1 1
7 0 0 0 1 1 1 1 2
$EndEntities
$Nodes
2 8 1 8
2 5 0 4
1
2
3
4
0 0 0
1 0 0
0 1 0
1 1 0
3 7 0 4
5
6
7
8
0 0 1
1 0 1
0 1 1
1 1 1
$EndNodes
$Elements
2 8 1 8
2 5 2 2
1 1 2 4
2 1 4 3
3 7 4 6
3 1 2 4 8
4 1 2 6 8
5 1 3 4 8
6 1 3 7 8
7 1 5 6 8
8 1 5 7 8
$EndElements
)";
}  // namespace

TEST(Gmsh, ReadsTetrahedraAndPhysicalGroups) {
  test::TempDir dir;
  const auto path = dir / "cube.msh";
  std::ofstream(path) << cube_msh;
  const auto m = meshing::read_gmsh(path);
  EXPECT_EQ(m.tet_count(), 6u);
  EXPECT_EQ(m.node_count(), 8u);
  EXPECT_NEAR(mesh::mesh_volume(m), 1.0, 1e-14);
  ASSERT_EQ(m.region_names.size(), 1u);
  EXPECT_EQ(m.region_names[0], "steel");
  test::SurfaceSums s;
  EXPECT_NEAR(s.area_of(m, "bottom"), 1.0, 1e-14);
  EXPECT_NEAR(s.area_of(m, "untagged"), 5.0, 1e-14);
  const auto sums = test::surface_sums(m);
  EXPECT_LT(sums.area_vector.norm(), 1e-14);
  EXPECT_NEAR(sums.enclosed_volume, 1.0, 1e-14);
}

TEST(Gmsh, RefusesOtherVersionsAndBrokenFiles) {
  test::TempDir dir;
  const auto old = dir / "old.msh";
  std::ofstream(old) << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n";
  try {
    meshing::read_gmsh(old);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("old.msh:2"), std::string::npos) << e.what();
  }
  const auto truncated = dir / "truncated.msh";
  std::string text = cube_msh;
  std::ofstream(truncated) << text.substr(0, text.find("$Elements"));
  EXPECT_THROW(meshing::read_gmsh(truncated), InputError);  // no tetrahedra
  EXPECT_THROW(meshing::read_gmsh(dir / "missing.msh"), InputError);
}

namespace {
// The cube file with `from` replaced by `to` (once); read_gmsh's InputError message, or "(no error)".
std::string gmsh_error(const test::TempDir& dir, const std::string& from, const std::string& to) {
  std::string text = cube_msh;
  const auto at = text.find(from);
  if (at == std::string::npos) return "(test error: '" + from + "' not in the cube file)";
  text.replace(at, from.size(), to);
  const auto path = dir / "cube.msh";
  std::ofstream(path) << text;
  try {
    meshing::read_gmsh(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}
// The 1-based line of the first line of the cube file that equals `row`.
int cube_line(const std::string& row) {
  std::string text = cube_msh;
  const auto at = text.find("\n" + row + "\n");
  return at == std::string::npos ? -1 : 2 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}
}  // namespace

// A flat or repeated tetrahedron, a repeated node tag and corrupt counts are the file's fault:
// InputError naming the file and line (not a generator's RunError, not bad_alloc).
TEST(Gmsh, RefusesBadElementsAndCountsByFileAndLine) {
  test::TempDir dir;
  const std::string file = (dir / "cube.msh").string();
  ASSERT_EQ(gmsh_error(dir, "", ""), "(no error)");
  // Element 9 on the four nodes of the bottom face (z = 0): zero volume.
  const int tet_block = cube_line("3 7 4 6");  // the block's header; element 9 goes on the next line
  auto msg = gmsh_error(dir, "3 7 4 6\n", "3 7 4 7\n9 1 2 3 4\n");
  EXPECT_NE(msg.find(file + ":" + std::to_string(tet_block + 1) + ": tetrahedron is degenerate (volume 0 m^3)"),
            std::string::npos)
      << msg;
  // Element 9 is element 3 (next line) with its nodes in another order.
  msg = gmsh_error(dir, "3 7 4 6\n", "3 7 4 7\n9 8 4 2 1\n");
  EXPECT_NE(msg.find(file + ":" + std::to_string(tet_block + 2) + ": tetrahedron repeats the one on line " +
                     std::to_string(tet_block + 1)),
            std::string::npos)
      << msg;
  msg = gmsh_error(dir, "2 5 0 4\n", "2 5 0 1000000000000000\n");
  EXPECT_NE(msg.find(file + ":" + std::to_string(cube_line("2 5 0 4")) + ": the number of nodes in the block is 1000000000000000, more than"),
            std::string::npos)
      << msg;
  msg = gmsh_error(dir, "2 5 0 4\n", "2 5 0 -1\n");
  EXPECT_NE(msg.find("the number of nodes in the block is -1, expected a count >= 0"), std::string::npos) << msg;
  msg = gmsh_error(dir, "3 7 4 6\n", "3 7 4 -5\n");
  EXPECT_NE(msg.find("the number of elements in the block is -5"), std::string::npos) << msg;
  msg = gmsh_error(dir, "7\n8\n0 0 1", "7\n7\n0 0 1");
  EXPECT_NE(msg.find("node 7 is defined twice"), std::string::npos) << msg;
}

// A node that no tetrahedron uses (Gmsh writes geometry points) is dropped: the FE solvers need
// every node in an element.
TEST(Gmsh, DropsNodesNoTetrahedronUses) {
  test::TempDir dir;
  std::string text = cube_msh;
  const auto replace = [&](const std::string& from, const std::string& to) {
    ASSERT_NE(text.find(from), std::string::npos) << from;
    text.replace(text.find(from), from.size(), to);
  };
  replace("3 7 0 4\n5\n6\n7\n8\n", "3 7 0 5\n5\n6\n7\n8\n9\n");
  replace("1 1 1\n$EndNodes", "1 1 1\n5 5 5\n$EndNodes");
  const auto path = dir / "extra.msh";
  std::ofstream(path) << text;
  const auto m = meshing::read_gmsh(path);
  EXPECT_EQ(m.node_count(), 8u);
  EXPECT_EQ(m.tet_count(), 6u);
  EXPECT_NEAR(mesh::mesh_volume(m), 1.0, 1e-14);
  const auto lumped = mesh::lumped_nodal_volume(m);
  for (double v : lumped) EXPECT_GT(v, 0.0);
  for (const auto& x : m.nodes) EXPECT_LE(x.maxCoeff(), 1.0);
}
