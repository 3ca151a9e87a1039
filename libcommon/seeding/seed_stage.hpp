#pragma once
/// @brief The seeding stage as a library function (solidus-seed's main() only parses options):
/// reads a heating checkpoint, seeds particles (seeder.hpp), checks their mass and enthalpy
/// against the FE integrals over the region (region_integrals.hpp), and writes a seed
/// checkpoint that carries the mesh and the FE state forward for the hybrid SPH stage.
///
/// Output (/data/0): the chosen heating snapshot's nodal and element fields, the nodal field
/// "in_particle_region" [1], the particles as species `species`; /state/* of the input copied;
/// /series/seed_balance: one row with the FE integrals and the particle sums.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cli/tool.hpp"
#include "seeding/region_integrals.hpp"
#include "seeding/seeder.hpp"

namespace solidus::seeding {

struct SeedStageOptions {
  std::filesystem::path input;              // heating checkpoint (or a mesh one with temperature_C)
  std::filesystem::path output;             // seed checkpoint
  std::filesystem::path material;           // material file
  std::int64_t step = -1;                   // heating snapshot, < 0: the last
  std::string enthalpy_model = "tabulated"; // seed | tabulated
  std::string region = "threshold";         // whole | threshold | box | cylinder
  std::optional<double> threshold_C;        // °C; default: solidus - margin_K
  double margin_K = 20.0;                   // K
  std::vector<double> box_lower, box_upper;        // m, 3 values each
  std::vector<double> cylinder_base, cylinder_axis;  // m, 3 values each
  double cylinder_radius = 0.0;             // m
  std::string lattice = "sc";               // sc | hcp
  double dp = 0.0;                          // m
  double h_factor = 1.3;                    // h = h_factor * dp
  double support_factor = 2.0;              // kernel support / h
  bool couple_to_fe = true;
  std::optional<double> temperature_C;      // uniform temperature for a mesh-stage input, °C
  std::string species = "steel";
};

struct SeedStageSummary {
  std::size_t fluid = 0, coupled = 0;
  double threshold = 0.0;  // K (threshold regions)
  double smoothing_length = 0.0, volume_per_point = 0.0;
  RegionIntegrals fe;          // FE integrals over the region
  RegionIntegrals particles;   // fluid particles: count x lattice volume, sum of m, sum of m H
  double seconds_seeding = 0.0, seconds_integrals = 0.0;
};

// Translates the options to a SeedSpec (InputError naming the option on bad values).
SeedSpec seed_spec_from(const SeedStageOptions& options, const materials::Material& material);

SeedStageSummary run_seed_stage(const SeedStageOptions& options, const cli::ToolContext& context);

// InputError naming `option` unless `name` is of [A-Za-z0-9_.-]+ (it becomes /data/<step>/particles/<name>).
void check_species_name(const std::string& name, const std::string& option);
std::string species_name_problem(const std::string& name);  // "" when the name is fine

// "x,y,z" (m) -> three values; "" -> none. InputError naming `option` otherwise.
std::vector<double> parse_optional_point(const std::string& text, const std::string& option);

// Sums over the fluid particles: volume (count x lattice volume), mass, and enthalpy sum m H.
RegionIntegrals fluid_totals(const SeedResult& result);

}  // namespace solidus::seeding
