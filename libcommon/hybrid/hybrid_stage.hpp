#pragma once
/// @brief The hybrid stage as a library function (behind solidus-sph --input on a seed checkpoint
/// with a mesh, with --material): the seed's particle region split from its FE mesh
/// (particle_region.hpp), the FE solid solved around it with the particles (hybrid_solver.hpp)
/// from the end of heating with the current off, and a Stage::sph checkpoint written with both:
/// each snapshot holds the FE nodal fields and the particles of one time; series "run" (the
/// particles, one row per FE step), "probes", "energy", "control" (the FE part's) and
/// "hybrid_energy" (the balance across the interface); states /state/sph, /state/heat and
/// /state/hybrid for --resume.
#include "cli/tool.hpp"
#include "sph/sph_stage.hpp"

namespace solidus::hybrid {

/// Whether the options ask for the hybrid stage (--fe-solid, and for auto the input). InputError
/// for --fe-solid on without a seed input that has a mesh, or without --material.
bool hybrid_engaged(const sph::SphOptions& options);

sph::SphRunSummary run_hybrid(const sph::SphOptions& options, const cli::ToolContext& context);

}  // namespace solidus::hybrid
