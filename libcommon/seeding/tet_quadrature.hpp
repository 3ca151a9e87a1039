#pragma once
/// @brief Grundmann–Möller quadrature on a tetrahedron, exact for polynomials of degree 2s+1.
///
/// A. Grundmann, H. M. Möller, "Invariant integration formulas for the n-simplex by
/// combinatorial methods", SIAM J. Numer. Anal. 15 (1978) 282–290, Theorem 4. For n = 3 and
/// degree d = 2s+1:
///   ∫_T f = 6|T| sum_{i=0}^{s} (-1)^i 2^{-2s} (d+3-2i)^d / (i! (d+3-i)!)
///                 sum_{|beta| = s-i} f(lambda), lambda_m = (2 beta_m + 1) / (d + 3 - 2i),
/// with beta ranging over 4-tuples of non-negative integers and lambda the barycentric
/// coordinates. All points are interior. Weights are relative: they sum to 1, so the rule is
/// |T| * sum_q w_q f(lambda_q).
#include <array>
#include <vector>

namespace solidus::seeding {

struct QuadraturePoint {
  std::array<double, 4> barycentric;
  double weight;  // fraction of the element's volume; the weights sum to 1
};

// The rule of degree 2s+1 (s >= 0). Degree 5 (s = 2) has 15 points.
std::vector<QuadraturePoint> grundmann_moeller_rule(int s);

// The degree-5 rule, built once.
const std::vector<QuadraturePoint>& degree5_rule();

}  // namespace solidus::seeding
