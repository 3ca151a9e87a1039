#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <limits>
#include <numbers>
#include <numeric>

#include "core/error.hpp"
#include "pores/envelope.hpp"
#include "pores/porosity.hpp"
#include "pores/vdb_ops.hpp"

namespace solidus::pores {

std::string to_string(EnvelopeSource s) {
  return s == EnvelopeSource::mesh ? "FE mesh, particle region = closed particle cloud inside it"
                                   : "closed particle cloud";
}

namespace {

// True when a voxel of the component has a face neighbour outside the particle region (or on
// the box face): the void is open to the outside, a surface dent rather than a pore.
bool touches_outside(const VoxelBox& box, const VoxelMask& envelope, const std::vector<std::size_t>& voxels) {
  const std::int64_t nx = box.dims[0], ny = box.dims[1], nz = box.dims[2];
  for (std::size_t c : voxels) {
    const auto [i, j, k] = box.local(c);
    if (i == 0 || j == 0 || k == 0 || i == nx - 1 || j == ny - 1 || k == nz - 1) return true;
    const std::size_t sx = 1, sy = static_cast<std::size_t>(nx), sz = static_cast<std::size_t>(nx * ny);
    if (!envelope[c - sx] || !envelope[c + sx] || !envelope[c - sy] || !envelope[c + sy] ||
        !envelope[c - sz] || !envelope[c + sz])
      return true;
  }
  return false;
}

Pore measure(const KernelFields& f, const std::vector<std::size_t>& voxels) {
  const VoxelBox& box = f.box;
  Pore pore;
  pore.voxels = static_cast<std::int64_t>(voxels.size());
  pore.voxel_volume = double(voxels.size()) * box.voxel_volume();
  Eigen::Vector3d sum(0, 0, 0);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  double wsum = 0.0, wt = 0.0;
  for (std::size_t c : voxels) {
    const auto [i, j, k] = box.local(c);
    const Eigen::Vector3d x = box.centre(i, j, k);
    sum += x;
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
    const double phi = f.volume_fraction[c];
    if (phi > 0.0) {
      wsum += phi;
      wt += phi * double(f.temperature[c]);
    }
  }
  const double half = 0.5 * box.voxel_size;
  pore.centroid = sum / double(voxels.size());
  pore.bbox_min = lo.array() - half;
  pore.bbox_max = hi.array() + half;
  pore.temperature = wsum > 0.0 ? wt / wsum : std::numeric_limits<double>::quiet_NaN();
  pore.closure_time = std::numeric_limits<double>::quiet_NaN();
  pore.closure_temperature = std::numeric_limits<double>::quiet_NaN();
  return pore;
}

// Labels (1..K) the voxels of the kept pores and of the dense shell around them: voxels within
// `reach_voxels` of a pore voxel, inside the envelope's core (`core`), reached by a
// breadth-first search from all pores at once (so a shell voxel goes to the pore whose front
// arrives first, in pore order on ties). Returns the integrated void fraction per pore, m^3.
std::vector<double> integrated_void_volumes(const KernelFields& f, const VoxelMask& core,
                                            const std::vector<std::vector<std::size_t>>& pores,
                                            double reach_voxels) {
  const VoxelBox& box = f.box;
  VoxelMask any_pore(box.count(), 0);
  for (const auto& pv : pores)
    for (std::size_t c : pv) any_pore[c] = 1;
  const std::vector<double> d2 = squared_distance_to(box, any_pore);
  const double reach2 = reach_voxels * reach_voxels;
  std::vector<std::int32_t> label(box.count(), 0);
  std::vector<std::size_t> queue;
  for (std::size_t k = 0; k < pores.size(); ++k)
    for (std::size_t c : pores[k]) {
      label[c] = std::int32_t(k + 1);
      queue.push_back(c);
    }
  const std::int64_t nx = box.dims[0], ny = box.dims[1], nz = box.dims[2];
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::size_t c = queue[head];
    const auto [i, j, k] = box.local(c);
    const std::int64_t nb[6][3] = {{i - 1, j, k}, {i + 1, j, k}, {i, j - 1, k},
                                   {i, j + 1, k}, {i, j, k - 1}, {i, j, k + 1}};
    for (const auto& q : nb) {
      if (q[0] < 0 || q[1] < 0 || q[2] < 0 || q[0] >= nx || q[1] >= ny || q[2] >= nz) continue;
      const std::size_t n = box.index(q[0], q[1], q[2]);
      if (label[n] || !core[n] || d2[n] > reach2) continue;
      label[n] = label[c];
      queue.push_back(n);
    }
  }
  // Sums in voxel order (deterministic).
  std::vector<double> volume(pores.size(), 0.0);
  for (std::size_t c = 0; c < box.count(); ++c)
    if (label[c]) volume[std::size_t(label[c] - 1)] += 1.0 - double(f.volume_fraction[c]);
  for (double& v : volume) v *= box.voxel_volume();
  return volume;
}

}  // namespace

PorosityResult extract_porosity(const particles::ParticleSet& particles, const mesh::TetMesh* mesh,
                                const std::vector<double>* solid_fraction,
                                const ExtractOptions& options, const ParticleScalars* extra) {
  if (!(options.void_threshold > 0.0 && options.void_threshold < 1.0))
    throw InputError("--void-threshold: expected a volume fraction strictly between 0 and 1");
  const std::pair<double, const char*> lengths[] = {{options.voxel_size, "--voxel-size"},
                                                     {options.closing_radius, "--closing-radius"},
                                                     {options.min_pore_volume, "--min-pore-volume"}};
  for (const auto& [v, name] : lengths)
    if (!(std::isfinite(v) && v >= 0.0))
      throw InputError(std::string(name) + ": expected a finite value >= 0, got " + std::to_string(v));
  for (std::size_t j = 0; j < particles.size(); ++j)
    if (!(particles.mass[j] > 0.0 && particles.density[j] > 0.0 && particles.smoothing_length[j] > 0.0))
      throw InputError("particles: mass, density and smoothing_length must be positive (particle " +
                       std::to_string(j) + ")");

  PorosityResult r;
  r.particle_spacing = particle_spacing(particles);
  const double vs = options.voxel_size > 0.0 ? options.voxel_size : 0.5 * r.particle_spacing;
  // A voxel coarser than the particle spacing samples the kernel sums too sparsely for the
  // method: a void of a few missing particles (about dp across) then falls between voxel centres
  // and vanishes, and the surface is a staircase of large steps. (The 1e-9 allows a voxel size
  // typed as dp itself, which the median of (m/rho)^(1/3) may miss by an ulp.)
  if (vs > r.particle_spacing * (1.0 + 1e-9)) {
    char msg[256];
    std::snprintf(msg, sizeof msg,
                  "--voxel-size %.6g m: larger than the particle spacing dp = %.6g m (median (m/rho)^(1/3)); "
                  "expected at most dp (default dp/2)", vs, r.particle_spacing);
    throw InputError(msg);
  }
  r.closing_radius = options.closing_radius > 0.0 ? options.closing_radius : 2.0 * r.particle_spacing;
  r.void_threshold = options.void_threshold;
  r.min_pore_volume = options.min_pore_volume;
  const double radius_voxels = r.closing_radius / vs;

  VoxelizeOptions vo;
  vo.voxel_size = vs;
  vo.margin = std::ceil(radius_voxels) + 2.0;  // double: box_around refuses a margin out of range
  r.fields = voxelize(particles, solid_fraction, vo, extra);
  const VoxelBox& box = r.fields.box;
  const std::size_t n = box.count();

  VoxelMask solid(n);
  const auto threshold = static_cast<float>(options.void_threshold);
  for (std::size_t c = 0; c < n; ++c) solid[c] = r.fields.volume_fraction[c] >= threshold ? 1 : 0;

  r.particle_region = closed_envelope(box, solid, radius_voxels);
  if (mesh != nullptr) {
    // The specimen is the mesh: its surface bounds the particle region, and where the mesh has
    // no particles (the FE solid around a seeded melt) it is dense metal, not void.
    r.envelope = mesh_interior(*mesh, box);
    for (std::size_t c = 0; c < n; ++c) r.particle_region[c] = r.particle_region[c] && r.envelope[c];
    r.envelope_source = EnvelopeSource::mesh;
    r.envelope_volume = mesh::mesh_volume(*mesh);
  } else {
    r.envelope = r.particle_region;
  }

  VoxelMask candidates(n);
  std::int64_t envelope_voxels = 0;
  double void_sum = 0.0;
  for (std::size_t c = 0; c < n; ++c) {
    candidates[c] = (r.particle_region[c] && !solid[c]) ? 1 : 0;
    if (r.envelope[c]) ++envelope_voxels;
    if (r.particle_region[c]) void_sum += std::clamp(1.0 - double(r.fields.volume_fraction[c]), 0.0, 1.0);
  }
  r.envelope_voxel_volume = double(envelope_voxels) * box.voxel_volume();
  // Over the envelope's voxels; with a mesh, the mesh beyond the particle region is void-free
  // FE solid, so the mesh's own volume is the denominator.
  const double void_denominator = mesh != nullptr ? r.envelope_volume : r.envelope_voxel_volume;
  r.mean_void_fraction = void_denominator > 0.0 ? void_sum * box.voxel_volume() / void_denominator : 0.0;

  // The particle region's core: farther than one kernel support from its outside.
  double hmax = 0.0;
  for (double h : particles.smoothing_length) hmax = std::max(hmax, h);
  const double support_voxels = 2.0 * hmax / vs;
  VoxelMask outside(n);
  for (std::size_t c = 0; c < n; ++c) outside[c] = r.particle_region[c] ? 0 : 1;
  const std::vector<double> to_outside = squared_distance_to(box, outside);
  VoxelMask core(n);
  std::int64_t core_voxels = 0;
  double core_void = 0.0;
  for (std::size_t c = 0; c < n; ++c) {
    core[c] = to_outside[c] > support_voxels * support_voxels ? 1 : 0;
    if (core[c]) {
      ++core_voxels;
      core_void += std::clamp(1.0 - double(r.fields.volume_fraction[c]), 0.0, 1.0);
    }
  }
  r.core_void_fraction = core_voxels > 0 ? core_void / double(core_voxels) : 0.0;

  std::vector<std::vector<std::size_t>> enclosed;
  for (auto& component : connected_components(box, candidates)) {
    if (touches_outside(box, r.particle_region, component)) {
      ++r.rejected_open_voids;
      continue;
    }
    enclosed.push_back(std::move(component));
  }
  const std::vector<double> volumes = integrated_void_volumes(r.fields, core, enclosed, support_voxels);
  std::vector<std::size_t> kept;
  for (std::size_t k = 0; k < enclosed.size(); ++k) {
    Pore pore = measure(r.fields, enclosed[k]);
    pore.volume = volumes[k];
    pore.equivalent_diameter = std::cbrt(6.0 * pore.volume / std::numbers::pi);
    if (pore.volume < options.min_pore_volume) {
      ++r.rejected_small_voids;
      continue;
    }
    r.pores.push_back(pore);
    kept.push_back(k);
  }
  // Largest first; components arrive ordered by their first voxel, so ties stay deterministic.
  std::vector<std::size_t> rank(r.pores.size());
  std::iota(rank.begin(), rank.end(), std::size_t{0});
  std::stable_sort(rank.begin(), rank.end(),
                   [&](std::size_t a, std::size_t b) { return r.pores[a].volume > r.pores[b].volume; });
  std::vector<Pore> sorted;
  r.pore_label.assign(n, 0);
  for (std::size_t k = 0; k < rank.size(); ++k) {
    sorted.push_back(r.pores[rank[k]]);
    sorted.back().id = static_cast<std::int64_t>(k + 1);
    for (std::size_t c : enclosed[kept[rank[k]]]) r.pore_label[c] = std::int32_t(k + 1);
    r.pore_volume += sorted.back().volume;
  }
  r.pores = std::move(sorted);
  if (mesh == nullptr) {
    // Without a mesh the specimen is the particles' own volume plus the pores': sum of m/rho
    // (the volumes the kernel sums spread, so the same measure as the pores' integrated void
    // fraction) plus the pore volume. Counting the closed cloud's voxels instead made the
    // denominator depend on where the grid falls on the free surface (a 5 % swing for one ulp
    // of voxel size on a 30^3 lattice) and put the phi = 1/2 surface of a convex body inside it.
    double particle_volume = 0.0;
    for (std::size_t j = 0; j < particles.size(); ++j) particle_volume += particles.mass[j] / particles.density[j];
    r.envelope_volume = particle_volume + r.pore_volume;
  }
  r.total_porosity_percent = r.envelope_volume > 0.0 ? 100.0 * r.pore_volume / r.envelope_volume : 0.0;
  return r;
}

}  // namespace solidus::pores
