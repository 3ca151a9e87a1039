#pragma once
// Heat losses through tagged boundary faces: radiation (emissivity, ambient temperature),
// convection and contact transfer (a coefficient and a sink temperature: the grips' water-
// cooled copper for contact). Each is integrated with the lumped (nodal) face quadrature,
// area/3 to each vertex, which is also what the energy balance sums, so the balance closes.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "fem/nodal_matrix.hpp"
#include "mesh/tet_mesh.hpp"

namespace solidus::fem {

enum class LossKind { radiation, convection, contact };
std::string to_string(LossKind k);

struct SurfaceLoss {
  LossKind kind = LossKind::radiation;
  std::string tag;           // boundary tag the loss acts on
  double coefficient = 0.0;  // emissivity (radiation) or heat transfer coefficient W/(m^2 K)
  double sink = 293.15;      // K: ambient (radiation, convection) or grip temperature (contact)
};

// Heat flux out of a surface at temperature t [K] by loss l, W/m^2.
double surface_flux(const SurfaceLoss& l, double t);

class BoundaryLosses {
 public:
  // InputError naming the tag, its option (--radiation-tags, ...) and `mesh_name` (the mesh's
  // file) if a loss refers to a tag the mesh does not have.
  // Faces with `excluded_faces[f]` (when not empty) lose nothing here (another solver owns them).
  BoundaryLosses(const mesh::TetMesh& mesh, std::vector<SurfaceLoss> losses, const std::string& mesh_name = "the mesh",
                 const std::vector<std::uint8_t>& excluded_faces = {});

  std::size_t size() const { return losses_.size(); }
  const SurfaceLoss& loss(std::size_t i) const { return losses_[i]; }
  double area(std::size_t i) const;  // m^2 of the tag of loss i

  // Heat flow out through loss i at nodal temperatures T, W.
  double heat_flow(std::size_t i, const std::vector<double>& t) const;
  // residual[n] += weight * (outflow at node n) for every loss.
  void add_outflow(const std::vector<double>& t, double weight, Eigen::VectorXd& residual) const;
  // Jacobian diagonal += weight * d(outflow)/dT.
  void add_jacobian(const std::vector<double>& t, double weight, NodalMatrix& jac) const;

 private:
  double flux(const SurfaceLoss& l, double t) const;        // W/m^2
  double flux_slope(const SurfaceLoss& l, double t) const;  // W/(m^2 K)
  std::vector<SurfaceLoss> losses_;
  std::vector<std::vector<std::pair<mesh::Index, double>>> nodal_area_;  // per loss: (node, m^2)
};

}  // namespace solidus::fem
