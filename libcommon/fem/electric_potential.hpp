#pragma once
// Resistance heating: div(sigma(T) grad phi) = 0 in the specimen, phi = 1 V on the contact
// surface of one grip (the electrode), 0 on the other, no current through every other
// boundary. Because the problem is linear in the applied voltage, one solve per temperature
// field gives the conductance G = I/V and the unit-voltage Joule density
// q1_e = sigma_e |grad phi_e|^2; at voltage V the heat source is V^2 q1_e and the power V^2 G.
// Linear tetrahedra: grad phi is constant per element, sigma taken at the element's mean
// temperature, so sum_e q_e V_e = V*I holds exactly (discrete Tellegen identity).
// The grips are treated as ideal conductors (copper is ~60x more conductive than hot steel)
// and the 50 Hz current as uniform (skin depth above the Curie point is ~8 cm >> 5 mm).
#include <string>
#include <vector>

#include "fem/nodal_matrix.hpp"
#include "fem/sparse_cholesky.hpp"
#include "fem/tet_geometry.hpp"
#include "mesh/tet_mesh.hpp"

namespace solidus::fem {

struct PotentialSolution {
  std::vector<double> potential;      // V, nodal, for 1 V across the electrodes
  std::vector<double> power_density;  // W/m^3 per tet at 1 V
  double conductance = 0.0;           // S: current per volt
};

class ElectricPotential {
 public:
  // InputError, naming --electrode-high / --electrode-low and `mesh_name` (the mesh's file),
  // if either tag is missing, they share nodes, or one is empty.
  ElectricPotential(const mesh::TetMesh& mesh, const TetGeometry& geometry, const std::string& high_tag,
                    const std::string& low_tag, const std::string& mesh_name = "the mesh");
  // sigma: electrical conductivity per tet, S/m.
  PotentialSolution solve(const std::vector<double>& sigma);
  long factorizations() const { return cholesky_.factorizations(); }
  long cg_iterations() const { return cholesky_.cg_iterations(); }

  // What one solve carries to the next (resume): the preconditioner and the last solution,
  // which starts the next CG.
  struct Carry {
    SparseCholesky::Carry factor;
    std::vector<double> previous;  // V, for 1 V; empty before the first solve
  };
  Carry carry() const;
  void restore(const Carry& c);

 private:
  const mesh::TetMesh& mesh_;
  const TetGeometry& geometry_;
  NodalMatrix matrix_;
  SparseCholesky cholesky_;
  std::vector<mesh::Index> fixed_nodes_;
  std::vector<double> fixed_values_;
  Eigen::VectorXd previous_;
};

}  // namespace solidus::fem
