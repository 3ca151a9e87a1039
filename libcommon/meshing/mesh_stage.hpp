#pragma once
// The solidus-mesh stage as a library function: builds (cylinder, box) or imports (Gmsh) a
// tetrahedral mesh, prints its quality summary, and writes a Stage::mesh checkpoint with the
// quality figures as attributes of /mesh.
#include <filesystem>
#include <ostream>
#include <string>

#include "cli/tool.hpp"
#include "meshing/generators.hpp"

namespace solidus::meshing {

struct MeshStageOptions {
  std::filesystem::path output;
  std::string shape = "cylinder";  // cylinder | box | gmsh
  // cylinder
  double diameter = 0.010, length = 0.125, element_size = 0.001;  // m
  double grip_low_start = 0.0, grip_low_length = 0.040;           // m
  double grip_high_start = 0.085, grip_high_length = 0.040;       // m
  // box
  std::string box_lower = "0,0,0", box_upper = "0.01,0.01,0.01";  // m
  // gmsh
  std::filesystem::path gmsh;
};

mesh::TetMesh build_mesh(const MeshStageOptions& o);
void print_quality(std::ostream& out, const Quality& q);
void run_mesh_stage(const MeshStageOptions& o, const cli::ToolContext& ctx);

}  // namespace solidus::meshing
