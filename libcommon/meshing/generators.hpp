#pragma once
// Tetrahedral meshes of the specimen shapes, Gmsh import, and a quality summary.
// (Contract agreed between the heating and seeding stages; implemented in libcommon/meshing.)
#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "mesh/tet_mesh.hpp"

namespace solidus::meshing {

// The surface under a grip: lateral faces whose centroid lies at axial position z in
// [start, start + length] get the tag `name` instead of "lateral".
struct GripContact {
  std::string name;     // e.g. "grip_left"
  double start = 0.0;   // m, axial
  double length = 0.0;  // m
};

// A cylinder along z from 0 to `length`, axis at x = y = 0. Tags: "lateral", "end_low"
// (z = 0), "end_high" (z = length), and one per grip contact.
struct CylinderSpec {
  double diameter = 0.010;      // m
  double length = 0.125;        // m
  double element_size = 0.001;  // m, target edge length
  std::vector<GripContact> grips;
};
mesh::TetMesh make_cylinder(const CylinderSpec& spec);

// An axis-aligned box. Tags: "x_low", "x_high", "y_low", "y_high", "z_low", "z_high".
struct BoxSpec {
  Eigen::Vector3d lower{0, 0, 0}, upper{1, 1, 1};  // m
  double element_size = 0.1;                       // m
};
mesh::TetMesh make_box(const BoxSpec& spec);

// Gmsh MSH 4.1 (ASCII): tetrahedra; physical surface groups become face tags, physical volume
// groups become regions. InputError naming the file and line on anything else.
mesh::TetMesh read_gmsh(const std::filesystem::path& path);

struct Quality {
  std::size_t nodes = 0, tets = 0, boundary_faces = 0;
  double volume = 0.0;                 // m^3
  double min_dihedral_deg = 0.0;       // smallest dihedral angle over all tets
  double max_aspect_ratio = 0.0;       // worst (longest edge / (2*sqrt(6)*inradius)), 1 = regular
};
Quality assess(const mesh::TetMesh& mesh);

}  // namespace solidus::meshing
