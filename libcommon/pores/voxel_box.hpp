#pragma once
// A dense, axis-aligned block of voxels: the working space of the porosity stage.
// Voxel indices are global (OpenVDB's convention: voxel (i,j,k) has its centre at
// (i,j,k) * voxel_size in metres), so grids written from different boxes line up.
// Voxel (0,0,0) of the box is the global voxel `origin`; storage is x fastest, then y, z.
#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace solidus::pores {

struct VoxelBox {
  std::array<std::int64_t, 3> origin{0, 0, 0};  // global index of the box's first voxel
  std::array<std::int64_t, 3> dims{0, 0, 0};    // voxels along x, y, z
  double voxel_size = 0.0;                      // m

  std::size_t count() const { return static_cast<std::size_t>(dims[0] * dims[1] * dims[2]); }
  std::size_t index(std::int64_t i, std::int64_t j, std::int64_t k) const {
    return static_cast<std::size_t>((k * dims[1] + j) * dims[0] + i);
  }
  // Local (i,j,k) of a linear index.
  std::array<std::int64_t, 3> local(std::size_t n) const {
    const auto nn = static_cast<std::int64_t>(n);
    return {nn % dims[0], (nn / dims[0]) % dims[1], nn / (dims[0] * dims[1])};
  }
  Eigen::Vector3d centre(std::int64_t i, std::int64_t j, std::int64_t k) const {
    return {double(origin[0] + i) * voxel_size, double(origin[1] + j) * voxel_size,
            double(origin[2] + k) * voxel_size};
  }
  double voxel_volume() const { return voxel_size * voxel_size * voxel_size; }
};

// One byte per voxel of a box (0 or 1).
using VoxelMask = std::vector<std::uint8_t>;

}  // namespace solidus::pores
