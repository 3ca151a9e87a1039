#pragma once
// Virtual thermocouples: a point inside the mesh, located once in the tetrahedron that
// contains it, read by linear interpolation of the nodal field (the element's shape functions).
// A point on the curved surface of a cylinder may lie just outside the faceted mesh; it is then
// read in the nearest tetrahedron with its barycentric coordinates clipped to the element.
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "cli/tool.hpp"
#include "mesh/tet_mesh.hpp"

namespace solidus::fem {

struct Probe {
  std::string name;
  Eigen::Vector3d position;  // m
  std::size_t tet = 0;
  std::array<double, 4> weights{};  // barycentric, sum 1
  double outside_distance = 0.0;    // m, > 0 if the point lies outside the mesh

  double read(const mesh::TetMesh& mesh, const std::vector<double>& nodal) const;
};

// InputError naming `option` and the probe if it lies farther than `tolerance` (m) from the mesh.
Probe locate_probe(const mesh::TetMesh& mesh, const std::string& name, const Eigen::Vector3d& position,
                   double tolerance, const std::string& option = "--probe");

using cli::parse_probe;
using cli::check_probe_name;
using cli::check_probe_names;

}  // namespace solidus::fem
