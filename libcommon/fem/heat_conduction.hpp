#pragma once
// Transient nonlinear heat conduction (seed Eq. 11) on linear tetrahedra, in enthalpy form:
//
//   M_i (e(T_i) - e(T_i^n)) / dt + theta [K(T) T + B(T)]_i + (1 - theta) [K(T^n) T^n + B(T^n)]_i = F_i
//
// e(T) the volumetric enthalpy (latent heat included), M_i the lumped nodal volume, K(T) the
// conduction matrix with k at each element's mean temperature, B the boundary outflow, F the
// nodal heat source over the step (Joule heating, W). theta = 1 is backward Euler, 1/2
// Crank-Nicolson; dt = infinity solves the steady problem. Because the rows of K sum to zero
// and the storage and loss terms use the same lumped quadrature as the energy sums, the
// discrete energy balance (enthalpy change = source - losses) holds to the nonlinear
// tolerance. Each step is solved by Newton's method with the tangent heat capacity de/dT at the
// iterate (for a node whose e(T) is convex or concave across the solidus or liquidus kink the
// tangent iteration is monotone, where the secant "chord" slope can oscillate), the update
// taken in the enthalpy: e_i += (de/dT)_i dT_i, then T_i = T(e_i). Off the kinks that is the
// temperature step; across one it stops the iterate where its heat puts it (a node quenched
// through a narrow mushy range lands inside it instead of jumping over the latent heat and
// cycling around it: on a Stefan quench with a 1 K range the temperature step needed steps of
// 8e-5 s, below the default dt_min of 1e-3 s, and 18 iterations a step).
// The conductivity is lagged within the iteration (Picard), the boundary terms linearised
// exactly. Linear solves: see sparse_cholesky.hpp (factorisation reused while it still
// preconditions well).
#include <limits>
#include <vector>

#include "fem/boundary_losses.hpp"
#include "fem/nodal_matrix.hpp"
#include "fem/sparse_cholesky.hpp"
#include "fem/tet_geometry.hpp"
#include "fem/volumetric_enthalpy.hpp"
#include "materials/material.hpp"
#include "mesh/tet_mesh.hpp"

namespace solidus::fem {

struct NonlinearSettings {
  double theta = 1.0;            // 1 backward Euler, 0.5 Crank-Nicolson
  double tolerance_K = 1e-5;     // converged when the largest temperature update is below this
  int max_iterations = 30;
  double linear_tolerance = 1e-6;   // relative residual of each Newton linear solve (inexact Newton)
};

struct StepReport {
  bool converged = false;
  int iterations = 0;
  double last_update_K = 0.0;
  double storage = 0.0;               // J (W when steady): sum_i M_i (e_i - e_i^n)
  double source = 0.0;                // J: dt * sum_i F_i
  std::vector<double> loss;           // J per BoundaryLosses entry, theta-weighted
  double fixed_outflow = 0.0;         // J leaving through fixed-temperature nodes
  double residual = 0.0;              // J: source - storage - losses - fixed_outflow
};

class HeatConduction {
 public:
  HeatConduction(const mesh::TetMesh& mesh, const TetGeometry& geometry, const materials::Material& material,
                 const VolumetricEnthalpy& enthalpy, const BoundaryLosses& losses, NonlinearSettings settings);

  // Nodes held at fixed temperatures (a Dirichlet boundary), e.g. for verification problems.
  void fix_temperature(const std::vector<mesh::Index>& nodes, const std::vector<double>& values);

  // Advances from t_old by dt (infinity: steady state). t_new holds the initial guess on entry
  // and the solution on exit. nodal_source in W per node, constant over the step.
  StepReport step(const std::vector<double>& t_old, std::vector<double>& t_new,
                  const std::vector<double>& nodal_source, double dt);

  // sum_i M_i e(T_i), J.
  double enthalpy(const std::vector<double>& t) const;
  long factorizations() const { return cholesky_.factorizations(); }
  long cg_iterations() const { return cholesky_.cg_iterations(); }
  const NonlinearSettings& settings() const { return settings_; }
  // The linear solver's preconditioner carried between steps (resume).
  SparseCholesky::Carry carry() const { return cholesky_.carry(); }
  void restore(const SparseCholesky::Carry& c) { cholesky_.restore(jacobian_.matrix(), c, "heat conduction"); }

 private:
  // r += weight * (K(T) T + B(T)).
  void add_flux(const std::vector<double>& t, double weight, Eigen::VectorXd& r) const;

  const mesh::TetMesh& mesh_;
  const TetGeometry& geometry_;
  const materials::Material& material_;
  const VolumetricEnthalpy& enthalpy_;
  const BoundaryLosses& losses_;
  NonlinearSettings settings_;
  NodalMatrix jacobian_;
  SparseCholesky cholesky_;
  std::vector<mesh::Index> fixed_nodes_;
  std::vector<double> fixed_values_;
  std::vector<char> is_fixed_;
};

}  // namespace solidus::fem
