#pragma once
// The porosity stage's uses of OpenVDB, behind plain types so that OpenVDB's headers
// (slow to compile) stay in vdb_ops.cpp alone.
#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "mesh/tet_mesh.hpp"
#include "voxel_box.hpp"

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

// Writes the grids of `result` to one .vdb file, atomically (temporary file, rename):
//   porosity        fog volume, 1 - phi clamped to [0,1], active inside the envelope
//   pores           level set (narrow band, 3 voxels each side), negative inside the pores
//   temperature     K, density kg/m^3, solid_fraction [1] (if available): kernel-interpolated,
//                   active where a kernel reaches inside the envelope
void write_vdb(const std::filesystem::path& target, const PorosityResult& result,
               const GridMetadata& metadata);

}  // namespace solidus::pores
