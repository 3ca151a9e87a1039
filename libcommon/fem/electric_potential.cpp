#include "fem/electric_potential.hpp"

#include <algorithm>
#include <set>

#include "core/error.hpp"

namespace solidus::fem {

namespace {
std::set<mesh::Index> tag_nodes(const mesh::TetMesh& mesh, const std::string& tag, const std::string& option,
                                const std::string& mesh_name) {
  const mesh::Index t = mesh.tag_index(tag);
  if (t < 0) throw InputError(option + ": electrode tag '" + tag + "' is not in " + mesh_name);
  std::set<mesh::Index> nodes;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
    if (mesh.face_tags[f] == t) nodes.insert(mesh.faces[f].begin(), mesh.faces[f].end());
  if (nodes.empty()) throw InputError(option + ": electrode tag '" + tag + "' has no faces in " + mesh_name);
  return nodes;
}
}  // namespace

ElectricPotential::ElectricPotential(const mesh::TetMesh& mesh, const TetGeometry& geometry,
                                     const std::string& high_tag, const std::string& low_tag,
                                     const std::string& mesh_name)
    : mesh_(mesh), geometry_(geometry), matrix_(mesh) {
  const auto high = tag_nodes(mesh, high_tag, "--electrode-high", mesh_name);
  const auto low = tag_nodes(mesh, low_tag, "--electrode-low", mesh_name);
  for (auto n : high) {
    if (low.count(n))
      throw InputError("--electrode-high '" + high_tag + "' and --electrode-low '" + low_tag + "' touch in " + mesh_name +
                       " (share nodes)");
    fixed_nodes_.push_back(n);
    fixed_values_.push_back(1.0);
  }
  for (auto n : low) {
    fixed_nodes_.push_back(n);
    fixed_values_.push_back(0.0);
  }
}

PotentialSolution ElectricPotential::solve(const std::vector<double>& sigma) {
  matrix_.set_zero();
  for (std::size_t t = 0; t < mesh_.tet_count(); ++t) {
    const auto& g = geometry_.grad[t];
    matrix_.add_element(t, (sigma[t] * geometry_.volume[t]) * (g * g.transpose()));
  }
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(mesh_.node_count()));
  matrix_.constrain(fixed_nodes_, fixed_values_, rhs);
  // Start from the previous solution: sigma changes little from one step to the next.
  if (previous_.size() != rhs.size()) previous_ = Eigen::VectorXd::Zero(rhs.size());
  const Eigen::VectorXd phi = cholesky_.solve(matrix_.matrix(), rhs, 1e-10, "electric potential", &previous_);
  previous_ = phi;
  PotentialSolution s;
  s.potential.assign(phi.data(), phi.data() + phi.size());
  for (std::size_t k = 0; k < fixed_nodes_.size(); ++k) s.potential[fixed_nodes_[k]] = fixed_values_[k];
  s.power_density.resize(mesh_.tet_count());
  for (std::size_t t = 0; t < mesh_.tet_count(); ++t) {
    const auto& e = mesh_.tets[t];
    Eigen::Vector4d pe(s.potential[e[0]], s.potential[e[1]], s.potential[e[2]], s.potential[e[3]]);
    const Eigen::Vector3d grad = geometry_.grad[t].transpose() * pe;
    s.power_density[t] = sigma[t] * grad.squaredNorm();
    s.conductance += s.power_density[t] * geometry_.volume[t];  // P(1 V) = G
  }
  return s;
}

ElectricPotential::Carry ElectricPotential::carry() const {
  return Carry{cholesky_.carry(), std::vector<double>(previous_.data(), previous_.data() + previous_.size())};
}

void ElectricPotential::restore(const Carry& c) {
  if (!c.previous.empty() && c.previous.size() != mesh_.node_count())
    throw RunError("electric potential: the carried solution has " + std::to_string(c.previous.size()) +
                   " values, the mesh " + std::to_string(mesh_.node_count()) + " nodes");
  previous_ = Eigen::Map<const Eigen::VectorXd>(c.previous.data(), static_cast<Eigen::Index>(c.previous.size()));
  cholesky_.restore(matrix_.matrix(), c.factor, "electric potential");
}

}  // namespace solidus::fem
