#pragma once
// The porosity stage's uses of OpenVDB, behind plain types so that OpenVDB's headers
// (slow to compile) stay in vdb_ops.cpp alone.
#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "mesh/tet_mesh.hpp"
#include "pores/voxel_box.hpp"

namespace solidus::pores {

struct PorosityResult;

// 1 for the voxels of `box` whose centre lies inside the closed surface formed by the mesh's
// boundary faces (OpenVDB meshToLevelSet, sign by flood fill).
VoxelMask mesh_interior(const mesh::TetMesh& mesh, const VoxelBox& box);

// Face-connected components of the voxels set in `mask` (OpenVDB
// extractActiveVoxelSegmentMasks), each as sorted linear indices into `box`; the components
// are ordered by their first index, so the order does not depend on threading.
std::vector<std::vector<std::size_t>> connected_components(const VoxelBox& box, const VoxelMask& mask);

// Metadata every grid carries (string values), plus per-grid "unit".
using GridMetadata = std::map<std::string, std::string>;

// Writes the grids of `result` to the .vdb file `path` as it is: the caller passes a temporary
// (AtomicOutput) and renames it once every output of the run is complete.
// Grids are active only in the working box (the particles' kernel supports plus the closing's
// margin), so a mesh that reaches beyond the particles has no voxels there:
//   porosity        fog volume, 1 - phi clamped to [0,1], active in the envelope's voxels
//   pores           level set (narrow band, 3 voxels each side), negative inside the pores
//   temperature     K, density kg/m^3, solid_fraction [1] (if available): kernel-interpolated,
//                   active where a kernel reaches inside the envelope
void write_vdb(const std::filesystem::path& path, const PorosityResult& result,
               const GridMetadata& metadata);

}  // namespace solidus::pores
