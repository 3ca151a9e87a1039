#pragma once
// A symmetric sparse matrix over the nodes of a tetrahedral mesh with a fixed pattern (two
// nodes couple when they share a tetrahedron). The position of every element-matrix entry in
// the value array is computed once, so assembly is a plain scatter, done serially in element
// order: the same inputs give bit-identical matrices whatever the thread count.
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <array>
#include <vector>

#include "mesh/tet_mesh.hpp"

namespace solidus::fem {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

class NodalMatrix {
 public:
  explicit NodalMatrix(const mesh::TetMesh& mesh);

  void set_zero();
  void add_element(std::size_t tet, const Eigen::Matrix4d& ke);
  void add_diagonal(std::size_t node, double value);
  // Constrains the listed nodes symmetrically: their rows and columns become those of the
  // identity. Before the call, `rhs` must hold the right-hand side; the known values
  // `fixed_values` (same order as `nodes`) are moved to it.
  void constrain(const std::vector<mesh::Index>& nodes, const std::vector<double>& fixed_values,
                 Eigen::VectorXd& rhs);
  // y = A x using the current values.
  Eigen::VectorXd multiply(const Eigen::VectorXd& x) const { return matrix_ * x; }

  const SparseMatrix& matrix() const { return matrix_; }
  std::size_t size() const { return static_cast<std::size_t>(matrix_.rows()); }

 private:
  SparseMatrix matrix_;
  std::vector<std::array<int, 16>> slot_;  // per tet: value index of entry (a,b), a*4+b
  std::vector<int> diagonal_;              // value index of (i,i)
};

}  // namespace solidus::fem
