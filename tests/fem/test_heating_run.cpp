// A Gleeble-like heating run of C45 on a coarse mesh with the seed's programme
// (20 degC/s to 1350, 1 degC/s to 1430, hold 30 s): the energy balance (Joule input =
// enthalpy change + losses on each tag) closes within 0.5 %, and the controller keeps the
// control thermocouple within +-2 K of the programme after the first second of each segment.
// Then the two tools end to end through their checkpoints.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/units.hpp"
#include "fem/heating_stage.hpp"
#include "io/checkpoint.hpp"
#include "meshing/generators.hpp"
#include "test_support.hpp"

using namespace solidus;

TEST(HeatingRun, EnergyBalanceAndControlTracking) {
  meshing::CylinderSpec spec;
  spec.element_size = 0.005 / 3;
  spec.grips = {{"grip_low", 0.0, 0.040}, {"grip_high", 0.085, 0.040}};
  const auto mesh = meshing::make_cylinder(spec);
  const auto mat = materials::load_material(SOLIDUS_C45_FILE);
  const auto rel = mat.enthalpy(materials::EnthalpyModel::tabulated);
  fem::HeatStageOptions o;  // the stage's defaults: radiation, grip contact, PID on power
  const auto settings = fem::heating_settings(o);
  fem::HeatingSimulation sim(mesh, mat, *rel, settings);
  sim.run(nullptr);
  const auto& e = sim.energy_series();
  const double joule = e.column("joule_energy").back();
  const double dh = e.column("enthalpy_change").back();
  double losses = 0.0;
  for (const auto& name : e.names)
    if (name.rfind("loss_", 0) == 0) losses += e.column(name).back();
  const double imbalance = (joule - dh - losses) / joule;
  const double tracking = sim.max_tracking_error(1.0);
  std::printf("heating run: Joule %.1f J, enthalpy change %.1f J, losses %.1f J, imbalance %.3e; "
              "largest control error after 1 s of each segment %.3f K; centre %.1f degC\n",
              joule, dh, losses, imbalance, tracking,
              units::kelvin_to_celsius(sim.probe_series().column("centre").back()));
  EXPECT_GT(losses, 0.0);
  EXPECT_GT(dh, 0.0);
  EXPECT_LT(std::abs(imbalance), 0.005);
  EXPECT_LE(tracking, 2.0);
  // The end of the programme is reached at the programmed temperature.
  EXPECT_NEAR(sim.time(), 66.5 + 80.0 + 30.0, 1e-9);
}

TEST(HeatTool, MeshThenHeatThroughCheckpoints) {
  test::TempDir dir;
  std::string out;
  const auto mesh = dir / "mesh.h5", heat = dir / "heat.h5";
  ASSERT_EQ(test::run_command(std::string(SOLIDUS_MESH_EXE) + " -q -o " + mesh.string() + " --element-size 0.0025", &out), 0)
      << out;
  ASSERT_EQ(test::run_command(std::string(SOLIDUS_HEAT_EXE) + " -q -i " + mesh.string() + " -o " + heat.string() +
                                  " --material " + SOLIDUS_C45_FILE +
                                  " --programme 'ramp 50 300; hold 2' --snapshot-interval 2",
                              &out),
            0)
      << out;
  io::CheckpointReader r(heat, {io::Stage::heat});
  const auto steps = r.steps();
  ASSERT_GE(steps.size(), 3u);
  const auto t = r.read_nodal(-1, "temperature");
  EXPECT_EQ(t.unit, "K");
  for (const char* s : {"probes", "energy", "control"}) {
    const auto names = r.series_names();
    EXPECT_NE(std::find(names.begin(), names.end(), s), names.end()) << s;
  }
  const auto control = r.read_series("control");
  EXPECT_NEAR(control.column("setpoint").back(), units::celsius_to_kelvin(300.0), 1e-9);
  EXPECT_TRUE(r.has_state("heat"));
  // Bad input: exit code 2, one line naming the problem, no output file.
  EXPECT_EQ(test::run_command(std::string(SOLIDUS_HEAT_EXE) + " -q -i " + mesh.string() + " -o " + (dir / "bad.h5").string() +
                                  " --material " + SOLIDUS_C45_FILE + " --programme 'ramp 0 300'",
                              &out),
            2)
      << out;
  EXPECT_NE(out.find("--programme"), std::string::npos) << out;
  EXPECT_EQ(test::run_command(std::string(SOLIDUS_HEAT_EXE) + " -q -i " + mesh.string() + " -o " + (dir / "bad.h5").string() +
                                  " --material " + SOLIDUS_C45_FILE + " --radiation-tags nowhere",
                              &out),
            2)
      << out;
  EXPECT_NE(out.find("nowhere"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.h5"));
}
