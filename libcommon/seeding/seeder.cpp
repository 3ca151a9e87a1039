#include "seeding/seeder.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "seeding/coupling.hpp"

namespace solidus::seeding {

namespace {

// Beyond this the lattice index arithmetic and the occupancy map stop being sensible for one
// run (and the particle arrays would not fit memory anyway).
constexpr std::int64_t max_lattice_points = std::int64_t(4) << 30;

struct FluidPoint {
  std::int64_t i, j, k;
  Eigen::Vector3d x;
  double t;
  mesh::Index tet;
};

}  // namespace

SeedResult seed_particles(const TetLocator& locator, const std::vector<double>& nodal_t,
                          const materials::Material& material,
                          const materials::EnthalpyRelation& enthalpy, const SeedSpec& spec) {
  const mesh::TetMesh& mesh = locator.mesh();
  if (nodal_t.size() != mesh.nodes.size()) {
    throw InputError("temperature: expected " + std::to_string(mesh.nodes.size()) +
                     " nodal values (one per mesh node), got " + std::to_string(nodal_t.size()));
  }
  if (!(spec.h_factor > 0.0) || !std::isfinite(spec.h_factor)) throw InputError("--h-factor: expected a finite number > 0");
  if (!(spec.support_factor > 0.0) || !std::isfinite(spec.support_factor))
    throw InputError("--support-factor: expected a finite number > 0");
  const Region region(spec.region);
  // The lattice is anchored at the mesh's lower corner (half a step in), whatever the region,
  // so a sub-region's particles are a subset of the whole mesh's.
  const Lattice lattice(spec.lattice, spec.spacing, locator.lower() + 0.5 * Eigen::Vector3d::Constant(spec.spacing));

  SeedResult result;
  result.volume_per_point = lattice.volume_per_point();
  result.smoothing_length = spec.h_factor * spec.spacing;
  result.layer_thickness = spec.support_factor * result.smoothing_length;

  Eigen::Vector3d lower, upper;
  region.bounding_box(mesh, nodal_t, lower, upper);
  const IndexBox box = lattice.indices_covering(lower, upper);
  if (box.size() > max_lattice_points) {
    throw InputError("--dp: " + std::to_string(box.size()) + " lattice points to test in the region's box; expected at most " +
                     std::to_string(max_lattice_points) + " (increase dp or clip the region)");
  }
  result.lattice_points_tested = box.size();

  // Each k-layer of the lattice is one task; layers are concatenated in order afterwards.
  const std::int64_t layers = box.empty() ? 0 : box.count(2);
  std::vector<std::vector<FluidPoint>> per_layer(static_cast<std::size_t>(layers));
#pragma omp parallel for schedule(dynamic, 1)
  for (std::int64_t kk = 0; kk < layers; ++kk) {
    const std::int64_t k = box.lower[2] + kk;
    auto& out = per_layer[kk];
    for (std::int64_t j = box.lower[1]; j <= box.upper[1]; ++j)
      for (std::int64_t i = box.lower[0]; i <= box.upper[0]; ++i) {
        const Eigen::Vector3d x = lattice.point(i, j, k);
        if ((x.array() < lower.array()).any() || (x.array() > upper.array()).any()) continue;
        const auto loc = locator.locate(x);
        if (!loc) continue;  // outside the mesh
        const double t = interpolate(mesh.tets[loc->tet], loc->weights, nodal_t);
        if (!region.contains(x, t)) continue;
        out.push_back({i, j, k, x, t, loc->tet});
      }
  }
  std::size_t nfluid = 0;
  for (const auto& l : per_layer) nfluid += l.size();

  LatticeOccupancy occupancy(lattice, box);
  std::vector<std::uint8_t> element_holds_fluid(mesh.tets.size(), 0);
  result.fluid_tets.reserve(nfluid);
  for (const auto& l : per_layer)
    for (const auto& p : l) {
      occupancy.mark(p.i, p.j, p.k);
      element_holds_fluid[p.tet] = 1;
      result.fluid_tets.push_back(p.tet);
    }

  result.node_in_region.resize(mesh.nodes.size());
  for (std::size_t n = 0; n < mesh.nodes.size(); ++n) {
    result.node_in_region[n] = region.contains(mesh.nodes[n], nodal_t[n]) ? 1 : 0;
  }
  std::vector<mesh::Index> coupled;
  if (spec.couple_to_fe && nfluid > 0) {
    coupled = coupled_nodes(mesh, result.node_in_region, element_holds_fluid, occupancy, result.layer_thickness);
  }
  const std::vector<double> node_volume = coupled.empty() ? std::vector<double>{} : mesh::lumped_nodal_volume(mesh);

  result.fluid = nfluid;
  result.coupled = coupled.size();
  auto& ps = result.particles;
  const std::size_t n = nfluid + coupled.size();
  ps.resize(n);
  std::vector<double> volume(n);
  {
    std::size_t idx = 0;
    for (const auto& l : per_layer)
      for (const auto& p : l) {
        ps.x[idx] = p.x.x();
        ps.y[idx] = p.x.y();
        ps.z[idx] = p.x.z();
        ps.temperature[idx] = p.t;
        ps.kind[idx] = static_cast<std::int8_t>(particles::Kind::fluid);
        ps.node_id[idx] = -1;
        volume[idx] = result.volume_per_point;
        ++idx;
      }
    for (const mesh::Index node : coupled) {
      // Exactly at the node: the coupled particle is the node, as the FE stage sees it.
      ps.x[idx] = mesh.nodes[node].x();
      ps.y[idx] = mesh.nodes[node].y();
      ps.z[idx] = mesh.nodes[node].z();
      ps.temperature[idx] = nodal_t[node];
      ps.kind[idx] = static_cast<std::int8_t>(particles::Kind::fe_coupled);
      ps.node_id[idx] = node;
      volume[idx] = node_volume[node];
      ++idx;
    }
  }
  // Material state, one particle at a time (independent, so thread-count invariant).
#pragma omp parallel for schedule(static)
  for (std::int64_t p = 0; p < std::int64_t(n); ++p) {
    const double t = ps.temperature[p];
    const double rho = material.density(t);
    ps.vx[p] = ps.vy[p] = ps.vz[p] = 0.0;
    ps.density[p] = rho;
    ps.mass[p] = rho * volume[p];
    ps.enthalpy[p] = enthalpy.enthalpy(t);
    ps.smoothing_length[p] = result.smoothing_length;
    ps.id[p] = static_cast<std::uint64_t>(p);
  }
  return result;
}

}  // namespace solidus::seeding
