#include "fem/sparse_cholesky.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"

namespace solidus::fem {

void SparseCholesky::factorize(const SparseMatrix& a, const char* what) {
  if (!solver_) {
    solver_ = std::make_unique<Eigen::CholmodSimplicialLLT<SparseMatrix, Eigen::Lower>>();
    solver_->analyzePattern(a);
    if (solver_->info() != Eigen::Success) throw RunError(std::string(what) + ": CHOLMOD symbolic analysis failed");
  }
  solver_->factorize(a);
  if (solver_->info() != Eigen::Success)
    throw RunError(std::string(what) + ": matrix is not positive definite (CHOLMOD factorisation failed)");
  ++factorizations_;
  factorised_values_.assign(a.valuePtr(), a.valuePtr() + a.nonZeros());
}

SparseCholesky::Carry SparseCholesky::carry() const { return Carry{factorised_values_, stale_}; }

void SparseCholesky::restore(const SparseMatrix& pattern, const Carry& carry, const char* what) {
  stale_ = carry.stale;
  if (carry.factorised_values.empty()) {
    stale_ = true;  // nothing factorised yet: the next solve factorises
    return;
  }
  if (carry.factorised_values.size() != std::size_t(pattern.nonZeros()))
    throw RunError(std::string(what) + ": the carried factorisation has " + std::to_string(carry.factorised_values.size()) +
                   " values, the matrix " + std::to_string(pattern.nonZeros()));
  SparseMatrix a = pattern;
  std::copy(carry.factorised_values.begin(), carry.factorised_values.end(), a.valuePtr());
  factorize(a, what);
}

bool SparseCholesky::pcg(const SparseMatrix& a, const Eigen::VectorXd& b, double rtol, Eigen::VectorXd& x) {
  const double bnorm = b.norm();
  if (bnorm == 0.0) {
    x.setZero();
    return true;
  }
  Eigen::VectorXd r = b - a * x;
  if (r.norm() <= rtol * bnorm) return true;
  Eigen::VectorXd z = solver_->solve(r);
  Eigen::VectorXd p = z;
  double rz = r.dot(z);
  for (int it = 1; it <= max_cg_; ++it) {
    ++cg_iterations_;
    const Eigen::VectorXd ap = a * p;
    const double pap = p.dot(ap);
    if (!(pap > 0.0)) return false;
    const double alpha = rz / pap;
    x += alpha * p;
    r -= alpha * ap;
    if (r.norm() <= rtol * bnorm) return true;
    z = solver_->solve(r);
    const double rz_new = r.dot(z);
    p = z + (rz_new / rz) * p;
    rz = rz_new;
  }
  return false;
}

Eigen::VectorXd SparseCholesky::solve(const SparseMatrix& a, const Eigen::VectorXd& b, double rtol, const char* what,
                                      const Eigen::VectorXd* guess) {
  Eigen::VectorXd x = guess ? *guess : Eigen::VectorXd::Zero(b.size());
  if (!stale_) {
    const long before = cg_iterations_;
    if (pcg(a, b, rtol, x)) {
      stale_ = cg_iterations_ - before > refactor_after_;
      return x;
    }
  }
  factorize(a, what);
  stale_ = false;
  x = guess ? *guess : Eigen::VectorXd::Zero(b.size());
  if (!pcg(a, b, rtol, x))
    throw RunError(std::string(what) + ": the solve did not reach the relative residual " + std::to_string(rtol) +
                   " with a fresh factorisation (ill-conditioned matrix)");
  return x;
}

}  // namespace solidus::fem
