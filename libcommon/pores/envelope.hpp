#pragma once
// The specimen envelope: which voxels are inside the specimen, so that a void there is a pore
// and a void outside is just air. Two sources:
//   - the particle cloud, closed morphologically: the solid voxels (phi >= threshold) are
//     dilated by a ball of the closing radius, everything the outside cannot reach through
//     the dilated set is filled in (so an internal pore of any size is inside), and the result
//     is eroded by the same ball. Gaps in the free surface narrower than the closing radius
//     are bridged; a dent wider than it stays outside.
//   - the FE mesh's outer surface (mesh_interior in vdb_ops.hpp), when the checkpoint has one.
// Plain arrays, no OpenVDB; distances use an exact Euclidean distance transform.
#include <cstdint>
#include <vector>

#include "pores/voxel_box.hpp"

namespace solidus::pores {

// Squared Euclidean distance, in voxel units^2, from each voxel to the nearest voxel whose
// mask is 1 (Felzenszwalb & Huttenlocher 2012, separable exact transform). Voxels farther than
// any voxel of the box get a value above every real distance.
std::vector<double> squared_distance_to(const VoxelBox& box, const VoxelMask& target);

// Voxels reachable from the faces of the box through voxels whose `barrier` is 0
// (6-connected flood fill).
VoxelMask exterior_of(const VoxelBox& box, const VoxelMask& barrier);

// The morphological closing of `solid` by a ball of `radius_voxels`, with every region the
// outside cannot reach filled in. Needs `solid` to stay radius_voxels + 1 voxels away from the
// box faces (voxelize's margin).
VoxelMask closed_envelope(const VoxelBox& box, const VoxelMask& solid, double radius_voxels);

}  // namespace solidus::pores
