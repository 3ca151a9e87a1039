// Point location and P1 interpolation: the spatial index against a brute-force search, a
// linear field reproduced to round-off, a quadratic one converging at second order.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/error.hpp"
#include "meshing/generators.hpp"
#include "seeding/tet_locator.hpp"
#include "seeding_test_support.hpp"

using namespace solidus;
using namespace solidus::seeding;

TEST(TetLocator, AgreesWithBruteForceOnANonConvexMesh) {
  // An L-shaped block: the cubes with i >= 2 and j >= 2 are missing, so a quarter of the
  // bounding box is outside the mesh though inside the index's grid.
  const auto m = test::kuhn_box({0, 0, 0}, {1, 1, 0.5}, {4, 4, 2}, 0.2,
                                [](int i, int j, int) { return i < 2 || j < 2; });
  const TetLocator locator(m);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-0.05, 1.05);
  int inside = 0, outside = 0;
  for (int n = 0; n < 3000; ++n) {
    const Eigen::Vector3d p(u(rng), u(rng), 0.5 * u(rng));
    const auto loc = locator.locate(p);
    const bool brute = test::inside_by_brute_force(m, p);
    ASSERT_EQ(loc.has_value(), brute) << p.transpose();
    if (loc) {
      ++inside;
      // The weights are the element's barycentric coordinates: they rebuild the point.
      Eigen::Vector3d q = Eigen::Vector3d::Zero();
      for (int v = 0; v < 4; ++v) q += loc->weights[v] * m.nodes[m.tets[loc->tet][v]];
      EXPECT_LT((q - p).norm(), 1e-14);
      EXPECT_GE(min_coordinate(loc->weights), -1e-12);
    } else {
      ++outside;
    }
  }
  EXPECT_GT(inside, 1000);
  EXPECT_GT(outside, 500);
}

TEST(TetLocator, ReproducesALinearFieldExactly) {
  const auto m = test::kuhn_box({-0.01, 0.0, 0.02}, {0.01, 0.005, 0.05}, {6, 3, 9}, 0.25);
  const TetLocator locator(m);
  auto field = [](const Eigen::Vector3d& x) { return 1700.0 + 3.0e4 * x.x() - 1.1e4 * x.y() + 2.2e4 * x.z(); };
  std::vector<double> nodal;
  for (const auto& x : m.nodes) nodal.push_back(field(x));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> ux(-0.01, 0.01), uy(0.0, 0.005), uz(0.02, 0.05);
  double worst = 0.0;
  for (int n = 0; n < 20000; ++n) {
    const Eigen::Vector3d p(ux(rng), uy(rng), uz(rng));
    const auto loc = locator.locate(p);
    ASSERT_TRUE(loc);
    const double t = interpolate(m.tets[loc->tet], loc->weights, nodal);
    worst = std::max(worst, std::abs(t - field(p)) / std::abs(field(p)));
  }
  std::printf("linear field: worst relative error %.3e over 20000 random points\n", worst);
  EXPECT_LT(worst, 1e-12);
}

TEST(TetLocator, QuadraticFieldConvergesAtSecondOrder) {
  // T = x^2 + 2 y^2 + x z on the unit cube; the P1 interpolation error is O(h^2).
  auto field = [](const Eigen::Vector3d& x) { return x.x() * x.x() + 2.0 * x.y() * x.y() + x.x() * x.z(); };
  std::vector<double> h, err;
  for (double size : {0.25, 0.125, 0.0625}) {
    meshing::BoxSpec spec;
    spec.element_size = size;
    const auto m = meshing::make_box(spec);
    const TetLocator locator(m);
    std::vector<double> nodal;
    for (const auto& x : m.nodes) nodal.push_back(field(x));
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    double sum2 = 0.0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d p(u(rng), u(rng), u(rng));
      const auto loc = locator.locate(p);
      ASSERT_TRUE(loc);
      const double e = interpolate(m.tets[loc->tet], loc->weights, nodal) - field(p);
      sum2 += e * e;
    }
    h.push_back(size);
    err.push_back(std::sqrt(sum2 / n));
  }
  for (std::size_t i = 1; i < h.size(); ++i) {
    const double order = std::log(err[i - 1] / err[i]) / std::log(h[i - 1] / h[i]);
    std::printf("quadratic field: h %.4g -> %.4g, RMS error %.3e -> %.3e, order %.3f\n", h[i - 1], h[i],
                err[i - 1], err[i], order);
    EXPECT_NEAR(order, 2.0, 0.1);
  }
}

TEST(TetLocator, RejectsAnEmptyMesh) {
  mesh::TetMesh empty;
  EXPECT_THROW(TetLocator{empty}, InputError);
}
