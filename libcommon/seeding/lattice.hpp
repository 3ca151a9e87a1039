#pragma once
/// @brief Regular particle lattices (simple cubic, hexagonal close-packed) with spacing dp.
///
/// A lattice is anchored at an origin and addressed by non-negative integer indices (i, j, k),
/// so a point's identity does not depend on which part of the lattice a region keeps: seeding
/// a sub-region keeps a subset of the points seeding the whole mesh would make.
///
/// Simple cubic: x = o + dp (i, j, k); one point per dp^3.
/// HCP (ABAB stacking): triangular layers of nearest-neighbour distance dp, rows dp*sqrt(3)/2
/// apart, layers dp*sqrt(2/3) apart, B layers shifted by (dp/2, dp*sqrt(3)/6); every point has
/// 12 neighbours at exactly dp and the volume per point is dp^3/sqrt(2).
#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>

namespace solidus::seeding {

enum class LatticeType { simple_cubic, hexagonal_close_packed };

std::string to_string(LatticeType t);            // "sc" | "hcp"
LatticeType lattice_type_from_string(const std::string& s);  // InputError on anything else

// An inclusive range of lattice indices.
struct IndexBox {
  std::array<std::int64_t, 3> lower{0, 0, 0}, upper{-1, -1, -1};
  bool empty() const;
  std::int64_t count(int axis) const { return upper[axis] - lower[axis] + 1; }
  std::int64_t size() const;  // number of index triples (0 if empty)
};

class Lattice {
 public:
  // `origin` is the position of point (0, 0, 0); `spacing` is dp (the nearest-neighbour distance).
  Lattice(LatticeType type, double spacing, const Eigen::Vector3d& origin);

  LatticeType type() const { return type_; }
  double spacing() const { return dp_; }
  const Eigen::Vector3d& origin() const { return origin_; }
  // Volume each point stands for: dp^3 (SC) or dp^3/sqrt(2) (HCP).
  double volume_per_point() const;
  // Distance between neighbouring index planes along each axis.
  const Eigen::Vector3d& axis_step() const { return step_; }

  Eigen::Vector3d point(std::int64_t i, std::int64_t j, std::int64_t k) const {
    if (type_ == LatticeType::simple_cubic) {
      return origin_ + Eigen::Vector3d(double(i) * step_.x(), double(j) * step_.y(), double(k) * step_.z());
    }
    // Row (j) and layer (k) parity shift the points; indices are non-negative by construction.
    const double odd_row = double(j & 1), odd_layer = double(k & 1);
    return origin_ + Eigen::Vector3d((double(i) + 0.5 * odd_row + 0.5 * odd_layer) * step_.x(),
                                     (double(j) + odd_layer / 3.0) * step_.y(),
                                     double(k) * step_.z());
  }

  // The indices of every point that may lie in the axis-aligned box [lower, upper] (a superset
  // by at most one index plane on each side; callers test the point itself). Clamped at 0.
  IndexBox indices_covering(const Eigen::Vector3d& lower, const Eigen::Vector3d& upper) const;

 private:
  LatticeType type_;
  double dp_;
  Eigen::Vector3d origin_;
  Eigen::Vector3d step_;
};

}  // namespace solidus::seeding
