#pragma once
// Boundary extraction shared by the generators: the faces that belong to exactly one
// tetrahedron, oriented with the normal pointing out of the body.
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "mesh/tet_mesh.hpp"

namespace solidus::meshing {

// InputError "<what>: <value> m, expected ..." unless `value` is a finite length in
// [1e-90, 1e90] m: then products of three lengths (tetrahedron volumes) stay normal doubles.
void require_meshable_length(double value, const std::string& what);

// "%g" of a number, for messages (std::to_string prints 1e-20 as 0.000000).
std::string format_number(double value);

// Swaps two vertices of every negatively oriented tetrahedron so that all have det > 0.
// Throws RunError on a degenerate (zero or non-finite volume) tetrahedron: callers check their
// input first, so that is a bug.
void orient_positively(mesh::TetMesh& mesh);

// The boundary faces of `mesh` (faces used by one tetrahedron only), each ordered so that
// its right-hand normal points away from the tetrahedron that owns it.
std::vector<std::array<mesh::Index, 3>> boundary_faces(const mesh::TetMesh& mesh);

// Fills mesh.faces / face_tags / tag_names from the boundary, tagging each face with the
// name `classify` returns for it. Tag names are numbered in the order of `tag_order`
// (names not listed there are appended in order of first appearance).
void tag_boundary(mesh::TetMesh& mesh,
                  const std::function<std::string(const std::array<mesh::Index, 3>&)>& classify,
                  const std::vector<std::string>& tag_order);

}  // namespace solidus::meshing
