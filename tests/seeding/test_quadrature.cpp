// Grundmann–Möller quadrature against the exact integrals of monomials of barycentric
// coordinates, and tetrahedron clipping against closed-form volumes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "seeding/tet_clipping.hpp"
#include "seeding/tet_quadrature.hpp"

using namespace solidus::seeding;

namespace {
double factorial(int n) { return n <= 1 ? 1.0 : n * factorial(n - 1); }
// ∫_T λ0^a λ1^b λ2^c λ3^d dV / |T| = 3! a! b! c! d! / (a+b+c+d+3)!
double exact_mean(int a, int b, int c, int d) {
  return 6.0 * factorial(a) * factorial(b) * factorial(c) * factorial(d) / factorial(a + b + c + d + 3);
}
double rule_mean(const std::vector<QuadraturePoint>& rule, int a, int b, int c, int d) {
  double s = 0.0;
  for (const auto& q : rule) {
    const auto& l = q.barycentric;
    s += q.weight * std::pow(l[0], a) * std::pow(l[1], b) * std::pow(l[2], c) * std::pow(l[3], d);
  }
  return s;
}
}  // namespace

TEST(Quadrature, Degree5RuleIntegratesEveryMonomialUpToDegree5) {
  const auto& rule = degree5_rule();
  EXPECT_EQ(rule.size(), 15u);
  double worst = 0.0;
  for (int a = 0; a <= 5; ++a)
    for (int b = 0; a + b <= 5; ++b)
      for (int c = 0; a + b + c <= 5; ++c)
        for (int d = 0; a + b + c + d <= 5; ++d) {
          const double e = exact_mean(a, b, c, d);
          worst = std::max(worst, std::abs(rule_mean(rule, a, b, c, d) - e) / e);
        }
  EXPECT_LT(worst, 1e-13);
  // ... and not degree 6 (so the test above does measure the degree).
  EXPECT_GT(std::abs(rule_mean(rule, 6, 0, 0, 0) - exact_mean(6, 0, 0, 0)) / exact_mean(6, 0, 0, 0), 1e-6);
}

TEST(Quadrature, HigherRulesAreExactToTheirDegree) {
  for (int s = 0; s <= 4; ++s) {
    const auto rule = grundmann_moeller_rule(s);
    const int degree = 2 * s + 1;
    EXPECT_NEAR(rule_mean(rule, degree, 0, 0, 0), exact_mean(degree, 0, 0, 0), 1e-13);
    EXPECT_NEAR(rule_mean(rule, 1, degree - 1, 0, 0), exact_mean(1, degree - 1, 0, 0), 1e-13);
  }
}

TEST(Clipping, CornerCutOfTheUnitTetrahedron) {
  // {x, y, z >= 0, x + y + z <= 1} cut at x >= s keeps a similar tetrahedron, (1 - s)^3 / 6.
  const TetPiece unit{{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0),
                       Eigen::Vector3d(0, 0, 1)},
                      {0.0, 1.0, 0.0, 0.0}};
  for (double s : {0.1, 0.5, 0.9}) {
    std::vector<TetPiece> kept, rest;
    clip(unit, {0.0 - s, 1.0 - s, 0.0 - s, 0.0 - s}, kept);
    clip(unit, {s - 0.0, s - 1.0, s - 0.0, s - 0.0}, rest);
    double vk = 0.0, vr = 0.0;
    for (const auto& p : kept) vk += p.volume();
    for (const auto& p : rest) vr += p.volume();
    EXPECT_NEAR(vk, std::pow(1.0 - s, 3) / 6.0, 1e-15);
    EXPECT_NEAR(vk + vr, 1.0 / 6.0, 1e-15);
    // Temperature (here T = x) is carried linearly: every kept vertex has T >= s.
    for (const auto& p : kept)
      for (int v = 0; v < 4; ++v) {
        EXPECT_GE(p.t[v], s - 1e-15);
        EXPECT_NEAR(p.t[v], p.x[v].x(), 1e-15);
      }
  }
}

TEST(Clipping, RandomPlanesSplitVolumeExactly) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n = 0; n < 500; ++n) {
    TetPiece p;
    for (int v = 0; v < 4; ++v) {
      p.x[v] = Eigen::Vector3d(u(rng), u(rng), u(rng));
      p.t[v] = u(rng);
    }
    const Eigen::Vector3d normal(u(rng), u(rng), u(rng));
    const double c = 0.3 * u(rng);
    std::array<double, 4> f, g;
    for (int v = 0; v < 4; ++v) {
      f[v] = normal.dot(p.x[v]) - c;
      g[v] = -f[v];
    }
    std::vector<TetPiece> a, b;
    clip(p, f, a);
    clip(p, g, b);
    double va = 0.0, vb = 0.0;
    for (const auto& q : a) va += q.volume();
    for (const auto& q : b) vb += q.volume();
    EXPECT_NEAR(va + vb, p.volume(), 1e-14);
    // Every vertex of a kept piece lies on the kept side.
    for (const auto& q : a)
      for (int v = 0; v < 4; ++v) EXPECT_GE(normal.dot(q.x[v]) - c, -1e-14);
  }
}
