#pragma once
// Linear stability of SPH particles on a lattice at rest under a uniform pressure: the reference
// that test_at_rest.cpp holds the solver to.
//
// The momentum equation's symmetric pressure term, a_i = -sum_j m (p_i/rho_i^2 + p_j/rho_j^2)
// grad_i W_ij, pushes every pair apart even where the pressure is uniform. On a lattice these
// pushes cancel, but a displaced particle meets a net force. Linearised about the lattice (every
// particle at rest, density rho, pressure p), a displacement u e^{i k.r} on each sublattice gives
// the acceleration -D(k) u with
//   D = 2 p m / rho^2 [sum_j H(r_ij) - sum_j H(r_ij) e^{i k.(r_j - r_i)}]   (the pressure term)
//     + m^2 c0^2 / rho^2 B^H B,   B_s,s' = sum_{j in s'} grad_i W_ij e^{i k.(r_j - r_i)},
// H being the kernel's Hessian. The second term is the density change of the continuity
// equation turned into pressure by the equation of state (dp/drho = c0^2): positive, it
// stiffens the lattice against compression only. So a mode that shears the lattice feels the
// first term alone, and where that term has a negative eigenvalue the lattice is unstable: the
// mode grows as e^{sigma t}, sigma = sqrt(-lambda), whatever c0. In the continuum the first term
// has no shear part; on a lattice its kernel sums leave one, of either sign, set by h/dp, the
// kernel and the lattice. (Artificial viscosity, density diffusion and the walls are not in D.)
//
// The kernels are written out here, W'(r) and W''(r) in closed form, independently of
// libcommon's: the test compares this analysis with the solver, and the analysis with a direct sum
// over displaced particles that uses libcommon's kernel gradient.
#include <Eigen/Dense>

#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <vector>

#include "sph/kernels.hpp"

namespace solidus::sph::lattice {

enum class Lattice { square, hexagonal, simple_cubic, hcp };

inline std::string to_string(Lattice l) {
  switch (l) {
    case Lattice::square: return "square";
    case Lattice::hexagonal: return "hexagonal";
    case Lattice::simple_cubic: return "simple cubic";
    case Lattice::hcp: return "hcp";
  }
  return "?";
}

/// A lattice in units of its nearest-neighbour distance dp: the Bravais vectors (rows) and the
/// basis (rows; one site for all but hcp).
struct Geometry {
  Eigen::MatrixXd vectors, basis;
  int dim() const { return int(vectors.cols()); }
  double volume_per_particle() const { return std::fabs(vectors.determinant()) / double(basis.rows()); }
};

inline Geometry geometry(Lattice l) {
  const double s3 = std::sqrt(3.0), c = std::sqrt(8.0 / 3.0);  // hcp's ideal c/a
  Geometry g;
  switch (l) {
    case Lattice::square:
      g.vectors = Eigen::MatrixXd::Identity(2, 2);
      g.basis = Eigen::MatrixXd::Zero(1, 2);
      break;
    case Lattice::hexagonal:
      g.vectors.resize(2, 2);
      g.vectors << 1, 0, 0.5, s3 / 2;
      g.basis = Eigen::MatrixXd::Zero(1, 2);
      break;
    case Lattice::simple_cubic:
      g.vectors = Eigen::MatrixXd::Identity(3, 3);
      g.basis = Eigen::MatrixXd::Zero(1, 3);
      break;
    case Lattice::hcp:  // as solidus-seed's: layers A and B, nearest neighbours at dp
      g.vectors.resize(3, 3);
      g.vectors << 1, 0, 0, 0.5, s3 / 2, 0, 0, 0, c;
      g.basis.resize(2, 3);
      g.basis << 0, 0, 0, 0.5, 0.5 / s3, c / 2;
      break;
  }
  return g;
}

/// dW/dr and d^2W/dr^2 at r for support 2h (q = r/h < 2): Wendland C2 and the cubic spline,
/// normalised as in libcommon/sph/kernels.hpp.
struct KernelDerivatives {
  double first, second;
};

inline KernelDerivatives kernel_derivatives(KernelType kernel, int dim, double h, double r) {
  const double pi = std::numbers::pi, q = r / h;
  if (q >= 2.0) return {0.0, 0.0};
  if (kernel == KernelType::wendland_c2) {
    // W = a (1 - q/2)^4 (2q + 1): W' = -5 a q (1 - q/2)^3 / h, W'' = a (-5 (1 - q/2)^3 + 7.5 q (1 - q/2)^2) / h^2
    const double a = dim == 2 ? 7.0 / (4.0 * pi * h * h) : 21.0 / (16.0 * pi * h * h * h), s = 1.0 - 0.5 * q;
    return {-5.0 * a * q * s * s * s / h, a * (-5.0 * s * s * s + 7.5 * q * s * s) / (h * h)};
  }
  // W = a (1 - 1.5 q^2 + 0.75 q^3) for q < 1, a (2 - q)^3 / 4 for 1 <= q < 2
  const double a = dim == 2 ? 10.0 / (7.0 * pi * h * h) : 1.0 / (pi * h * h * h);
  if (q < 1.0) return {a * (-3.0 * q + 2.25 * q * q) / h, a * (-3.0 + 4.5 * q) / (h * h)};
  return {-0.75 * a * (2.0 - q) * (2.0 - q) / h, 1.5 * a * (2.0 - q) / (h * h)};
}

/// The least eigenvalue of D over the wave vectors sampled, and where: in units of (c0/dp)^2,
/// k in 1/dp.
struct LeastStiffness {
  double lambda = 0.0;
  Eigen::VectorXd k;
  Eigen::VectorXcd mode;  // its eigenvector: the displacement of each sublattice
  bool stable() const { return lambda >= 0.0; }
  /// Growth rate of the fastest mode [1/s] for a sound speed c0 [m/s] and spacing dp [m].
  double growth_rate(double c0, double dp) const { return lambda < 0.0 ? std::sqrt(-lambda) * c0 / dp : 0.0; }
};

/// D(k) of a lattice at pressure p, in units dp = 1, rho = 1, c0 = 1 (so p stands for p / (rho c0^2)).
class LatticeDynamics {
 public:
  LatticeDynamics(KernelType kernel, Lattice lattice, double h_over_dp, double p_over_rho_c2)
      : g_(geometry(lattice)), p_(p_over_rho_c2), m_(g_.volume_per_particle()) {
    const int d = g_.dim(), nb = int(g_.basis.rows());
    const double h = h_over_dp;
    // Every lattice translation within reach: the shortest Bravais vector is dp, so
    // ceil(2h) + 2 cells each way cover the support from any basis site.
    const int n = int(std::ceil(2.0 * h)) + 2;
    std::vector<int> idx(d, -n);
    for (;;) {
      Eigen::VectorXd cell = Eigen::VectorXd::Zero(d);
      for (int a = 0; a < d; ++a) cell += double(idx[a]) * g_.vectors.row(a).transpose();
      for (int s = 0; s < nb; ++s)
        for (int t = 0; t < nb; ++t) {
          const Eigen::VectorXd R = cell + (g_.basis.row(t) - g_.basis.row(s)).transpose();  // r_j - r_i
          const double r = R.norm();
          if (r < 1e-9 || r >= 2.0 * h) continue;
          const auto w = kernel_derivatives(kernel, d, h, r);
          const Eigen::VectorXd e = R / r;
          Neighbour nb_;
          nb_.s = s;
          nb_.t = t;
          nb_.R = R;
          const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(d, d);
          nb_.H = w.second * e * e.transpose() + (w.first / r) * (I - e * e.transpose());
          nb_.G = -w.first * e;  // grad_i W(r_i - r_j), r_i - r_j = -R
          neighbours_.push_back(std::move(nb_));
        }
      int a = 0;
      while (a < d && ++idx[a] > n) idx[a++] = -n;
      if (a == d) break;
    }
  }

  /// D(k): the acceleration of the mode u e^{i k.r} is -D(k) u (u stacked by sublattice).
  Eigen::MatrixXcd matrix(const Eigen::VectorXd& k) const {
    const int d = g_.dim(), nb = int(g_.basis.rows());
    Eigen::MatrixXcd Kp = Eigen::MatrixXcd::Zero(nb * d, nb * d), B = Eigen::MatrixXcd::Zero(nb, nb * d);
    for (const auto& n : neighbours_) {
      const std::complex<double> phase = std::polar(1.0, k.dot(n.R));
      Kp.block(n.s * d, n.s * d, d, d) += (2.0 * p_ * m_) * n.H.cast<std::complex<double>>();
      Kp.block(n.s * d, n.t * d, d, d) -= (2.0 * p_ * m_ * phase) * n.H.cast<std::complex<double>>();
      B.block(n.s, n.t * d, 1, d) += phase * n.G.transpose().cast<std::complex<double>>();
    }
    return Kp + (m_ * m_) * B.adjoint() * B;
  }

  /// The least eigenvalue over the nk^dim grid of the reciprocal cell (k = 0 left out).
  LeastStiffness least(int nk) const {
    const int d = g_.dim();
    const Eigen::MatrixXd reciprocal = 2.0 * std::numbers::pi * g_.vectors.inverse();  // columns b_a
    LeastStiffness best;
    best.lambda = INFINITY;
    std::vector<int> idx(d, 0);
    for (;;) {
      int a = 0;
      while (a < d && ++idx[a] >= nk) idx[a++] = 0;
      if (a == d) break;
      Eigen::VectorXd f(d);
      for (int b = 0; b < d; ++b) f[b] = double(idx[b]) / nk;
      const Eigen::VectorXd k = reciprocal * f;
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> eigen(matrix(k));
      if (eigen.eigenvalues()[0] < best.lambda) {
        best.lambda = eigen.eigenvalues()[0];
        best.k = k;
        best.mode = eigen.eigenvectors().col(0);
      }
    }
    return best;
  }

 private:
  struct Neighbour {
    int s = 0, t = 0;
    Eigen::VectorXd R, G;
    Eigen::MatrixXd H;
  };
  Geometry g_;
  double p_, m_;
  std::vector<Neighbour> neighbours_;
};

}  // namespace solidus::sph::lattice
