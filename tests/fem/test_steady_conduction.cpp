// Steady conduction with a uniform source q in a cylinder whose lateral surface is held at T_s
// (ends insulated, so the problem is radial): T - T_s = q (R^2 - r^2) / (4 k), centre rise
// q R^2 / (4 k). The largest nodal error must fall at second order with the element size
// (the faceted boundary is also an O(h^2) geometric error).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fem/heat_conduction.hpp"
#include "fem_test_support.hpp"
#include "meshing/generators.hpp"

using namespace solidus;

namespace {
double max_error(double h) {
  const double radius = 0.005, k = 30.0, q = 1e8, ts = 500.0;
  meshing::CylinderSpec spec;
  spec.diameter = 2 * radius;
  spec.element_size = h;
  spec.length = 2 * h;  // two layers: the solution does not depend on z
  const auto mesh = meshing::make_cylinder(spec);
  const auto mat = test::constant_material(7000.0, 700.0, k);
  const auto rel = mat.enthalpy(materials::EnthalpyModel::tabulated);
  const fem::VolumetricEnthalpy e(mat, *rel);
  const fem::BoundaryLosses none(mesh, {});
  const auto geo = fem::TetGeometry::of(mesh);
  fem::HeatConduction hc(mesh, geo, mat, e, none, {});
  std::vector<mesh::Index> fixed;
  const auto lateral = mesh.tag_index("lateral");
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
    if (mesh.face_tags[f] == lateral) fixed.insert(fixed.end(), mesh.faces[f].begin(), mesh.faces[f].end());
  hc.fix_temperature(fixed, std::vector<double>(fixed.size(), ts));
  std::vector<double> source(mesh.node_count());
  for (std::size_t i = 0; i < source.size(); ++i) source[i] = q * geo.nodal_volume[i];  // consistent for uniform q
  std::vector<double> t(mesh.node_count(), ts), t_old = t;
  const auto rep = hc.step(t_old, t, source, std::numeric_limits<double>::infinity());
  EXPECT_TRUE(rep.converged);
  // Steady: all the heat leaves through the fixed surface.
  EXPECT_NEAR(rep.fixed_outflow, rep.source, 1e-9 * rep.source);
  double err = 0.0;
  for (std::size_t i = 0; i < mesh.node_count(); ++i) {
    const double r2 = mesh.nodes[i].x() * mesh.nodes[i].x() + mesh.nodes[i].y() * mesh.nodes[i].y();
    err = std::max(err, std::abs(t[i] - (ts + q * (radius * radius - r2) / (4 * k))));
  }
  return err / (q * radius * radius / (4 * k));  // relative to the centre rise
}
}  // namespace

TEST(SteadyConduction, ParabolicProfileConvergesAtSecondOrder) {
  const double h[] = {0.005 / 4, 0.005 / 8, 0.005 / 16};
  double e[3];
  for (int i = 0; i < 3; ++i) e[i] = max_error(h[i]);
  const double order1 = std::log(e[0] / e[1]) / std::log(2.0);
  const double order2 = std::log(e[1] / e[2]) / std::log(2.0);
  std::printf("steady parabolic profile: max relative error %.3e %.3e %.3e (h = R/4, R/8, R/16); orders %.2f %.2f\n",
              e[0], e[1], e[2], order1, order2);
  EXPECT_GT(order2, 1.8);
  EXPECT_LT(e[2], 0.01);
}
