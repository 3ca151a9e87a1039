#pragma once
// The porosity stage's library: from one particle snapshot to the void-fraction field, the
// specimen envelope and the table of pores (connected voids inside the envelope that do not
// reach its outside). Method and verification: docs/porosity.md.
#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

#include "mesh/tet_mesh.hpp"
#include "particles/particle_set.hpp"
#include "pores/voxelize.hpp"

namespace solidus::pores {

struct ExtractOptions {
  double voxel_size = 0.0;      // m; 0: half the particle spacing dp
  double void_threshold = 0.5;  // [1]; a voxel is void where phi < this
  double closing_radius = 0.0;  // m; 0: 2 dp (particle-cloud envelope only)
  double min_pore_volume = 0.0; // m^3; smaller enclosed voids are not counted as pores
};

struct Pore {
  std::int64_t id = 0;            // 1..N, by decreasing volume
  std::int64_t voxels = 0;         // voxels with phi < void_threshold
  // m^3: the integrated void fraction, sum of (1 - phi) dV over the pore and the dense shell
  // within one kernel support around it. Since each particle's kernel integrates to its
  // volume, this is the particle volume missing there (a conservation law), free of the
  // shift of the phi = threshold surface on a curved wall.
  double volume = 0.0;
  double voxel_volume = 0.0;       // m^3, voxels * voxel size^3 (the sharp phi < threshold region)
  double equivalent_diameter = 0.0;  // m, of the sphere of equal volume
  Eigen::Vector3d centroid{0, 0, 0}, bbox_min{0, 0, 0}, bbox_max{0, 0, 0};  // m
  double temperature = 0.0;       // K, phi-weighted mean of the interpolated T over the pore (NaN if none)
  double closure_time = 0.0;      // s, NaN where not known
  double closure_temperature = 0.0;  // K, NaN where not known
};

enum class EnvelopeSource { particle_cloud, mesh };
std::string to_string(EnvelopeSource s);

struct PorosityResult {
  KernelFields fields;       // phi and the interpolated fields on the box
  // 1 inside the specimen: the mesh's interior when there is a mesh, else the particle region.
  VoxelMask envelope;
  // 1 where the particles are: their cloud closed morphologically (and clipped by the mesh).
  // Pores are searched here; the rest of the envelope is FE solid, void fraction 0.
  VoxelMask particle_region;
  std::vector<std::int32_t> pore_label;  // per voxel: the id of the counted pore it is in, else 0
  std::vector<Pore> pores;
  EnvelopeSource envelope_source = EnvelopeSource::particle_cloud;
  double particle_spacing = 0.0;  // dp, m
  double closing_radius = 0.0;    // m (as used)
  double void_threshold = 0.5;
  double min_pore_volume = 0.0;   // m^3
  // m^3: the mesh's volume (sum of its tets); without a mesh the particles' volume sum m/rho
  // plus the pore volume (independent of the voxel grid's placement).
  double envelope_volume = 0.0;
  double envelope_voxel_volume = 0.0;  // m^3: the envelope's voxels in the box (grid dependent)
  double pore_volume = 0.0;       // m^3, sum over the pores
  double total_porosity_percent = 0.0;  // 100 * pore_volume / envelope_volume
  // Mean of the void fraction over the envelope: 1 - phi (clamped to [0,1]) in the particle
  // region, 0 in the rest of the mesh (over the envelope's voxels, or the mesh's volume).
  double mean_void_fraction = 0.0;
  // Mean of 1 - phi over the particle region's core, farther than one kernel support (2 h_max)
  // from its outside: without the kernel's truncation at the free surface, which the
  // whole-envelope mean includes.
  double core_void_fraction = 0.0;
  std::int64_t rejected_open_voids = 0;   // void components touching the outside
  std::int64_t rejected_small_voids = 0;  // enclosed voids below min_pore_volume
};

// Runs the whole extraction on `particles` (every particle counts; filter boundary particles
// before). `mesh` (may be null) gives the envelope; `solid_fraction` (may be null) is
// interpolated when given, and so is each of `extra` (may be null).
PorosityResult extract_porosity(const particles::ParticleSet& particles, const mesh::TetMesh* mesh,
                                const std::vector<double>* solid_fraction,
                                const ExtractOptions& options, const ParticleScalars* extra = nullptr);

}  // namespace solidus::pores
