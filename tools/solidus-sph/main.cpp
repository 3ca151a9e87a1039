// solidus-sph: weakly compressible SPH flow (seed Eqs. 4-6) of a scene or a seed checkpoint.
//   solidus-sph --config cases/dam-break/dam-break-2d.ini --output runs/dam-break-2d.h5
//   solidus-sph --input seed.h5 --sound-speed 30 --end-time 0.5 --output sph.h5
//   solidus-sph --config ... --resume sph.h5 --end-time 1.0 --output sph.h5
// See docs/sph.md.
//   mpirun -np 4 solidus-sph ...  (the MPI build, SOLIDUS_MPI; docs/sph.md)
#include "hybrid/hybrid_stage.hpp"
#include "parallel/communicator.hpp"
#include "sph/sph_stage.hpp"

int main(int argc, char** argv) {
  solidus::cli::wait_passively_unless_told(argv);
  solidus::parallel::Session mpi(argc, argv);
  solidus::sph::SphOptions options;
  return mpi.finish(solidus::cli::run_tool(
      argc, argv,
      {"solidus-sph",
       "Weakly compressible SPH (continuity, momentum with Monaghan artificial viscosity, Tait "
       "equation of state, dynamic boundary particles) of a scene described by the options or of "
       "a seed checkpoint's particles; on a seed checkpoint with its mesh and a --material, with the FE "
       "solid around them (the hybrid stage: --fe-solid). Writes a Stage::sph checkpoint with particle snapshots, the "
       "'run' series and the state for --resume. Stops itself on a blow-up (exit 1), keeping its "
       "last good snapshot."},
      [&](CLI::App& app) { solidus::sph::add_sph_options(app, options); },
      [&](const solidus::cli::ToolContext& context) {
        // A seed checkpoint with its mesh, and heat: the FE solid is solved around the particles.
        if (solidus::hybrid::hybrid_engaged(options))
          solidus::hybrid::run_hybrid(options, context);
        else
          solidus::sph::run_sph(options, context);
      }));
}
