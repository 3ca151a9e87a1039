#pragma once
/// @brief Exact clipping of a tetrahedron by the zero level of a function that is linear on
/// it, giving the kept part as at most three tetrahedra.
///
/// Used to integrate over a region whose boundary is planar inside each element (a clip box,
/// the isotherm T = threshold of a P1 temperature field) and to split elements where a
/// material table has a breakpoint, so that each piece carries a polynomial integrand that a
/// quadrature rule integrates exactly.
#include <Eigen/Core>

#include <array>
#include <vector>

namespace solidus::seeding {

// A tetrahedral piece of an element with the (linear) temperature at its vertices.
struct TetPiece {
  std::array<Eigen::Vector3d, 4> x;
  std::array<double, 4> t{};  // K

  double volume() const;  // unsigned, m^3
};

// Appends to `out` the part of `piece` where f >= 0, f given by its values at the vertices
// and linear in between: nothing, the whole piece, one tetrahedron (one vertex kept) or three
// (a prism, two or three vertices kept). New vertices are interpolated linearly, position and
// temperature alike, which is exact for linear fields.
void clip(const TetPiece& piece, const std::array<double, 4>& f, std::vector<TetPiece>& out);

}  // namespace solidus::seeding
