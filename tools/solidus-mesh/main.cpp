// solidus-mesh: tetrahedral meshes of the specimen with tagged boundaries.
//   solidus-mesh -o mesh.h5 --shape cylinder --diameter 0.01 --length 0.125 --element-size 0.001
//   solidus-mesh -o box.h5 --shape box --box-lower 0,0,0 --box-upper 0.02,0.01,0.01
//   solidus-mesh -o part.h5 --shape gmsh --gmsh part.msh
#include "cli/tool.hpp"
#include "meshing/mesh_stage.hpp"

int main(int argc, char** argv) {
  solidus::meshing::MeshStageOptions o;
  return solidus::cli::run_tool(
      argc, argv,
      {"solidus-mesh",
       "Builds a tetrahedral mesh with tagged boundaries (a cylinder with grip contacts, a box, or a "
       "Gmsh MSH 4.1 import), prints its quality, and writes a mesh checkpoint."},
      [&](CLI::App& app) {
        using solidus::cli::positive;
        using solidus::cli::non_negative;
        app.add_option("-o,--output", o.output, "Output mesh checkpoint (.h5)")->required();
        app.add_option("--shape", o.shape, "cylinder | box | gmsh")->capture_default_str()
            ->check(CLI::IsMember({"cylinder", "box", "gmsh"}));
        app.add_option("--diameter", o.diameter, "Cylinder diameter [m]")->capture_default_str()->check(positive());
        app.add_option("--length", o.length, "Cylinder length along z [m]")->capture_default_str()->check(positive());
        app.add_option("--element-size", o.element_size, "Target edge length [m] (cylinder and box)")
            ->capture_default_str()->check(positive());
        app.add_option("--grip-low-start", o.grip_low_start,
                       "Axial start of the low-z grip contact (tag grip_low) [m]")->capture_default_str()->check(non_negative());
        app.add_option("--grip-low-length", o.grip_low_length,
                       "Contact length of the low-z grip [m] (0: no grip tag)")->capture_default_str()->check(non_negative());
        app.add_option("--grip-high-start", o.grip_high_start,
                       "Axial start of the high-z grip contact (tag grip_high) [m]")->capture_default_str()->check(non_negative());
        app.add_option("--grip-high-length", o.grip_high_length,
                       "Contact length of the high-z grip [m] (0: no grip tag)")->capture_default_str()->check(non_negative());
        app.add_option("--box-lower", o.box_lower, "Box lower corner x,y,z [m]")->capture_default_str();
        app.add_option("--box-upper", o.box_upper, "Box upper corner x,y,z [m]")->capture_default_str();
        app.add_option("--gmsh", o.gmsh, "Gmsh MSH 4.1 ASCII file to import (with --shape gmsh)");
      },
      [&](const solidus::cli::ToolContext& ctx) { solidus::meshing::run_mesh_stage(o, ctx); });
}
