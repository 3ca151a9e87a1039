#include "seeding/region_integrals.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "seeding/tet_clipping.hpp"
#include "seeding/tet_quadrature.hpp"

namespace solidus::seeding {

std::vector<double> material_breakpoints(const materials::Material& material) {
  std::vector<double> b = material.density.temperatures();
  const auto& cp = material.specific_heat.temperatures();
  b.insert(b.end(), cp.begin(), cp.end());
  b.push_back(material.solidus);
  b.push_back(material.liquidus);
  std::sort(b.begin(), b.end());
  b.erase(std::unique(b.begin(), b.end()), b.end());
  return b;
}

namespace {

struct Integrand {
  const materials::Material& material;
  const materials::EnthalpyRelation& enthalpy;
  const std::vector<double>& breakpoints;
};

// Degree-5 quadrature of one piece on which ρ and H are polynomials of T.
void quadrature(const TetPiece& p, const Integrand& f, RegionIntegrals& acc) {
  const double v = p.volume();
  if (v == 0.0) return;
  double m = 0.0, h = 0.0;
  for (const auto& q : degree5_rule()) {
    const auto& l = q.barycentric;
    const double t = l[0] * p.t[0] + l[1] * p.t[1] + l[2] * p.t[2] + l[3] * p.t[3];
    const double rho = f.material.density(t);
    m += q.weight * rho;
    h += q.weight * rho * f.enthalpy.enthalpy(t);
  }
  acc.volume += v;
  acc.mass += v * m;
  acc.enthalpy += v * h;
}

// Splits a piece at the first material breakpoint strictly inside its temperature range,
// recursively, then integrates.
void integrate_piece(const TetPiece& p, const Integrand& f, RegionIntegrals& acc) {
  const double tmin = std::min({p.t[0], p.t[1], p.t[2], p.t[3]});
  const double tmax = std::max({p.t[0], p.t[1], p.t[2], p.t[3]});
  const auto it = std::upper_bound(f.breakpoints.begin(), f.breakpoints.end(), tmin);
  if (it == f.breakpoints.end() || !(*it < tmax)) {
    quadrature(p, f, acc);
    return;
  }
  const double b = *it;
  std::vector<TetPiece> parts;
  clip(p, {p.t[0] - b, p.t[1] - b, p.t[2] - b, p.t[3] - b}, parts);  // T >= b
  const std::size_t above = parts.size();
  clip(p, {b - p.t[0], b - p.t[1], b - p.t[2], b - p.t[3]}, parts);  // T <= b
  for (std::size_t i = 0; i < parts.size(); ++i) {
    // Pieces above b are pinned to [b, ...]: snap round-off so they do not split at b again.
    TetPiece q = parts[i];
    for (double& t : q.t) t = i < above ? std::max(t, b) : std::min(t, b);
    integrate_piece(q, f, acc);
  }
}

double longest_edge(const TetPiece& p, int& a, int& b) {
  double best = -1.0;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) {
      const double l = (p.x[i] - p.x[j]).squaredNorm();
      if (l > best) {
        best = l;
        a = i;
        b = j;
      }
    }
  return std::sqrt(best);
}

// The lateral surface of a cylinder region: keep r <= R.
void clip_curved(const TetPiece& p, const Region& region, double tol, const Integrand& f,
                 RegionIntegrals& acc) {
  const double radius = region.spec().cylinder_radius;
  std::array<double, 4> g;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (int i = 0; i < 4; ++i) {
    g[i] = radius - region.radial_distance(p.x[i]);
    centre += 0.25 * p.x[i];
  }
  // All vertices inside a convex set: the whole piece is inside.
  if (g[0] >= 0 && g[1] >= 0 && g[2] >= 0 && g[3] >= 0) {
    integrate_piece(p, f, acc);
    return;
  }
  double spread = 0.0;
  for (int i = 0; i < 4; ++i) spread = std::max(spread, (p.x[i] - centre).norm());
  if (region.radial_distance(centre) - spread > radius) return;  // wholly outside
  int a = 0, b = 1;
  if (longest_edge(p, a, b) <= tol) {
    std::vector<TetPiece> parts;
    clip(p, g, parts);  // chord: the plane through the surface's crossings of the edges
    for (const auto& q : parts) integrate_piece(q, f, acc);
    return;
  }
  // Bisect the longest edge.
  const Eigen::Vector3d xm = 0.5 * (p.x[a] + p.x[b]);
  const double tm = 0.5 * (p.t[a] + p.t[b]);
  TetPiece left = p, right = p;
  left.x[b] = xm;
  left.t[b] = tm;
  right.x[a] = xm;
  right.t[a] = tm;
  clip_curved(left, region, tol, f, acc);
  clip_curved(right, region, tol, f, acc);
}

}  // namespace

RegionIntegrals integrate_region(const mesh::TetMesh& mesh, const std::vector<double>& nodal_t,
                                 const Region& region, const materials::Material& material,
                                 const materials::EnthalpyRelation& enthalpy,
                                 double curved_tolerance) {
  const std::vector<double> breakpoints = material_breakpoints(material);
  const Integrand f{material, enthalpy, breakpoints};
  const double tol = curved_tolerance > 0.0 ? curved_tolerance : region.spec().cylinder_radius / 20.0;
  const std::int64_t nt = std::int64_t(mesh.tets.size());
  std::vector<RegionIntegrals> per_tet(nt);
#pragma omp parallel for schedule(dynamic, 256)
  for (std::int64_t e = 0; e < nt; ++e) {
    const auto& tet = mesh.tets[e];
    std::vector<TetPiece> pieces{TetPiece{{mesh.nodes[tet[0]], mesh.nodes[tet[1]], mesh.nodes[tet[2]],
                                           mesh.nodes[tet[3]]},
                                          {nodal_t[tet[0]], nodal_t[tet[1]], nodal_t[tet[2]], nodal_t[tet[3]]}}};
    for (const auto& c : region.linear_constraints()) {
      std::vector<TetPiece> kept;
      for (const auto& p : pieces) {
        clip(p, {c(p.x[0], p.t[0]), c(p.x[1], p.t[1]), c(p.x[2], p.t[2]), c(p.x[3], p.t[3])}, kept);
      }
      pieces.swap(kept);
      if (pieces.empty()) break;
    }
    for (const auto& p : pieces) {
      if (region.has_curved_boundary()) clip_curved(p, region, tol, f, per_tet[e]);
      else integrate_piece(p, f, per_tet[e]);
    }
  }
  // Summed in element order whatever the thread count.
  RegionIntegrals total;
  for (const auto& r : per_tet) {
    total.volume += r.volume;
    total.mass += r.mass;
    total.enthalpy += r.enthalpy;
  }
  return total;
}

}  // namespace solidus::seeding
