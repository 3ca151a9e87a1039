#include "fem/heat_conduction.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace solidus::fem {

HeatConduction::HeatConduction(const mesh::TetMesh& mesh, const TetGeometry& geometry,
                               const materials::Material& material, const VolumetricEnthalpy& enthalpy,
                               const BoundaryLosses& losses, NonlinearSettings settings)
    : mesh_(mesh), geometry_(geometry), material_(material), enthalpy_(enthalpy), losses_(losses),
      settings_(settings), jacobian_(mesh), is_fixed_(mesh.node_count(), 0) {
  if (!(settings_.theta >= 0.5 && settings_.theta <= 1.0))
    throw InputError("theta must lie in [0.5, 1] (0.5 Crank-Nicolson, 1 backward Euler)");
}

void HeatConduction::fix_temperature(const std::vector<mesh::Index>& nodes, const std::vector<double>& values) {
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    if (is_fixed_[nodes[k]]) continue;
    is_fixed_[nodes[k]] = 1;
    fixed_nodes_.push_back(nodes[k]);
    fixed_values_.push_back(values[k]);
  }
}

double HeatConduction::enthalpy(const std::vector<double>& t) const {
  double e = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) e += geometry_.nodal_volume[i] * enthalpy_.value(t[i]);
  return e;
}

void HeatConduction::add_flux(const std::vector<double>& t, double weight, Eigen::VectorXd& r) const {
  for (std::size_t e = 0; e < mesh_.tet_count(); ++e) {
    const auto& v = mesh_.tets[e];
    const Eigen::Vector4d te(t[v[0]], t[v[1]], t[v[2]], t[v[3]]);
    const double k = material_.conductivity(0.25 * te.sum());
    const auto& g = geometry_.grad[e];
    const Eigen::Vector3d q = (weight * k * geometry_.volume[e]) * (g.transpose() * te);
    const Eigen::Vector4d re = g * q;
    for (int a = 0; a < 4; ++a) r[v[a]] += re[a];
  }
  losses_.add_outflow(t, weight, r);
}

StepReport HeatConduction::step(const std::vector<double>& t_old, std::vector<double>& t,
                                const std::vector<double>& nodal_source, double dt) {
  const auto n = static_cast<Eigen::Index>(mesh_.node_count());
  const bool steady = std::isinf(dt);
  const double theta = steady ? 1.0 : settings_.theta;
  for (std::size_t k = 0; k < fixed_nodes_.size(); ++k) t[fixed_nodes_[k]] = fixed_values_[k];

  // Explicit part, fixed over the step: (1 - theta)(K(T^n) T^n + B(T^n)) - F.
  Eigen::VectorXd r_fixed = Eigen::VectorXd::Zero(n);
  if (theta < 1.0) add_flux(t_old, 1.0 - theta, r_fixed);
  for (Eigen::Index i = 0; i < n; ++i) r_fixed[i] -= nodal_source[i];

  StepReport rep;
  Eigen::VectorXd r(n);
  const std::vector<double> zeros(fixed_nodes_.size(), 0.0);
  for (int it = 1; it <= settings_.max_iterations; ++it) {
    r = r_fixed;
    add_flux(t, theta, r);
    if (!steady)
      for (Eigen::Index i = 0; i < n; ++i)
        r[i] += geometry_.nodal_volume[i] * (enthalpy_.value(t[i]) - enthalpy_.value(t_old[i])) / dt;

    jacobian_.set_zero();
    for (std::size_t e = 0; e < mesh_.tet_count(); ++e) {
      const double k = material_.conductivity(tet_mean(mesh_, t, e));
      const auto& g = geometry_.grad[e];
      jacobian_.add_element(e, (theta * k * geometry_.volume[e]) * (g * g.transpose()));
    }
    losses_.add_jacobian(t, theta, jacobian_);
    if (!steady)
      for (Eigen::Index i = 0; i < n; ++i) jacobian_.add_diagonal(i, geometry_.nodal_volume[i] * enthalpy_.capacity(t[i]) / dt);
    Eigen::VectorXd rhs = -r;
    jacobian_.constrain(fixed_nodes_, zeros, rhs);
    const Eigen::VectorXd dx = cholesky_.solve(jacobian_.matrix(), rhs, settings_.linear_tolerance, "heat conduction");
    // The Newton step is taken in the enthalpy: e_i += C_i dx_i with C_i the tangent capacity the
    // Jacobian used, then T_i = T(e_i). Where T + dx stays on the tangent's interval of the
    // piecewise-linear e(T) this is T += dx; where it crosses a kink it lands where the heat
    // says, instead of jumping across the latent heat (the T step overshoots the mushy range and
    // cycles around it).
    double update = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (is_fixed_[i]) continue;
      if (!std::isfinite(dx[i])) throw RunError("heat conduction: the temperature update is not finite");
      const double t_next = enthalpy_.temperature(enthalpy_.value(t[i]) + enthalpy_.capacity(t[i]) * dx[i]);
      update = std::max({update, std::abs(dx[i]), std::abs(t_next - t[i])});
      t[i] = t_next;
    }
    rep.iterations = it;
    rep.last_update_K = update;
    if (update <= settings_.tolerance_K) {
      rep.converged = true;
      break;
    }
  }

  // Energy sums over the step, with the same quadrature as the equations.
  const double w = steady ? 1.0 : dt;
  rep.loss.resize(losses_.size());
  for (std::size_t l = 0; l < losses_.size(); ++l) {
    rep.loss[l] = w * theta * losses_.heat_flow(l, t);
    if (theta < 1.0) rep.loss[l] += w * (1.0 - theta) * losses_.heat_flow(l, t_old);
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    rep.source += w * nodal_source[i];
    if (!steady) rep.storage += geometry_.nodal_volume[i] * (enthalpy_.value(t[i]) - enthalpy_.value(t_old[i]));
  }
  if (!fixed_nodes_.empty()) {
    // Reaction at the fixed nodes: the heat the boundary must remove to hold them.
    r = r_fixed;
    add_flux(t, theta, r);
    for (auto i : fixed_nodes_) rep.fixed_outflow -= w * r[i];
  }
  double losses = 0.0;
  for (double l : rep.loss) losses += l;
  rep.residual = rep.source - rep.storage - losses - rep.fixed_outflow;
  return rep;
}

}  // namespace solidus::fem
