// solidus-pores: porosity of a particle snapshot as OpenVDB grids and a table of pores.
//   solidus-pores --input sph.h5 --output pores.vdb          (writes pores.vdb, pores.csv, pores.pores.h5)
// See docs/porosity.md.
#include <iostream>

#include "pores/pores_stage.hpp"

int main(int argc, char** argv) {
  solidus::cli::wait_passively_unless_told(argv);
  solidus::pores::PoresOptions options;
  return solidus::cli::run_tool(
      argc, argv,
      {"solidus-pores",
       "Porosity extraction: voxelises one particle snapshot of a seed or SPH checkpoint with the "
       "Wendland C2 kernel, finds the specimen envelope (the FE mesh's surface, else the particle "
       "cloud closed morphologically), segments the enclosed voids into pores and writes OpenVDB "
       "grids (porosity fog volume, pores level set, temperature, solid_fraction, density), the "
       "pores table as CSV and an HDF5 summary."},
      [&](CLI::App& app) { solidus::pores::add_pores_options(app, options); },
      [&](const solidus::cli::ToolContext& context) {
        const auto report = solidus::pores::run_pores(options, context);
        std::cout << report.text << std::endl;
      });
}
