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
#include "voxel_box.hpp"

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

struct VoxelizeOptions {
  double voxel_size = 0.0;   // m (> 0)
  std::int64_t margin = 0;   // extra voxels around the particles' kernel supports
  // Largest box accepted, in voxels (a guard against a voxel size far too small).
  std::size_t max_voxels = 600'000'000;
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
