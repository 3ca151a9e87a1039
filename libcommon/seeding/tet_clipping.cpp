#include "seeding/tet_clipping.hpp"

#include <Eigen/Geometry>

#include <cmath>

namespace solidus::seeding {

double TetPiece::volume() const {
  return std::abs((x[1] - x[0]).cross(x[2] - x[0]).dot(x[3] - x[0])) / 6.0;
}

namespace {

struct Vertex {
  Eigen::Vector3d x;
  double t;
};

Vertex vertex(const TetPiece& p, int i) { return {p.x[i], p.t[i]}; }

// The point where f = 0 on edge (a, b), f(a) >= 0 > f(b).
Vertex crossing(const TetPiece& p, const std::array<double, 4>& f, int a, int b) {
  const double s = f[a] / (f[a] - f[b]);
  return {p.x[a] + s * (p.x[b] - p.x[a]), p.t[a] + s * (p.t[b] - p.t[a])};
}

void emit(std::vector<TetPiece>& out, const Vertex& a, const Vertex& b, const Vertex& c, const Vertex& d) {
  out.push_back(TetPiece{{a.x, b.x, c.x, d.x}, {a.t, b.t, c.t, d.t}});
}

// A triangular prism (p0 p1 p2 over q0 q1 q2, p_i joined to q_i) as three tetrahedra.
void emit_prism(std::vector<TetPiece>& out, const Vertex& p0, const Vertex& p1, const Vertex& p2,
                const Vertex& q0, const Vertex& q1, const Vertex& q2) {
  emit(out, p0, p1, p2, q0);
  emit(out, p1, p2, q0, q1);
  emit(out, p2, q0, q1, q2);
}

}  // namespace

void clip(const TetPiece& piece, const std::array<double, 4>& f, std::vector<TetPiece>& out) {
  int kept[4], cut[4], nk = 0, nc = 0;
  for (int i = 0; i < 4; ++i) {
    if (f[i] >= 0.0) kept[nk++] = i;
    else cut[nc++] = i;
  }
  if (nc == 0) {
    out.push_back(piece);
    return;
  }
  if (nk == 0) return;
  if (nk == 1) {
    const int a = kept[0];
    emit(out, vertex(piece, a), crossing(piece, f, a, cut[0]), crossing(piece, f, a, cut[1]),
         crossing(piece, f, a, cut[2]));
  } else if (nk == 2) {
    const int a = kept[0], b = kept[1], c = cut[0], d = cut[1];
    emit_prism(out, vertex(piece, a), crossing(piece, f, a, c), crossing(piece, f, a, d),
               vertex(piece, b), crossing(piece, f, b, c), crossing(piece, f, b, d));
  } else {  // three kept: the tetrahedron less the corner at the cut vertex
    const int d = cut[0];
    emit_prism(out, vertex(piece, kept[0]), vertex(piece, kept[1]), vertex(piece, kept[2]),
               crossing(piece, f, kept[0], d), crossing(piece, f, kept[1], d),
               crossing(piece, f, kept[2], d));
  }
}

}  // namespace solidus::seeding
