// Every use of OpenVDB in the porosity stage (its headers cost ~20 s of compile time each).
#include "pores/vdb_ops.hpp"

#include <openvdb/openvdb.h>
#if defined(__clang__)
// Debian's libopenvdb is built with gcc, and clang 14 mangles some of its explicitly
// instantiated templates differently (extractActiveVoxelSegmentMasks on a BoolTree: a
// substitution index in the vector's allocator), so clang's call would not link against the
// library's copy. Under clang (build-asan) the templates are instantiated here instead.
#undef OPENVDB_USE_EXPLICIT_INSTANTIATION
#endif
#include <openvdb/tools/LevelSetUtil.h>
#include <openvdb/tools/MeshToVolume.h>
#include <openvdb/tools/TopologyToLevelSet.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "core/error.hpp"
#include "pores/porosity.hpp"

namespace solidus::pores {

namespace {

openvdb::math::Transform::Ptr transform_of(const VoxelBox& box) {
  return openvdb::math::Transform::createLinearTransform(box.voxel_size);
}

openvdb::Coord coord_of(const VoxelBox& box, std::size_t c) {
  const auto [i, j, k] = box.local(c);
  return openvdb::Coord(int(box.origin[0] + i), int(box.origin[1] + j), int(box.origin[2] + k));
}

void ensure_initialized() { openvdb::initialize(); }

// OpenVDB writes a random UUID into every file header (after the magic number, the file
// format version, the library major and minor versions and the grid-offsets flag: 21 bytes,
// then 36 characters). Equal runs must give equal files, so it is replaced by a UUID derived
// from the rest of the file's bytes (two 64-bit FNV-1a hashes with different offsets).
void make_uuid_deterministic(const std::filesystem::path& file) {
  constexpr std::streamoff uuid_at = 21, uuid_len = 36;
  std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
  if (!f) throw RunError(file.string() + ": cannot reopen the written .vdb file");
  std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  if (bytes.size() < std::size_t(uuid_at + uuid_len) || bytes[uuid_at + 8] != '-')
    throw RunError(file.string() + ": unexpected OpenVDB header layout (UUID not at byte 21)");
  std::uint64_t h1 = 14695981039346656037ull, h2 = 1099511628211ull * 7919ull;
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    if (i >= std::size_t(uuid_at) && i < std::size_t(uuid_at + uuid_len)) continue;
    const auto b = static_cast<unsigned char>(bytes[i]);
    h1 = (h1 ^ b) * 1099511628211ull;
    h2 = (h2 ^ b) * 1099511628211ull + 0x9e3779b97f4a7c15ull;
  }
  std::ostringstream hex;
  hex << std::hex << std::setfill('0') << std::setw(16) << h1 << std::setw(16) << h2;
  const std::string s = hex.str();
  const std::string uuid = s.substr(0, 8) + "-" + s.substr(8, 4) + "-" + s.substr(12, 4) + "-" +
                           s.substr(16, 4) + "-" + s.substr(20, 12);
  f.clear();
  f.seekp(uuid_at);
  f.write(uuid.data(), uuid_len);
  if (!f) throw RunError(file.string() + ": cannot rewrite the .vdb header");
}

template <typename GridPtr>
void add_metadata(const GridPtr& grid, const GridMetadata& metadata, const std::string& unit) {
  for (const auto& [key, value] : metadata) grid->insertMeta(key, openvdb::StringMetadata(value));
  grid->insertMeta("unit", openvdb::StringMetadata(unit));
}

}  // namespace

VoxelMask mesh_interior(const mesh::TetMesh& mesh, const VoxelBox& box) {
  ensure_initialized();
  if (mesh.faces.empty()) throw InputError("mesh: no boundary faces, so no specimen surface for the envelope");
  const auto xform = transform_of(box);
  std::vector<openvdb::Vec3s> points;
  points.reserve(mesh.nodes.size());
  for (const auto& x : mesh.nodes) points.emplace_back(float(x.x()), float(x.y()), float(x.z()));  // world space
  std::vector<openvdb::Vec3I> triangles;
  triangles.reserve(mesh.faces.size());
  for (const auto& f : mesh.faces)
    triangles.emplace_back(std::uint32_t(f[0]), std::uint32_t(f[1]), std::uint32_t(f[2]));
  const auto sdf = openvdb::tools::meshToLevelSet<openvdb::FloatGrid>(*xform, points, triangles, 3.0f);

  VoxelMask inside(box.count(), 0);
  const auto nz = box.dims[2];
#pragma omp parallel
  {
    auto acc = sdf->getConstAccessor();
#pragma omp for schedule(static)
    for (std::int64_t k = 0; k < nz; ++k)
      for (std::int64_t j = 0; j < box.dims[1]; ++j)
        for (std::int64_t i = 0; i < box.dims[0]; ++i) {
          const std::size_t c = box.index(i, j, k);
          inside[c] = acc.getValue(coord_of(box, c)) < 0.0f ? 1 : 0;
        }
  }
  return inside;
}

std::vector<std::vector<std::size_t>> connected_components(const VoxelBox& box, const VoxelMask& mask) {
  ensure_initialized();
  openvdb::BoolTree tree(false);
  {
    openvdb::tree::ValueAccessor<openvdb::BoolTree> acc(tree);
    for (std::size_t c = 0; c < mask.size(); ++c)
      if (mask[c]) acc.setValueOn(coord_of(box, c), true);
  }
  std::vector<std::vector<std::size_t>> components;
  if (tree.activeVoxelCount() == 0) return components;
  std::vector<openvdb::BoolTree::Ptr> segments;
  openvdb::tools::extractActiveVoxelSegmentMasks(tree, segments);
  const auto to_index = [&](const openvdb::Coord& q) {
    return box.index(q.x() - box.origin[0], q.y() - box.origin[1], q.z() - box.origin[2]);
  };
  for (const auto& seg : segments) {
    std::vector<std::size_t> voxels;
    for (auto it = seg->cbeginValueOn(); it; ++it) {
      if (it.isVoxelValue()) {
        voxels.push_back(to_index(it.getCoord()));
      } else {  // an active tile: every voxel of its box
        const openvdb::CoordBBox bb = it.getBoundingBox();
        for (auto q = bb.begin(); q; ++q) voxels.push_back(to_index(*q));
      }
    }
    std::sort(voxels.begin(), voxels.end());
    components.push_back(std::move(voxels));
  }
  std::sort(components.begin(), components.end(),
            [](const auto& a, const auto& b) { return a.front() < b.front(); });
  return components;
}

void write_vdb(const std::filesystem::path& path, const PorosityResult& result,
               const GridMetadata& metadata) {
  ensure_initialized();
  const KernelFields& f = result.fields;
  const VoxelBox& box = f.box;
  const auto xform = transform_of(box);
  const std::size_t n = box.count();

  auto porosity = openvdb::FloatGrid::create(0.0f);
  porosity->setName("porosity");
  porosity->setGridClass(openvdb::GRID_FOG_VOLUME);
  auto field_grid = [&](const std::string& name) {
    auto g = openvdb::FloatGrid::create(0.0f);
    g->setName(name);
    g->setGridClass(openvdb::GRID_UNKNOWN);
    return g;
  };
  auto temperature = field_grid("temperature");
  auto density = field_grid("density");
  const bool with_fs = !f.solid_fraction.empty();
  auto solid_fraction = field_grid("solid_fraction");
  std::vector<openvdb::FloatGrid::Ptr> extra_grids;
  std::vector<const KernelFields::Extra*> extra_fields;
  for (const auto& [name, e] : f.extra) {
    extra_grids.push_back(field_grid(name));
    extra_fields.push_back(&e);
  }
  {
    auto ap = porosity->getAccessor();
    auto at = temperature->getAccessor();
    auto ad = density->getAccessor();
    auto af = solid_fraction->getAccessor();
    for (std::size_t c = 0; c < n; ++c) {
      if (!result.envelope[c]) continue;
      const openvdb::Coord q = coord_of(box, c);
      // Dense FE metal where the mesh has no particles.
      ap.setValueOn(q, result.particle_region[c] ? std::clamp(1.0f - f.volume_fraction[c], 0.0f, 1.0f) : 0.0f);
      if (f.volume_fraction[c] > 0.0f) {
        at.setValueOn(q, f.temperature[c]);
        ad.setValueOn(q, f.density[c]);
        if (with_fs) af.setValueOn(q, f.solid_fraction[c]);
      }
      for (std::size_t e = 0; e < extra_grids.size(); ++e) {
        const float v = extra_fields[e]->values[c];
        if (!std::isnan(v)) extra_grids[e]->tree().setValueOn(q, v);
      }
    }
  }

  openvdb::BoolGrid::Ptr pore_mask = openvdb::BoolGrid::create(false);
  {
    auto acc = pore_mask->getAccessor();
    for (std::size_t c = 0; c < n; ++c)
      if (result.pore_label[c] > 0) acc.setValueOn(coord_of(box, c), true);
  }
  pore_mask->setTransform(xform->copy());
  openvdb::FloatGrid::Ptr pores;
  constexpr int half_width = 3;
  if (pore_mask->activeVoxelCount() > 0) {
    pores = openvdb::tools::topologyToLevelSet(*pore_mask, half_width, 0, 0, 0);
  } else {
    pores = openvdb::createLevelSet<openvdb::FloatGrid>(box.voxel_size, half_width);
  }
  pores->setName("pores");
  pores->setGridClass(openvdb::GRID_LEVEL_SET);

  openvdb::GridPtrVec grids;
  add_metadata(porosity, metadata, "1");
  porosity->insertMeta("description", openvdb::StringMetadata(
      "void fraction 1 - sum_j V_j W_ij, clamped to [0,1], inside the specimen envelope"));
  grids.push_back(porosity);
  add_metadata(pores, metadata, "m");
  pores->insertMeta("description", openvdb::StringMetadata(
      "signed distance to the pore surfaces, negative inside the counted pores"));
  grids.push_back(pores);
  add_metadata(temperature, metadata, "K");
  grids.push_back(temperature);
  add_metadata(density, metadata, "kg/m^3");
  grids.push_back(density);
  if (with_fs) {
    add_metadata(solid_fraction, metadata, "1");
    grids.push_back(solid_fraction);
  }
  for (std::size_t e = 0; e < extra_grids.size(); ++e) {
    add_metadata(extra_grids[e], metadata, extra_fields[e]->unit);
    grids.push_back(extra_grids[e]);
  }
  for (auto& g : grids) g->setTransform(xform->copy());

  openvdb::MetaMap file_meta;
  for (const auto& [key, value] : metadata) file_meta.insertMeta(key, openvdb::StringMetadata(value));

  {
    openvdb::io::File file(path.string());
    file.write(grids, file_meta);
    file.close();
  }
  make_uuid_deterministic(path);
}

}  // namespace solidus::pores
