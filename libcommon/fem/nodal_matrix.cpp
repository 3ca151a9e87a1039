#include "fem/nodal_matrix.hpp"

#include <algorithm>

namespace solidus::fem {

NodalMatrix::NodalMatrix(const mesh::TetMesh& mesh) {
  const auto n = static_cast<int>(mesh.node_count());
  std::vector<std::vector<int>> cols(n);
  for (const auto& e : mesh.tets)
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) cols[e[b]].push_back(e[a]);
  for (int i = 0; i < n; ++i) cols[i].push_back(i);  // isolated nodes keep a diagonal
  std::vector<int> outer(n + 1, 0);
  for (int j = 0; j < n; ++j) {
    auto& c = cols[j];
    std::sort(c.begin(), c.end());
    c.erase(std::unique(c.begin(), c.end()), c.end());
    outer[j + 1] = outer[j] + static_cast<int>(c.size());
  }
  matrix_.resize(n, n);
  matrix_.resizeNonZeros(outer[n]);
  std::copy(outer.begin(), outer.end(), matrix_.outerIndexPtr());
  for (int j = 0; j < n; ++j) std::copy(cols[j].begin(), cols[j].end(), matrix_.innerIndexPtr() + outer[j]);
  matrix_.makeCompressed();
  std::fill(matrix_.valuePtr(), matrix_.valuePtr() + outer[n], 0.0);

  auto find = [&](int row, int col) {
    const int* begin = matrix_.innerIndexPtr() + outer[col];
    const int* end = matrix_.innerIndexPtr() + outer[col + 1];
    return static_cast<int>(std::lower_bound(begin, end, row) - matrix_.innerIndexPtr());
  };
  slot_.resize(mesh.tet_count());
  for (std::size_t t = 0; t < mesh.tet_count(); ++t)
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) slot_[t][a * 4 + b] = find(mesh.tets[t][a], mesh.tets[t][b]);
  diagonal_.resize(n);
  for (int i = 0; i < n; ++i) diagonal_[i] = find(i, i);
}

void NodalMatrix::set_zero() { std::fill(matrix_.valuePtr(), matrix_.valuePtr() + matrix_.nonZeros(), 0.0); }

void NodalMatrix::add_element(std::size_t tet, const Eigen::Matrix4d& ke) {
  double* v = matrix_.valuePtr();
  const auto& s = slot_[tet];
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b) v[s[a * 4 + b]] += ke(a, b);
}

void NodalMatrix::add_diagonal(std::size_t node, double value) { matrix_.valuePtr()[diagonal_[node]] += value; }

void NodalMatrix::constrain(const std::vector<mesh::Index>& nodes, const std::vector<double>& fixed_values,
                            Eigen::VectorXd& rhs) {
  const int n = matrix_.rows();
  std::vector<char> fixed(n, 0);
  std::vector<double> value(n, 0.0);
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    fixed[nodes[k]] = 1;
    value[nodes[k]] = fixed_values[k];
  }
  double* v = matrix_.valuePtr();
  const int* inner = matrix_.innerIndexPtr();
  const int* outer = matrix_.outerIndexPtr();
  for (int j = 0; j < n; ++j) {
    for (int p = outer[j]; p < outer[j + 1]; ++p) {
      const int i = inner[p];
      if (fixed[j] && !fixed[i]) rhs[i] -= v[p] * value[j];
      if (fixed[i] || fixed[j]) v[p] = (i == j) ? 1.0 : 0.0;
    }
  }
  for (int i = 0; i < n; ++i)
    if (fixed[i]) rhs[i] = value[i];
}

}  // namespace solidus::fem
