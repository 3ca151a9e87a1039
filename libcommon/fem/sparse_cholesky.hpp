#pragma once
// Sparse symmetric positive-definite solves with SuiteSparse CHOLMOD (through Eigen).
// The symbolic analysis (fill-reducing ordering, elimination tree) is done once for the fixed
// pattern. The numeric factorisation is the expensive part, so it is redone only when the
// matrix has changed enough to need it: each solve runs preconditioned conjugate gradients
// with the latest factor as the preconditioner (exact when the matrix is the one factorised:
// one iteration). When a solve needed more than `refactor_after` iterations the next solve
// factorises first; a solve that does not converge within `max_cg_iterations` is redone with
// a fresh factorisation. The simplicial LL^T does not go through multithreaded BLAS, and CG
// runs serially, so results are bitwise the same whatever the thread count.
#include <Eigen/CholmodSupport>
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "fem/nodal_matrix.hpp"

namespace solidus::fem {

class SparseCholesky {
 public:
  explicit SparseCholesky(int refactor_after = 4, int max_cg_iterations = 25)
      : refactor_after_(refactor_after), max_cg_(max_cg_iterations) {}
  // Solves a x = b to relative residual `rtol` (||b - a x|| <= rtol ||b||). `what` names the
  // system in the RunError thrown when the matrix is not positive definite.
  // `guess`, when given, is the starting point of CG (e.g. the previous step's solution).
  Eigen::VectorXd solve(const SparseMatrix& a, const Eigen::VectorXd& b, double rtol, const char* what,
                        const Eigen::VectorXd* guess = nullptr);
  long factorizations() const { return factorizations_; }
  long cg_iterations() const { return cg_iterations_; }

  // The preconditioner carried from one solve to the next, for a bit-exact resume: the
  // values of the matrix last factorised (empty before the first factorisation; same pattern
  // as the matrices solved) and whether the next solve factorises first.
  struct Carry {
    std::vector<double> factorised_values;
    bool stale = true;
  };
  Carry carry() const;
  // Re-creates the factor of `pattern` with the carried values (a refactorisation gives
  // the same factor bit for bit). RunError if the values do not fit the pattern.
  void restore(const SparseMatrix& pattern, const Carry& carry, const char* what);

 private:
  void factorize(const SparseMatrix& a, const char* what);
  // PCG from x (on entry); returns true when converged within max_cg_ iterations.
  bool pcg(const SparseMatrix& a, const Eigen::VectorXd& b, double rtol, Eigen::VectorXd& x);
  std::unique_ptr<Eigen::CholmodSimplicialLLT<SparseMatrix, Eigen::Lower>> solver_;
  int refactor_after_, max_cg_;
  bool stale_ = true;
  std::vector<double> factorised_values_;
  long factorizations_ = 0, cg_iterations_ = 0;
};

}  // namespace solidus::fem
