#pragma once
/// @brief The part of the mesh that gets particles: the whole mesh, where the FE temperature
/// is at or above a threshold (by default the molten and mushy zone plus a margin), or a clip
/// box or cylinder.
///
/// A region is a test on a point and its interpolated temperature. For exact integration
/// over it, its boundary is described as linear constraints (f >= 0, linear in position and
/// temperature, so planar inside each P1 element) plus, for the cylinder, a curved lateral
/// surface.
#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

#include "mesh/tet_mesh.hpp"

namespace solidus::seeding {

enum class RegionKind { whole, threshold, box, cylinder };
std::string to_string(RegionKind k);                           // "whole" | "threshold" | "box" | "cylinder"
RegionKind region_kind_from_string(const std::string& s);      // InputError on anything else

struct RegionSpec {
  RegionKind kind = RegionKind::threshold;
  double threshold = 0.0;                  // K: threshold regions keep T >= threshold
  Eigen::Vector3d box_lower{0, 0, 0};      // m
  Eigen::Vector3d box_upper{0, 0, 0};      // m
  Eigen::Vector3d cylinder_base{0, 0, 0};  // m, centre of one end face
  Eigen::Vector3d cylinder_axis{0, 0, 1};  // m, from the base centre to the other end's centre
  double cylinder_radius = 0.0;            // m
};

// f(x, T) = normal . x + t_coefficient * T - offset; the region keeps f >= 0.
struct LinearConstraint {
  Eigen::Vector3d normal{0, 0, 0};
  double t_coefficient = 0.0;
  double offset = 0.0;
  double operator()(const Eigen::Vector3d& x, double t) const {
    return normal.dot(x) + t_coefficient * t - offset;
  }
};

class Region {
 public:
  explicit Region(const RegionSpec& spec);  // InputError on an empty box or a degenerate cylinder

  const RegionSpec& spec() const { return spec_; }
  bool contains(const Eigen::Vector3d& x, double t) const;

  const std::vector<LinearConstraint>& linear_constraints() const { return constraints_; }
  bool has_curved_boundary() const { return spec_.kind == RegionKind::cylinder; }
  // Distance of x from the cylinder's axis line (cylinder regions only), m.
  double radial_distance(const Eigen::Vector3d& x) const;

  // A box holding every point of the mesh in the region (for the lattice), given the nodal
  // temperature; empty (upper < lower) if no element can reach the region.
  void bounding_box(const mesh::TetMesh& mesh, const std::vector<double>& nodal_t,
                    Eigen::Vector3d& lower, Eigen::Vector3d& upper) const;

 private:
  RegionSpec spec_;
  Eigen::Vector3d axis_unit_{0, 0, 1};
  double axis_length_ = 0.0;
  std::vector<LinearConstraint> constraints_;
};

}  // namespace solidus::seeding
