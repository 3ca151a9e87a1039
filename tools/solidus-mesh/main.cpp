// solidus-mesh: tetrahedral meshes of the specimen with tagged boundaries.
//   solidus-mesh -o mesh.h5 --shape cylinder --diameter 0.01 --length 0.125 --element-size 0.001
//   solidus-mesh -o box.h5 --shape box --box-lower 0,0,0 --box-upper 0.02,0.01,0.01
//   solidus-mesh -o part.h5 --shape gmsh --gmsh part.msh
#include <functional>
#include <string>
#include <vector>

#include "cli/tool.hpp"
#include "core/error.hpp"
#include "meshing/mesh_stage.hpp"

int main(int argc, char** argv) {
  solidus::meshing::MeshStageOptions o;
  const solidus::meshing::MeshStageOptions defaults;
  // Options of one shape, to refuse them with another: given (on the command line or in a
  // --config) with a value other than the default. A stored config lists every option with its
  // value, so a default there is not a contradiction.
  struct ShapeOption {
    CLI::Option* option;
    const char* shape;
    std::function<bool()> is_default;
  };
  std::vector<ShapeOption> shape_options;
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
        auto of = [&](CLI::Option* opt, const char* shape, std::function<bool()> is_default) {
          shape_options.push_back({opt, shape, std::move(is_default)});
        };
        of(app.add_option("--diameter", o.diameter, "Cylinder diameter [m]")->capture_default_str()->check(positive()),
           "cylinder", [&] { return o.diameter == defaults.diameter; });
        of(app.add_option("--length", o.length, "Cylinder length along z [m]")->capture_default_str()->check(positive()),
           "cylinder", [&] { return o.length == defaults.length; });
        of(app.add_option("--element-size", o.element_size, "Target edge length [m] (cylinder and box)")
               ->capture_default_str()->check(positive()),
           "cylinder|box", [&] { return o.element_size == defaults.element_size; });
        of(app.add_option("--grip-low-start", o.grip_low_start,
                          "Axial start of the low-z grip contact (tag grip_low) [m]")->capture_default_str()->check(non_negative()),
           "cylinder", [&] { return o.grip_low_start == defaults.grip_low_start; });
        of(app.add_option("--grip-low-length", o.grip_low_length,
                          "Contact length of the low-z grip [m] (0: no grip tag)")->capture_default_str()->check(non_negative()),
           "cylinder", [&] { return o.grip_low_length == defaults.grip_low_length; });
        of(app.add_option("--grip-high-start", o.grip_high_start,
                          "Axial start of the high-z grip contact (tag grip_high) [m]")->capture_default_str()->check(non_negative()),
           "cylinder", [&] { return o.grip_high_start == defaults.grip_high_start; });
        of(app.add_option("--grip-high-length", o.grip_high_length,
                          "Contact length of the high-z grip [m] (0: no grip tag)")->capture_default_str()->check(non_negative()),
           "cylinder", [&] { return o.grip_high_length == defaults.grip_high_length; });
        of(app.add_option("--box-lower", o.box_lower, "Box lower corner x,y,z [m]")->capture_default_str(), "box",
           [&] { return o.box_lower == defaults.box_lower; });
        of(app.add_option("--box-upper", o.box_upper, "Box upper corner x,y,z [m]")->capture_default_str(), "box",
           [&] { return o.box_upper == defaults.box_upper; });
        of(app.add_option("--gmsh", o.gmsh, "Gmsh MSH 4.1 ASCII file to import (with --shape gmsh)"), "gmsh",
           [&] { return o.gmsh.empty(); });
      },
      [&](const solidus::cli::ToolContext& ctx) {
        for (const auto& s : shape_options) {
          const std::string shapes = s.shape;
          const bool used = ("|" + shapes + "|").find("|" + o.shape + "|") != std::string::npos;
          if (!used && s.option->count() > 0 && !s.is_default())
            throw solidus::InputError(s.option->get_name() + ": not used with --shape " + o.shape + " (only with --shape " +
                                      (shapes == "cylinder|box" ? std::string("cylinder or box") : shapes) + ")");
        }
        solidus::meshing::run_mesh_stage(o, ctx);
      });
}
