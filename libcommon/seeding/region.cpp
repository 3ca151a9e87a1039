#include "seeding/region.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace solidus::seeding {

std::string to_string(RegionKind k) {
  switch (k) {
    case RegionKind::whole: return "whole";
    case RegionKind::threshold: return "threshold";
    case RegionKind::box: return "box";
    case RegionKind::cylinder: return "cylinder";
  }
  return "?";
}

RegionKind region_kind_from_string(const std::string& s) {
  if (s == "whole") return RegionKind::whole;
  if (s == "threshold") return RegionKind::threshold;
  if (s == "box") return RegionKind::box;
  if (s == "cylinder") return RegionKind::cylinder;
  throw InputError("--region: expected whole, threshold, box or cylinder, got '" + s + "'");
}

Region::Region(const RegionSpec& spec) : spec_(spec) {
  switch (spec.kind) {
    case RegionKind::whole:
      break;
    case RegionKind::threshold:
      if (!std::isfinite(spec.threshold)) throw InputError("--threshold-C: expected a finite temperature");
      constraints_.push_back({Eigen::Vector3d::Zero(), 1.0, spec.threshold});
      break;
    case RegionKind::box:
      for (int a = 0; a < 3; ++a) {
        if (!(spec.box_upper[a] > spec.box_lower[a]) || !std::isfinite(spec.box_upper[a] - spec.box_lower[a])) {
          throw InputError("--box-lower/--box-upper: expected finite corners, upper > lower on every axis (m)");
        }
        Eigen::Vector3d n = Eigen::Vector3d::Zero();
        n[a] = 1.0;
        constraints_.push_back({n, 0.0, spec.box_lower[a]});
        constraints_.push_back({-n, 0.0, -spec.box_upper[a]});
      }
      break;
    case RegionKind::cylinder:
      axis_length_ = spec.cylinder_axis.norm();
      if (!(axis_length_ > 0.0) || !std::isfinite(axis_length_) || !(spec.cylinder_radius > 0.0) ||
          !std::isfinite(spec.cylinder_radius)) {
        throw InputError("--cylinder-axis/--cylinder-radius: expected a finite non-zero axis and a finite positive radius (m)");
      }
      axis_unit_ = spec.cylinder_axis / axis_length_;
      // The two end faces are planes; the lateral surface is handled as curved.
      constraints_.push_back({axis_unit_, 0.0, axis_unit_.dot(spec.cylinder_base)});
      constraints_.push_back({-axis_unit_, 0.0, -axis_unit_.dot(spec.cylinder_base) - axis_length_});
      break;
  }
}

double Region::radial_distance(const Eigen::Vector3d& x) const {
  const Eigen::Vector3d r = x - spec_.cylinder_base;
  return (r - r.dot(axis_unit_) * axis_unit_).norm();
}

bool Region::contains(const Eigen::Vector3d& x, double t) const {
  for (const auto& c : constraints_) {
    if (!(c(x, t) >= 0.0)) return false;
  }
  if (spec_.kind == RegionKind::cylinder) return radial_distance(x) <= spec_.cylinder_radius;
  return true;
}

void Region::bounding_box(const mesh::TetMesh& mesh, const std::vector<double>& nodal_t,
                          Eigen::Vector3d& lower, Eigen::Vector3d& upper) const {
  lower.setConstant(std::numeric_limits<double>::infinity());
  upper.setConstant(-std::numeric_limits<double>::infinity());
  if (spec_.kind == RegionKind::threshold) {
    // T is linear in each element, so an element reaches the threshold only if a node does.
    for (const auto& tet : mesh.tets) {
      double tmax = nodal_t[tet[0]];
      for (int v = 1; v < 4; ++v) tmax = std::max(tmax, nodal_t[tet[v]]);
      if (!(tmax >= spec_.threshold)) continue;
      for (int v = 0; v < 4; ++v) {
        lower = lower.cwiseMin(mesh.nodes[tet[v]]);
        upper = upper.cwiseMax(mesh.nodes[tet[v]]);
      }
    }
    return;
  }
  for (const auto& x : mesh.nodes) {
    lower = lower.cwiseMin(x);
    upper = upper.cwiseMax(x);
  }
  if (spec_.kind == RegionKind::box) {
    lower = lower.cwiseMax(spec_.box_lower);
    upper = upper.cwiseMin(spec_.box_upper);
  } else if (spec_.kind == RegionKind::cylinder) {
    // Bounding box of a cylinder: the end discs' extents, r * sqrt(1 - a_i^2) on axis i.
    const Eigen::Vector3d top = spec_.cylinder_base + spec_.cylinder_axis;
    Eigen::Vector3d reach;
    for (int a = 0; a < 3; ++a) {
      reach[a] = spec_.cylinder_radius * std::sqrt(std::max(0.0, 1.0 - axis_unit_[a] * axis_unit_[a]));
    }
    lower = lower.cwiseMax(spec_.cylinder_base.cwiseMin(top) - reach);
    upper = upper.cwiseMin(spec_.cylinder_base.cwiseMax(top) + reach);
  }
}

}  // namespace solidus::seeding
