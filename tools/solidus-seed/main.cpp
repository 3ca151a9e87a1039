// solidus-seed: the seeding stage. Reads a heating checkpoint, puts SPH particles on a lattice
// in the molten and mushy zone (or a region given), each with its temperature interpolated
// from the FE nodal result, fixes particles to the FE nodes around that zone, and writes a
// seed checkpoint carrying the mesh and FE state forward. The work is
// solidus::seeding::run_seed_stage (libcommon/seeding/seed_stage.hpp); this file parses.
//
// Sample run:
//   solidus-seed --input heat.h5 --output seed.h5 --material cases/materials/c45.csv --dp 2e-4
#include "cli/tool.hpp"
#include "seeding/seed_stage.hpp"

int main(int argc, char** argv) {
  solidus::cli::wait_passively_unless_told(argv);
  using solidus::seeding::SeedStageOptions;
  SeedStageOptions o;
  double threshold_C = 0.0, temperature_C = 0.0;
  CLI::Option* threshold_opt = nullptr;
  CLI::Option* temperature_opt = nullptr;
  bool no_coupling = false;
  // Points as "x,y,z" text, so an unset one round-trips through the resolved --config.
  std::string box_lower_text, box_upper_text, cyl_base_text, cyl_axis_text;

  const solidus::cli::ToolInfo info{
      "solidus-seed",
      "Seeds SPH particles from an FE heating result: a simple cubic or hexagonal close-packed "
      "lattice of spacing dp in the region asked for (by default where T >= solidus - margin), "
      "each particle's temperature interpolated by the shape functions of the tetrahedron that "
      "holds it, mass rho(T) x lattice volume, enthalpy H(T); particles fixed to the FE nodes "
      "around the region (the seed's FE-SPH coupling). Writes a seed checkpoint with the mesh "
      "and FE state carried forward."};

  auto add_options = [&](CLI::App& app) {
    app.add_option("--input,-i", o.input, "Heating checkpoint (stage heat; or stage mesh with --temperature-C)")
        ->required()->check(CLI::ExistingFile);
    app.add_option("--output,-o", o.output, "Seed checkpoint to write (an .xmf is written beside it)")->required();
    app.add_option("--material,-m", o.material, "Material file (docs/materials.md)")
        ->required()->check(CLI::ExistingFile);
    app.add_option("--step", o.step, "Heating snapshot to seed from [step number]; -1 = the last (heat-stage input)")
        ->capture_default_str();
    app.add_option("--enthalpy-model", o.enthalpy_model,
                   "H(T): 'tabulated' (integral of the c_p table + latent heat) or 'seed' (Eqs. 9-10)")
        ->check(CLI::IsMember({"tabulated", "seed"}))->capture_default_str();
    app.add_option("--region", o.region,
                   "Where particles go: threshold (T >= --threshold-C), whole, box, cylinder")
        ->check(CLI::IsMember({"threshold", "whole", "box", "cylinder"}))->capture_default_str();
    threshold_opt = app.add_option("--threshold-C", threshold_C,
                                   "Region threshold [degC] (--region threshold); default: the material's solidus - --margin-K")
                        ->default_str("")->check(solidus::cli::celsius());
    app.add_option("--margin-K", o.margin_K,
                   "Default threshold below the solidus [K] (keeps a rim of solid around the mushy zone; not with --threshold-C)")
        ->check(solidus::cli::non_negative())->capture_default_str();
    app.add_option("--box-lower", box_lower_text, "Clip box lower corner x,y,z [m] (--region box)")
        ->default_str("");
    app.add_option("--box-upper", box_upper_text, "Clip box upper corner x,y,z [m] (--region box)")
        ->default_str("");
    app.add_option("--cylinder-base", cyl_base_text, "Clip cylinder: centre of one end x,y,z [m] (--region cylinder)")
        ->default_str("");
    app.add_option("--cylinder-axis", cyl_axis_text,
                   "Clip cylinder: vector from that end's centre to the other's x,y,z [m] (--region cylinder)")
        ->default_str("");
    app.add_option("--cylinder-radius", o.cylinder_radius, "Clip cylinder radius [m] (--region cylinder)")
        ->default_str("")->check(solidus::cli::positive());
    app.add_option("--lattice", o.lattice, "Lattice: sc (simple cubic) or hcp (hexagonal close-packed)")
        ->check(CLI::IsMember({"sc", "hcp"}))->capture_default_str();
    app.add_option("--dp", o.dp, "Lattice spacing (nearest-neighbour distance) [m]")
        ->required()->check(solidus::cli::positive())->default_str("");
    app.add_option("--h-factor", o.h_factor,
                   "Smoothing length h = h-factor x dp [1]; 1.3 gives ~74 neighbours within 2h on a cubic lattice")
        ->check(solidus::cli::positive())->capture_default_str();
    app.add_option("--support-factor", o.support_factor,
                   "Kernel support radius / h [1] (2 for the cubic spline and Wendland C2); the coupled layer's reach")
        ->check(solidus::cli::positive())->capture_default_str();
    app.add_flag("--no-coupling", no_coupling, "Do not fix particles to FE nodes around the region");
    temperature_opt = app.add_option("--temperature-C", temperature_C,
                                     "Uniform temperature [degC] for a mesh-stage input (tests; no default)")
                        ->default_str("")->check(solidus::cli::celsius());
    app.add_option("--species", o.species, "Particle species name in the checkpoint (letters, digits, _ . -)")
        ->capture_default_str()
        ->check(CLI::Validator([](std::string& name) { return solidus::seeding::species_name_problem(name); }, "NAME"));
  };

  auto run = [&](const solidus::cli::ToolContext& ctx) {
    if (threshold_opt->count() > 0) o.threshold_C = threshold_C;
    if (temperature_opt->count() > 0) o.temperature_C = temperature_C;
    o.couple_to_fe = !no_coupling;
    using solidus::seeding::parse_optional_point;
    o.box_lower = parse_optional_point(box_lower_text, "--box-lower");
    o.box_upper = parse_optional_point(box_upper_text, "--box-upper");
    o.cylinder_base = parse_optional_point(cyl_base_text, "--cylinder-base");
    o.cylinder_axis = parse_optional_point(cyl_axis_text, "--cylinder-axis");
    // The stage reports its counts and the mass/enthalpy balance through ctx.progress.
    solidus::seeding::run_seed_stage(o, ctx);
  };
  return solidus::cli::run_tool(argc, argv, info, add_options, run);
}
