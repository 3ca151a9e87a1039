#include "hybrid/particle_region.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <type_traits>
#include <unordered_set>

#include "core/error.hpp"
#include "core/format.hpp"
#include "seeding/tet_shape.hpp"

namespace solidus::hybrid {

namespace {

// Lattice coordinates packed into one key (each within +-2^20 of the anchor).
std::int64_t pack(std::int64_t i, std::int64_t j, std::int64_t k) {
  constexpr std::int64_t off = std::int64_t(1) << 20;
  return ((k + off) << 42) | ((j + off) << 21) | (i + off);
}

// Every face of the mesh's tetrahedra (its nodes sorted) and the tetrahedra that have it: one for
// a boundary face, two inside.
std::map<std::array<mesh::Index, 3>, std::vector<std::size_t>> tets_of_faces(const mesh::TetMesh& mesh) {
  static const int local[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
  std::map<std::array<mesh::Index, 3>, std::vector<std::size_t>> out;
  for (std::size_t e = 0; e < mesh.tets.size(); ++e)
    for (const auto& l : local) {
      std::array<mesh::Index, 3> v{mesh.tets[e][l[0]], mesh.tets[e][l[1]], mesh.tets[e][l[2]]};
      std::sort(v.begin(), v.end());
      out[v].push_back(e);
    }
  return out;
}

// The point of triangle (a, b, c) nearest to p, as barycentric weights (Ericson, Real-Time
// Collision Detection, 5.1.5).
std::array<double, 3> nearest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                          const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return {1, 0, 0};
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return {0, 1, 0};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    return {1 - v, v, 0};
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return {0, 0, 1};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    return {1 - w, 0, w};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {0, 1 - w, w};
  }
  const double denom = 1.0 / (va + vb + vc), v = vb * denom, w = vc * denom;
  return {1 - v - w, v, w};
}

// Appends to `to` a copy of particle `from` of `p`.
void append_copy(sph::ParticleArrays& to, sph::ParticleArrays& p, std::size_t from) {
  std::vector<const void*> sources;
  sph::ParticleArrays::for_each_field(p, [&](const sph::FieldInfo&, auto& v) { sources.push_back(&v); });
  std::size_t k = 0;
  sph::ParticleArrays::for_each_field(to, [&](const sph::FieldInfo&, auto& v) {
    const auto& src = *static_cast<const std::remove_reference_t<decltype(v)>*>(sources[k++]);
    v.push_back(src[from]);
  });
}

}  // namespace

ParticleRegion split_particle_region(const mesh::TetMesh& mesh, const seeding::TetLocator& locator,
                                     const std::vector<double>& nodal_t, const std::vector<double>& in_region,
                                     const materials::Material& material, const materials::EnthalpyRelation& enthalpy,
                                     double dp, double h, const std::vector<fem::SurfaceLoss>& losses,
                                     sph::ParticleArrays& p, const std::string& file) {
  ParticleRegion r;
  r.dp = dp;
  r.elements.assign(mesh.tet_count(), 0);
  std::size_t owned = 0;
  for (std::size_t e = 0; e < mesh.tet_count(); ++e) {
    bool all = true;
    for (auto n : mesh.tets[e]) all = all && in_region[n] > 0.5;
    r.elements[e] = all ? 1 : 0;
    owned += all;
  }
  if (owned == 0)
    throw InputError(file + ": no element lies wholly in the particle region (in_particle_region at all four "
                     "nodes): the hybrid stage needs at least one (seed a larger region, or refine the mesh there)");

  // The lattice: anchored at the first fluid particle; every fluid particle must sit on it.
  std::size_t first = p.size();
  for (std::size_t i = 0; i < p.size() && first == p.size(); ++i)
    if (p.kind[i] == sph::Kind::fluid) first = i;
  if (first == p.size()) throw InputError(file + ": no fluid particles");
  const Eigen::Vector3d anchor(p.x[first], p.y[first], p.z[first]);
  auto lattice_index = [&](const Eigen::Vector3d& x, std::array<std::int64_t, 3>& ijk) {
    bool on = true;
    for (int a = 0; a < 3; ++a) {
      const double s = (x[a] - anchor[a]) / dp;
      ijk[a] = std::llround(s);
      on = on && std::abs(s - double(ijk[a])) < 1e-6;
    }
    return on;
  };

  // Fluid particles in the particle elements stay; the rest of the seed's go (FE material now).
  sph::ParticleArrays out;
  std::unordered_set<std::int64_t> fluid_keys;
  std::vector<std::array<std::int64_t, 3>> fluid_ijk;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != sph::Kind::fluid) continue;
    const Eigen::Vector3d x(p.x[i], p.y[i], p.z[i]);
    std::array<std::int64_t, 3> ijk;
    if (!lattice_index(x, ijk))
      throw InputError(file + ": particle " + std::to_string(p.id[i]) +
                       " is off the simple cubic lattice of the first fluid particle (spacing " + format_g(dp) +
                       " m): the hybrid stage needs a seed of --lattice sc");
    const auto loc = locator.locate(x);
    if (!loc || !r.elements[std::size_t(loc->tet)]) {
      ++r.seeded_fluid_to_fe;
      continue;
    }
    append_copy(out, p, i);
    fluid_keys.insert(pack(ijk[0], ijk[1], ijk[2]));
    fluid_ijk.push_back(ijk);
  }
  r.fluid = out.size();
  if (r.fluid == 0) throw InputError(file + ": no fluid particle lies in an element wholly in the particle region");

  // The ghost layer: lattice points within 2h of a fluid particle, in the mesh, outside the
  // particle elements; in lattice order (k, j, i), whatever order the candidates came in.
  const std::int64_t reach = std::int64_t(std::floor(2.0 * h / dp));
  std::vector<std::array<std::int64_t, 3>> candidates;
  {
    std::unordered_set<std::int64_t> seen;
    for (const auto& c : fluid_ijk)
      for (std::int64_t dk = -reach; dk <= reach; ++dk)
        for (std::int64_t dj = -reach; dj <= reach; ++dj)
          for (std::int64_t di = -reach; di <= reach; ++di) {
            if (double(di * di + dj * dj + dk * dk) * dp * dp >= 4.0 * h * h) continue;
            const std::array<std::int64_t, 3> q{c[0] + di, c[1] + dj, c[2] + dk};
            const std::int64_t key = pack(q[0], q[1], q[2]);
            if (fluid_keys.count(key) || !seen.insert(key).second) continue;
            candidates.push_back(q);
          }
  }
  std::sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) {
    return std::tie(a[2], a[1], a[0]) < std::tie(b[2], b[1], b[0]);
  });
  r.ghost_of_id.assign(r.fluid, seeding::Location{});
  const double volume = dp * dp * dp;
  for (const auto& q : candidates) {
    const Eigen::Vector3d x = anchor + dp * Eigen::Vector3d(double(q[0]), double(q[1]), double(q[2]));
    const auto loc = locator.locate(x);
    if (!loc || r.elements[std::size_t(loc->tet)]) continue;  // outside the mesh, or a particle element's (none)
    append_copy(out, p, first);
    const std::size_t g = out.size() - 1;
    const double t = seeding::interpolate(mesh.tets[std::size_t(loc->tet)], loc->weights, nodal_t);
    out.x[g] = out.x_ref[g] = x[0];
    out.y[g] = out.y_ref[g] = x[1];
    out.z[g] = out.z_ref[g] = x[2];
    out.vx[g] = out.vy[g] = out.vz[g] = out.vx_prev[g] = out.vy_prev[g] = out.vz_prev[g] = 0.0;
    out.kind[g] = sph::Kind::fe_coupled;
    out.temperature[g] = t;
    out.enthalpy[g] = enthalpy.enthalpy(t);
    // At rest at its own density: a ghost presses on the fluid only as it is compressed.
    out.rho[g] = out.rho_prev[g] = out.rho_ref[g] = out.rest_rho_ref[g] = material.density(t);
    out.mass[g] = out.rho[g] * volume;
    // The node of its element it is nearest in the shape functions (the seed's fe_coupled particles
    // name their node; a ghost's temperature comes from all four).
    const auto& w = loc->weights;
    out.node_id[g] = mesh.tets[std::size_t(loc->tet)][std::size_t(std::max_element(w.begin(), w.end()) - w.begin())];
    out.motion[g] = -1;
    out.solid_fraction[g] = 1.0;
    out.void_fraction[g] = 0.0;
    out.rigid[g] = 0;
    r.ghost_of_id.push_back(*loc);
  }
  r.ghosts = out.size() - r.fluid;
  for (std::size_t i = 0; i < out.size(); ++i) out.id[i] = i;

  // Where each ghost's heat enters the FE: the interface (the faces between a particle element
  // and an FE element, in the order of their sorted nodes) around its nearest point there.
  const auto face_tets = tets_of_faces(mesh);
  std::vector<std::array<mesh::Index, 3>> faces;
  for (const auto& [v, tets] : face_tets)
    if (tets.size() == 2 && r.elements[tets[0]] != r.elements[tets[1]]) faces.push_back(v);
  if (r.ghosts > 0 && faces.empty())
    throw InputError(file + ": the particle elements share no face with the FE elements: nothing couples them");
  // Sample points of the interface, sub-triangles no wider than dp/2, each with its area and
  // the weights of its face's nodes there.
  struct Sample {
    Eigen::Vector3d x;
    double area;
    std::array<mesh::Index, 3> nodes;
    std::array<double, 3> w;
  };
  std::vector<Sample> samples;
  for (const auto& f : faces) {
    const Eigen::Vector3d a = mesh.nodes[f[0]], b = mesh.nodes[f[1]], c = mesh.nodes[f[2]];
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int n = std::max(1, int(std::ceil(longest / (0.5 * dp))));
    const double sub = 0.5 * (b - a).cross(c - a).norm() / double(n * n);
    auto add = [&](double sb, double sc) {
      samples.push_back({a + sb * (b - a) + sc * (c - a), sub, f, {1.0 - sb - sc, sb, sc}});
    };
    for (int i = 0; i < n; ++i)
      for (int j = 0; i + j < n; ++j) {
        add((i + 1.0 / 3.0) / n, (j + 1.0 / 3.0) / n);
        if (i + j < n - 1) add((i + 2.0 / 3.0) / n, (j + 2.0 / 3.0) / n);
      }
  }
  // A ghost takes heat from the fluid within 2h of it, across the interface within about 2h of
  // its nearest point there: its heat enters over that patch (weight area (1 - d/2h)^2), not at
  // one point (a point load per ghost, on FE nodes finer than dp, made hot spots: on the hot
  // spot at dp 0.5 mm the largest difference from the FE alone was 4.68 %, spread 2.83 %).
  const double spread = 2.0 * h;
  r.sink_of_id.assign(out.size(), {});
#pragma omp parallel for schedule(dynamic, 64)
  for (std::size_t g = r.fluid; g < out.size(); ++g) {
    const Eigen::Vector3d x(out.x[g], out.y[g], out.z[g]);
    double best = std::numeric_limits<double>::infinity();
    std::array<mesh::Index, 3> best_nodes{};
    std::array<double, 3> best_w{};
    Eigen::Vector3d nearest = x;
    for (const auto& f : faces) {  // in a fixed order, the first nearest kept: thread-count invariant
      const Eigen::Vector3d &a = mesh.nodes[f[0]], &b = mesh.nodes[f[1]], &c = mesh.nodes[f[2]];
      const auto w = nearest_on_triangle(x, a, b, c);
      const Eigen::Vector3d q = w[0] * a + w[1] * b + w[2] * c;
      const double d = (x - q).squaredNorm();
      if (d < best) {
        best = d;
        best_nodes = f;
        best_w = w;
        nearest = q;
      }
    }
    std::map<mesh::Index, double> share;
    double sum = 0.0;
    if (spread > 0.0)
      for (const Sample& s : samples) {
        const double d = (s.x - nearest).norm();
        if (d >= spread) continue;
        const double w = s.area * (1.0 - d / spread) * (1.0 - d / spread);
        for (int k = 0; k < 3; ++k) share[s.nodes[k]] += w * s.w[k];
        sum += w;
      }
    if (!(sum > 0.0)) {
      for (int k = 0; k < 3; ++k) share[best_nodes[k]] += best_w[k];
      sum = 1.0;
    }
    for (const auto& [node, w] : share) r.sink_of_id[g].emplace_back(node, w / sum);
  }
  p = std::move(out);

  // Faces of particle elements, and their losses' sample points.
  r.faces.assign(mesh.faces.size(), 0);
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    auto v = mesh.faces[f];
    std::sort(v.begin(), v.end());
    const auto it = face_tets.find(v);
    r.faces[f] = it != face_tets.end() && r.elements[it->second.front()] ? 1 : 0;
  }
  for (std::size_t l = 0; l < losses.size(); ++l) {
    const mesh::Index tag = mesh.tag_index(losses[l].tag);
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
      if (!r.faces[f] || mesh.face_tags[f] != tag) continue;
      const auto& v = mesh.faces[f];
      const Eigen::Vector3d a = mesh.nodes[v[0]], b = mesh.nodes[v[1]], c = mesh.nodes[v[2]];
      const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
      const int n = std::max(1, int(std::ceil(longest / dp)));
      const double sub_area = 0.5 * (b - a).cross(c - a).norm() / double(n * n);
      const Eigen::Vector3d u = (b - a) / double(n), w = (c - a) / double(n);
      for (int i = 0; i < n; ++i)
        for (int j = 0; i + j < n; ++j) {
          // The upward sub-triangle (i, j), and the downward one beside it where there is one.
          r.surface.push_back({a + (double(i) + 1.0 / 3.0) * u + (double(j) + 1.0 / 3.0) * w, sub_area, l});
          if (i + j < n - 1) r.surface.push_back({a + (double(i) + 2.0 / 3.0) * u + (double(j) + 2.0 / 3.0) * w, sub_area, l});
        }
    }
  }
  return r;
}

ParticleBins::ParticleBins(const sph::ParticleArrays& p, double reach) : p_(p), reach_(reach) {
  Eigen::Vector3d upper = Eigen::Vector3d::Constant(-1e300);
  lower_ = Eigen::Vector3d::Constant(1e300);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector3d x(p.x[i], p.y[i], p.z[i]);
    lower_ = lower_.cwiseMin(x);
    upper = upper.cwiseMax(x);
  }
  for (int a = 0; a < 3; ++a) dims_[a] = std::max<std::int64_t>(1, std::int64_t(std::floor((upper[a] - lower_[a]) / reach)) + 1);
  std::vector<std::int64_t> bin(p.size(), -1);
  start_.assign(std::size_t(dims_[0] * dims_[1] * dims_[2] + 1), 0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != sph::Kind::fluid) continue;
    std::array<std::int64_t, 3> c;
    for (int a = 0; a < 3; ++a)
      c[a] = std::min(dims_[a] - 1, std::int64_t(std::floor(((a == 0 ? p.x[i] : a == 1 ? p.y[i] : p.z[i]) - lower_[a]) / reach)));
    bin[i] = key(c[0], c[1], c[2]);
    ++start_[std::size_t(bin[i] + 1)];
  }
  for (std::size_t b = 1; b < start_.size(); ++b) start_[b] += start_[b - 1];
  index_.resize(std::size_t(start_.back()));
  std::vector<std::int64_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (bin[i] >= 0) index_[std::size_t(fill[std::size_t(bin[i])]++)] = std::uint32_t(i);
}

std::int64_t ParticleBins::key(std::int64_t i, std::int64_t j, std::int64_t k) const {
  return (k * dims_[1] + j) * dims_[0] + i;
}

}  // namespace solidus::hybrid
