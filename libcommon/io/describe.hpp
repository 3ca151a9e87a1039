#pragma once
// A human-readable summary of a checkpoint, in our terms (stage, provenance chain, mesh,
// particles, snapshots, series, solver state) — what solidus-info prints, as vdb_print does
// for VDB files.
#include <string>

#include "io/checkpoint.hpp"

namespace solidus::io {
std::string describe(const CheckpointReader& reader, bool verbose = false);
}  // namespace solidus::io
