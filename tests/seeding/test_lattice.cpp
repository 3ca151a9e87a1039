// Lattices: spacing, neighbour count and volume per point against the crystallography of the
// simple cubic and hexagonal close-packed arrangements.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "seeding/lattice.hpp"

using namespace solidus::seeding;

namespace {

std::vector<Eigen::Vector3d> points_in(const Lattice& l, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  std::vector<Eigen::Vector3d> pts;
  const IndexBox b = l.indices_covering(lo, hi);
  for (auto k = b.lower[2]; k <= b.upper[2]; ++k)
    for (auto j = b.lower[1]; j <= b.upper[1]; ++j)
      for (auto i = b.lower[0]; i <= b.upper[0]; ++i) {
        const Eigen::Vector3d x = l.point(i, j, k);
        if ((x.array() >= lo.array()).all() && (x.array() <= hi.array()).all()) pts.push_back(x);
      }
  return pts;
}

// Every point far enough from the sample's faces has `expected` neighbours at exactly dp and
// none closer.
void check_neighbours(LatticeType type, int expected) {
  const double dp = 0.1;
  const Lattice l(type, dp, Eigen::Vector3d::Zero());
  const Eigen::Vector3d lo(0, 0, 0), hi(1.0, 1.0, 1.0);
  const auto pts = points_in(l, lo, hi);
  int checked = 0;
  for (const auto& p : pts) {
    if ((p.array() < 0.25).any() || (p.array() > 0.75).any()) continue;
    int at_dp = 0;
    double nearest = 1e9;
    for (const auto& q : pts) {
      const double d = (p - q).norm();
      if (d == 0.0) continue;
      nearest = std::min(nearest, d);
      if (std::abs(d - dp) < 1e-12) ++at_dp;
    }
    EXPECT_EQ(at_dp, expected);
    EXPECT_NEAR(nearest, dp, 1e-12);
    ++checked;
  }
  EXPECT_GT(checked, 50);
}

}  // namespace

TEST(Lattice, SimpleCubicHasSixNeighboursAtDp) { check_neighbours(LatticeType::simple_cubic, 6); }
TEST(Lattice, HexagonalClosePackedHasTwelveNeighboursAtDp) {
  check_neighbours(LatticeType::hexagonal_close_packed, 12);
}

TEST(Lattice, VolumePerPointMatchesThePackingDensity) {
  // Counting points in a large box: count x volume_per_point -> box volume (the HCP value is
  // the packing fraction pi/(3 sqrt 2) of spheres of diameter dp).
  for (LatticeType type : {LatticeType::simple_cubic, LatticeType::hexagonal_close_packed}) {
    const double dp = 0.05;
    const Lattice l(type, dp, Eigen::Vector3d::Zero());
    // Faces off the lattice planes, so no plane of points is counted twice.
    const Eigen::Vector3d lo(0.2123, 0.2123, 0.2123), hi(2.2123, 2.2123, 2.2123);
    const double n = double(points_in(l, lo, hi).size());
    EXPECT_NEAR(n * l.volume_per_point() / 8.0, 1.0, 0.03) << to_string(type);
  }
  const Lattice hcp(LatticeType::hexagonal_close_packed, 1.0, Eigen::Vector3d::Zero());
  EXPECT_NEAR(M_PI / 6.0 / hcp.volume_per_point(), M_PI / (3.0 * std::sqrt(2.0)), 1e-15);
}

TEST(Lattice, IndicesCoveringHoldEveryPointInTheBox) {
  const double dp = 0.07;
  for (LatticeType type : {LatticeType::simple_cubic, LatticeType::hexagonal_close_packed}) {
    const Lattice l(type, dp, Eigen::Vector3d(0.01, -0.02, 0.03));
    const Eigen::Vector3d lo(0.3, 0.1, 0.2), hi(0.9, 0.5, 0.7);
    const IndexBox b = l.indices_covering(lo, hi);
    // Scan a far larger index range: no point inside the box may fall outside `b`.
    for (std::int64_t k = 0; k < 40; ++k)
      for (std::int64_t j = 0; j < 40; ++j)
        for (std::int64_t i = 0; i < 40; ++i) {
          const Eigen::Vector3d x = l.point(i, j, k);
          if ((x.array() >= lo.array()).all() && (x.array() <= hi.array()).all()) {
            EXPECT_TRUE(i >= b.lower[0] && i <= b.upper[0] && j >= b.lower[1] && j <= b.upper[1] &&
                        k >= b.lower[2] && k <= b.upper[2]);
          }
        }
  }
}

TEST(Lattice, RejectsBadNames) {
  EXPECT_EQ(lattice_type_from_string("hcp"), LatticeType::hexagonal_close_packed);
  EXPECT_THROW(lattice_type_from_string("fcc"), solidus::InputError);
  EXPECT_THROW(Lattice(LatticeType::simple_cubic, 0.0, Eigen::Vector3d::Zero()), solidus::InputError);
}
