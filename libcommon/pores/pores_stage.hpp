#pragma once
// solidus-pores as a library function (GDAL style): read a seed or SPH checkpoint, extract the
// porosity of one particle snapshot and write the .vdb grids, the pores table (CSV) and the
// HDF5 summary (a Stage::pores checkpoint). main.cpp only parses options and calls run_pores.
#include <cstdint>
#include <filesystem>
#include <string>

#include "cli/tool.hpp"
#include "pores/porosity.hpp"

namespace solidus::pores {

struct PoresOptions {
  std::filesystem::path input;    // Stage::seed or Stage::sph checkpoint
  std::filesystem::path output;   // the .vdb file
  std::filesystem::path table;    // CSV; empty: the output with extension .csv
  std::filesystem::path summary;  // HDF5; empty: the output with extension .pores.h5
  std::string species;            // empty: the first species of the step
  std::int64_t step = -1;         // < 0: the last step
  std::filesystem::path material; // optional: solid fraction from its solidus/liquidus
  bool include_boundary = false;  // count dynamic boundary particles as specimen material
  bool include_coupled = false;   // count FE-coupled particles (always, when there is no mesh)
  bool niyama = false;            // Niyama grid and pore closure times from the series (needs material)
  ExtractOptions extract;
};

void add_pores_options(CLI::App& app, PoresOptions& options);

struct PoresReport {
  PorosityResult result;
  std::filesystem::path vdb, table, summary;
  std::int64_t step = 0;
  double time = 0.0;       // s
  std::string species;
  std::size_t particles = 0;
  std::string notes;       // e.g. why a grid was omitted
  std::string text;        // the one-paragraph summary printed on stdout
};

PoresReport run_pores(const PoresOptions& options, const cli::ToolContext& context);

// The pores table as CSV text (header with units, one row per pore).
std::string pores_csv(const PorosityResult& result);

}  // namespace solidus::pores
