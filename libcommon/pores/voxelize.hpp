#pragma once
// Kernel sums of a particle set on a dense voxel box (no OpenVDB here: these are plain arrays
// that the grid writer converts). For every voxel centre x:
//   phi(x)  = sum_j V_j W(x - x_j, h_j),  V_j = m_j / rho_j      (particle volume fraction)
//   f(x)    = sum_j V_j f_j W / phi(x)                           (Shepard interpolation of f)
// with the Wendland C2 kernel. phi is 1 inside a dense particle packing, about 1/2 on its free
// surface and 0 far from every particle, so 1 - phi is the void fraction.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "particles/particle_set.hpp"
#include "pores/voxel_box.hpp"

namespace solidus::pores {

struct KernelFields {
  VoxelBox box;
  std::vector<float> volume_fraction;  // phi [1]; 0 where no kernel reaches
  std::vector<float> temperature;      // K, NaN where phi = 0
  std::vector<float> density;          // kg/m^3, NaN where phi = 0
  std::vector<float> solid_fraction;   // [1], NaN where phi = 0; empty when not given
  // Further per-particle scalars (e.g. niyama), Shepard-interpolated over the particles whose
  // value is finite (NaN marks "not known" for a particle); NaN where none reaches.
  struct Extra {
    std::string unit;
    std::vector<float> values;
  };
  std::map<std::string, Extra> extra;
};

using ParticleScalars = std::map<std::string, particles::ParticleSet::Extra>;

// Largest working box, in voxels. Measured peak memory grows by about 40 bytes per voxel (the
// dense float fields, the masks, the double distance arrays and the OpenVDB grids) and by about
// 50 with --material and --niyama (two more fields and grids), on top of some 50-80 MB for the
// particles and libraries. 1e8 voxels is then about 5 GB: a 24 GiB machine holds it with room
// for what was not measured (many pores' segment masks, a mesh's level set). A fixed number,
// not the machine's memory, so that a run is accepted or refused the same way everywhere.
inline constexpr double peak_bytes_per_voxel = 50.0;
inline constexpr double max_box_voxels = 1e8;

struct VoxelizeOptions {
  double voxel_size = 0.0;   // m (> 0)
  // Extra voxels around the particles' kernel supports (the closing's reach); a double so that
  // an absurd closing radius is refused by the size check, not overflowed into an integer.
  double margin = 0.0;
  // Largest box accepted, in voxels (a guard against a voxel size far too small).
  double max_voxels = max_box_voxels;
};

// The box that holds every particle's kernel support plus `margin` voxels on each side.
VoxelBox box_around(const particles::ParticleSet& p, const VoxelizeOptions& options);

// Kernel sums on box_around(p, options). `solid_fraction` (per particle) may be null.
// Deterministic: each voxel adds its particles in one fixed order (sorted by z, then index)
// whatever the number of threads.
KernelFields voxelize(const particles::ParticleSet& p, const std::vector<double>* solid_fraction,
                      const VoxelizeOptions& options, const ParticleScalars* extra = nullptr);

// The particle spacing: the median of (m/rho)^(1/3) over the set, m.
double particle_spacing(const particles::ParticleSet& p);

}  // namespace solidus::pores
