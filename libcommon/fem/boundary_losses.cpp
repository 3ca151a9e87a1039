#include "fem/boundary_losses.hpp"

#include <Eigen/Geometry>
#include <map>

#include "core/error.hpp"
#include "core/units.hpp"

namespace solidus::fem {

std::string to_string(LossKind k) {
  switch (k) {
    case LossKind::radiation: return "radiation";
    case LossKind::convection: return "convection";
    case LossKind::contact: return "contact";
  }
  return "?";
}

BoundaryLosses::BoundaryLosses(const mesh::TetMesh& mesh, std::vector<SurfaceLoss> losses, const std::string& mesh_name,
                               const std::vector<std::uint8_t>& excluded_faces)
    : losses_(std::move(losses)) {
  for (const auto& l : losses_) {
    const mesh::Index tag = mesh.tag_index(l.tag);
    if (tag < 0) {
      std::string tags;
      for (const auto& t : mesh.tag_names) tags += (tags.empty() ? "" : ", ") + t;
      throw InputError("--" + to_string(l.kind) + "-tags: boundary tag '" + l.tag + "' is not in " + mesh_name +
                       " (its tags: " + (tags.empty() ? "none" : tags) + ")");
    }
    if (l.coefficient < 0) throw InputError(to_string(l.kind) + " coefficient on '" + l.tag + "' must be >= 0");
    std::map<mesh::Index, double> area;  // ordered: deterministic sums
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
      if (mesh.face_tags[f] != tag || (!excluded_faces.empty() && excluded_faces[f])) continue;
      const auto& v = mesh.faces[f];
      const double a = 0.5 * (mesh.nodes[v[1]] - mesh.nodes[v[0]]).cross(mesh.nodes[v[2]] - mesh.nodes[v[0]]).norm();
      for (auto n : v) area[n] += a / 3.0;
    }
    nodal_area_.emplace_back(area.begin(), area.end());
  }
}

double BoundaryLosses::area(std::size_t i) const {
  double a = 0.0;
  for (const auto& [n, ai] : nodal_area_[i]) a += ai;
  return a;
}

double BoundaryLosses::flux(const SurfaceLoss& l, double t) const { return surface_flux(l, t); }

double surface_flux(const SurfaceLoss& l, double t) {
  if (l.kind == LossKind::radiation) {
    const double t2 = t * t, s2 = l.sink * l.sink;
    return l.coefficient * units::stefan_boltzmann * (t2 * t2 - s2 * s2);
  }
  return l.coefficient * (t - l.sink);
}

double BoundaryLosses::flux_slope(const SurfaceLoss& l, double t) const {
  if (l.kind == LossKind::radiation) return 4.0 * l.coefficient * units::stefan_boltzmann * t * t * t;
  return l.coefficient;
}

double BoundaryLosses::heat_flow(std::size_t i, const std::vector<double>& t) const {
  double q = 0.0;
  for (const auto& [n, a] : nodal_area_[i]) q += a * flux(losses_[i], t[n]);
  return q;
}

void BoundaryLosses::add_outflow(const std::vector<double>& t, double weight, Eigen::VectorXd& residual) const {
  for (std::size_t i = 0; i < losses_.size(); ++i)
    for (const auto& [n, a] : nodal_area_[i]) residual[n] += weight * a * flux(losses_[i], t[n]);
}

void BoundaryLosses::add_jacobian(const std::vector<double>& t, double weight, NodalMatrix& jac) const {
  for (std::size_t i = 0; i < losses_.size(); ++i)
    for (const auto& [n, a] : nodal_area_[i]) jac.add_diagonal(n, weight * a * flux_slope(losses_[i], t[n]));
}

}  // namespace solidus::fem
