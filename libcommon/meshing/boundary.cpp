#include "meshing/boundary.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <unordered_map>

#include "core/error.hpp"

namespace solidus::meshing {

using mesh::Index;

void require_meshable_length(double value, const std::string& what) {
  if (!(value >= 1e-90 && value <= 1e90))
    throw InputError(what + ": " + format_number(value) + " m, expected a finite length between 1e-90 m and 1e90 m");
}

std::string format_number(double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", value);
  return buf;
}

void orient_positively(mesh::TetMesh& mesh) {
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    const double v = mesh::tet_volume(mesh, t);
    // Inputs are checked before this (generators: their sizes; Gmsh: each tetrahedron), so a
    // zero or non-finite volume here is a generator's bug.
    if (!(std::abs(v) > 0.0) || !std::isfinite(v))
      throw RunError("mesh generator: tetrahedron " + std::to_string(t) + " is degenerate");
    if (v < 0.0) std::swap(mesh.tets[t][2], mesh.tets[t][3]);
  }
}

std::vector<std::array<Index, 3>> boundary_faces(const mesh::TetMesh& mesh) {
  // Local faces of a positively oriented tet (a,b,c,d) with outward normals.
  static constexpr int local[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  struct Key {
    std::array<Index, 3> s;
    bool operator==(const Key& o) const { return s == o.s; }
  };
  struct Hash {
    std::size_t operator()(const Key& k) const {
      std::size_t h = static_cast<std::size_t>(k.s[0]);
      h = h * 1000003u ^ static_cast<std::size_t>(k.s[1]);
      h = h * 1000003u ^ static_cast<std::size_t>(k.s[2]);
      return h;
    }
  };
  // For each sorted face: count and the first oriented occurrence (tet order = determinism).
  std::unordered_map<Key, std::pair<int, std::size_t>, Hash> seen;
  std::vector<std::array<Index, 3>> oriented;
  seen.reserve(mesh.tets.size() * 2);
  oriented.reserve(mesh.tets.size() * 4);
  for (const auto& tet : mesh.tets) {
    for (const auto& f : local) {
      std::array<Index, 3> face{tet[f[0]], tet[f[1]], tet[f[2]]};
      Key key{face};
      std::sort(key.s.begin(), key.s.end());
      auto [it, inserted] = seen.try_emplace(key, 0, oriented.size());
      if (inserted) oriented.push_back(face);
      ++it->second.first;
    }
  }
  std::vector<std::array<Index, 3>> result;
  for (std::size_t i = 0; i < oriented.size(); ++i) {
    Key key{oriented[i]};
    std::sort(key.s.begin(), key.s.end());
    const auto& entry = seen.at(key);
    if (entry.first == 1) result.push_back(oriented[i]);
    else if (entry.first > 2)
      throw RunError("mesh: a face is shared by more than two tetrahedra (non-manifold mesh)");
  }
  return result;
}

void tag_boundary(mesh::TetMesh& mesh,
                  const std::function<std::string(const std::array<Index, 3>&)>& classify,
                  const std::vector<std::string>& tag_order) {
  mesh.faces = boundary_faces(mesh);
  mesh.tag_names = tag_order;
  std::map<std::string, Index> index;
  for (std::size_t i = 0; i < tag_order.size(); ++i) index[tag_order[i]] = static_cast<Index>(i);
  mesh.face_tags.clear();
  mesh.face_tags.reserve(mesh.faces.size());
  for (const auto& f : mesh.faces) {
    const std::string name = classify(f);
    auto it = index.find(name);
    if (it == index.end()) {
      it = index.emplace(name, static_cast<Index>(mesh.tag_names.size())).first;
      mesh.tag_names.push_back(name);
    }
    mesh.face_tags.push_back(it->second);
  }
}

}  // namespace solidus::meshing
