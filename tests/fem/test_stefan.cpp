// Two-phase Stefan solidification by solidus-heat (REFERENCE-DATA.md §1, the steel-like
// example; cases/materials/stefan-steel.csv, a 1 K mushy range centred on T_m = 1450 C):
//  - the material file's enthalpy relations are Neumann's sharp-interface enthalpy outside the
//    mushy range (tabulated exactly; seed short of it by its missing mushy sensible heat);
//  - a slab quenched at x = 0 (a convective face of h = 1e8 W/(m^2 K), a film of k/h = 0.3 um,
//    towards a 1300 C sink) from 1500 C runs at solidus-heat's default time step, --dt-min and
//    Newton settings (issue #21: the temperature Newton step failed there at the first steps)
//    and puts the front at 10 s within 2 % of Neumann's solution, its profile at the
//    reference's tabulated points within 1 % of T_i - T_w.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "io/checkpoint.hpp"
#include "materials/material.hpp"
#include "neumann_stefan.hpp"
#include "test_support.hpp"

using namespace solidus;

namespace {
constexpr double kelvin = 273.15;
}

// The reference itself: our bisection reproduces REFERENCE-DATA §1's lambda, s(10 s) and its
// temperature table (each given to its last printed digit).
TEST(StefanReference, NeumannSolutionReproducesTheTabulatedValues) {
  const test::NeumannStefan n;
  EXPECT_NEAR(n.lambda(), test::neumann_lambda, 5e-7);
  EXPECT_NEAR(n.front(10.0) * 1e3, test::neumann_front_10s_mm, 5e-5);
  for (const auto& p : test::neumann_table_10s()) EXPECT_NEAR(n.temperature(p.x_mm * 1e-3, 10.0), p.t_C, 5e-4) << p.x_mm;
}

// Outside the mushy range the tabulated H(T) is Neumann's enthalpy: c_s T below, and between a
// solid and a liquid temperature H differs by c_s (T_m - T_1) + L + c_l (T_2 - T_m). The seed's
// relation (Eqs. 9-10) holds no sensible heat across the range: (c_s + c_l)/2 x 1 K = 750 J/kg less.
TEST(StefanMaterial, TabulatedEnthalpyIsNeumannsOutsideTheMushyRange) {
  const auto mat = materials::load_material(SOLIDUS_STEFAN_FILE);
  EXPECT_DOUBLE_EQ(mat.solidus, 1449.5 + kelvin);
  EXPECT_DOUBLE_EQ(mat.liquidus, 1450.5 + kelvin);
  const double tm = 1450.0 + kelvin, cs = 700.0, cl = 800.0, latent = 260e3;
  const auto tab = mat.enthalpy(materials::EnthalpyModel::tabulated);
  const auto seed = mat.enthalpy(materials::EnthalpyModel::seed);
  for (const double t1 : {20.0 + kelvin, 1300.0 + kelvin, 1449.5 + kelvin}) {
    EXPECT_NEAR(tab->enthalpy(t1), cs * t1, 1e-12 * cs * t1);
    for (const double t2 : {1450.5 + kelvin, 1500.0 + kelvin, 2000.0 + kelvin}) {
      const double neumann = cs * (tm - t1) + latent + cl * (t2 - tm);
      EXPECT_NEAR(tab->enthalpy(t2) - tab->enthalpy(t1), neumann, 1e-9 * neumann) << t1 << " " << t2;
      EXPECT_NEAR(seed->enthalpy(t2) - seed->enthalpy(t1), neumann - 750.0, 1e-9 * neumann) << t1 << " " << t2;
    }
  }
}

namespace {
struct FrontResult {
  double front_mm = 0.0, worst_profile_K = 0.0;
  std::size_t steps = 0;
  double newton = 0.0;
};

// A 20 mm x e x e slab of box tetrahedra of size e (one cell across, so the field is 1-D along
// x), quenched at x_low; every solver setting at solidus-heat's default.
FrontResult quench(const test::TempDir& dir, double element, const std::string& model) {
  const auto mesh = dir / "slab.h5", heat = dir / ("stefan-" + model + ".h5");
  std::string out;
  const std::string e = std::to_string(element);
  EXPECT_EQ(test::run_command(std::string(SOLIDUS_MESH_EXE) + " -q -o " + mesh.string() +
                                  " --shape box --box-lower 0,0,0 --box-upper 0.02," + e + "," + e +
                                  " --element-size " + e,
                              &out),
            0)
      << out;
  // No current (power off for the whole programme), no radiation or grip contact (tags given
  // with zero coefficients), the quench as convection on x_low.
  EXPECT_EQ(test::run_command(std::string(SOLIDUS_HEAT_EXE) + " -q -i " + mesh.string() + " -o " + heat.string() +
                                  " --material " + SOLIDUS_STEFAN_FILE + " --enthalpy-model " + model +
                                  " --initial-C 1500 --programme 'off 10'"
                                  " --radiation-tags y_low --emissivity 0 --contact-tags y_high --contact-h 0"
                                  " --convection-tags x_low --convection-h 1e8 --convection-ambient-C 1300"
                                  " --electrode-high x_high --electrode-low x_low --control-point 0.01,0,0"
                                  " --probe wall:0,0,0 --snapshot-interval 10",
                              &out),
            0)
      << out;
  FrontResult res;
  io::CheckpointReader r(heat, {io::Stage::heat});
  const auto m = r.read_mesh();
  const auto t = r.read_nodal(-1, "temperature");
  EXPECT_NEAR(r.steps().back().time, 10.0, 1e-9);
  std::vector<std::pair<double, double>> line;  // the edge y = z = 0
  for (std::size_t i = 0; i < m.node_count(); ++i)
    if (m.nodes[i].y() == 0.0 && m.nodes[i].z() == 0.0) line.push_back({m.nodes[i].x(), t.values[i] - kelvin});
  std::sort(line.begin(), line.end());
  std::vector<double> x, temp;
  for (const auto& [a, b] : line) x.push_back(a), temp.push_back(b);
  res.front_mm = test::first_crossing(x, temp, 1450.0) * 1e3;
  for (const auto& p : test::neumann_table_10s())
    res.worst_profile_K = std::max(res.worst_profile_K, std::fabs(test::interpolate(x, temp, p.x_mm * 1e-3) - p.t_C));
  const auto control = r.read_series("control");
  res.steps = control.rows() - 1;
  for (double it : control.column("iterations")) res.newton += it;
  return res;
}
}  // namespace

// 0.25 mm elements (80 along the 20 mm slab; the front at 10 s is 23 elements in).
TEST(StefanFem, OneKelvinMushyQuenchRunsAtTheDefaultsWithTheFrontWithinTwoPercent) {
  test::TempDir dir;
  const double reference = test::neumann_front_10s_mm;
  for (const std::string model : {"tabulated", "seed"}) {
    SCOPED_TRACE(model);
    const auto r = quench(dir, 0.00025, model);
    std::printf("[ figure ] FE Stefan quench, %s H(T), 0.25 mm, defaults: %zu steps, %.2f Newton iterations a step, "
                "front at 10 s %.4f mm (%+.3f %% of %.4f), largest profile error %.3f K at the tabulated points\n",
                model.c_str(), r.steps, r.newton / double(r.steps), r.front_mm, 100.0 * (r.front_mm / reference - 1.0),
                reference, r.worst_profile_K);
    // 50 steps of the default 0.2 s, the last split in two by the sliver rule; a step cut
    // because it did not converge would add at least one.
    EXPECT_LE(r.steps, 51u);
    EXPECT_NEAR(r.front_mm, reference, 0.02 * reference);
    EXPECT_LT(r.worst_profile_K, 0.01 * (1500.0 - 1300.0));
  }
}
