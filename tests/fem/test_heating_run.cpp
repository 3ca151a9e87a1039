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
#include "io/h5.hpp"
#include "meshing/generators.hpp"
#include "test_support.hpp"

using namespace solidus;

// solidus-mesh's default cylinder (the Gleeble specimen) with tetrahedra of this size [m].
std::string mesh_command(const std::filesystem::path& mesh, double element_size) {
  return std::string(SOLIDUS_MESH_EXE) + " -q -o " + mesh.string() + " --element-size " + std::to_string(element_size);
}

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
  while (!sim.finished()) sim.advance();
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
  ASSERT_EQ(test::run_command(mesh_command(mesh, 0.0025), &out), 0) << out;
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

namespace {
// The command line of a short heat run on `mesh` (ramp to 300 degC in 5.6 s, hold 2 s;
// dt 0.2 s, a snapshot every second) with `extra` options.
std::string heat_command(const std::filesystem::path& mesh, const std::filesystem::path& out, const std::string& extra) {
  return std::string(SOLIDUS_HEAT_EXE) + " -q -i " + mesh.string() + " -o " + out.string() + " --material " +
         SOLIDUS_C45_FILE + " --programme 'ramp 50 300; hold 2' --snapshot-interval 1 " + extra;
}
}  // namespace

// A run stopped at step 15 (t = 3 s, a snapshot) and resumed equals the uninterrupted run bit
// for bit: snapshots, series and the state, whose carried preconditioners make the CG iterates
// of the resumed run the same (without them the snapshots differ in the last bits).
TEST(HeatTool, ResumeEqualsUninterruptedRun) {
  test::TempDir dir;
  std::string out;
  const auto mesh = dir / "mesh.h5";
  ASSERT_EQ(test::run_command(mesh_command(mesh, 0.0025), &out), 0) << out;
  ASSERT_EQ(test::run_command(heat_command(mesh, dir / "whole.h5", ""), &out), 0) << out;
  ASSERT_EQ(test::run_command(heat_command(mesh, dir / "part.h5", "--max-steps 15"), &out), 0) << out;
  {
    io::CheckpointReader part(dir / "part.h5", {io::Stage::heat});
    ASSERT_EQ(part.steps().back().step, 15);
    ASSERT_EQ(part.read_state("heat").integers.at("step").front(), 15);
  }
  ASSERT_EQ(test::run_command(heat_command(mesh, dir / "resumed.h5", "--resume " + (dir / "part.h5").string()), &out), 0)
      << out;
  for (const char* object : {"/data", "/series", "/state"})
    EXPECT_EQ(test::h5diff(dir / "whole.h5", dir / "resumed.h5", object, &out), 0) << object << ": " << out;
  // The carried factorisations matter: resumed from a state without them, the solvers
  // factorise afresh and the snapshots differ (in the last bits).
  std::filesystem::copy_file(dir / "part.h5", dir / "no_factors.h5");
  {
    auto f = h5::File::open_rw(dir / "no_factors.h5");
    for (const char* name : {"conduction_factorised_matrix", "potential_factorised_matrix"}) {
      const std::string path = std::string("/state/heat/reals/") + name;
      f.remove(path);
      f.write(path, std::vector<double>{}, {0}, "");
    }
  }
  ASSERT_EQ(test::run_command(heat_command(mesh, dir / "refactorised.h5", "--resume " + (dir / "no_factors.h5").string()), &out), 0)
      << out;
  EXPECT_EQ(test::h5diff(dir / "whole.h5", dir / "refactorised.h5", "/data", &out), 1);
  io::CheckpointReader whole(dir / "whole.h5", {io::Stage::heat});
  EXPECT_EQ(whole.steps().size(), 9u);  // t = 0, 1, ..., 7 s and the end, 7.6 s
  // Another mesh than the run's: one line naming the file and the option, exit 2.
  const auto fine = dir / "fine.h5";
  ASSERT_EQ(test::run_command(mesh_command(fine, 0.002), &out), 0) << out;
  EXPECT_EQ(test::run_command(heat_command(fine, dir / "bad.h5", "--resume " + (dir / "part.h5").string()), &out), 2) << out;
  EXPECT_NE(out.find("part.h5: the run was made with input="), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.h5"));
}

// SIGTERM mid-run (a batch system ending the job): the process ends by the signal, no temporary
// file stays, the checkpoint is kept as stopped with its snapshots and the state of the last
// completed step, and a --resume of it finishes the run equal to an uninterrupted one.
TEST(HeatTool, SigtermKeepsTheCheckpointAndTheResumeEqualsAnUninterruptedRun) {
  test::TempDir dir;
  std::string out;
  const auto mesh = dir / "mesh.h5";
  ASSERT_EQ(test::run_command(mesh_command(mesh, 0.0025), &out), 0) << out;
  // About 1 300 steps, 2-3 s: the signal, 0.3 s after the output appears, comes mid-run.
  const auto args = [&](const std::filesystem::path& output) {
    return std::vector<std::string>{SOLIDUS_HEAT_EXE, "-q", "-i", mesh.string(), "-o", output.string(),
                                    "--material", SOLIDUS_C45_FILE, "--programme", "ramp 50 300; hold 250",
                                    "--snapshot-interval", "10"};
  };
  const int whole = test::wait_process(test::start_process(args(dir / "whole.h5")));
  ASSERT_TRUE(WIFEXITED(whole) && WEXITSTATUS(whole) == 0);
  std::filesystem::create_directory(dir / "part");
  const auto part = dir / "part" / "part.h5";
  const int status = test::interrupt_mid_run(args(part), dir / "part", SIGTERM);
  ASSERT_EQ(test::ended_by_signal(status, SIGTERM, dir / "part"), "");
  {
    io::CheckpointReader r(part, {io::Stage::heat});
    EXPECT_EQ(r.status().rfind("stopped: interrupted by SIGTERM at step ", 0), 0u) << r.status();
    EXPECT_GE(r.read_state("heat").integers.at("step").front(), r.steps().back().step);
  }
  auto resume = args(part);
  resume.insert(resume.end(), {"--resume", part.string()});
  const int resumed = test::wait_process(test::start_process(resume));
  ASSERT_TRUE(WIFEXITED(resumed) && WEXITSTATUS(resumed) == 0);
  for (const char* object : {"/data", "/series", "/state"})
    EXPECT_EQ(test::h5diff(dir / "whole.h5", part, object, &out), 0) << object << ": " << out;
}

// A step that does not converge even at --dt-min stops the run with exit 1 and one line; the
// output is kept, marked stopped, with its snapshots so far and the state of the last completed
// step, from which a resume with workable settings finishes the run.
TEST(HeatTool, NonConvergenceKeepsTheCheckpointForAResume) {
  test::TempDir dir;
  std::string out;
  const auto mesh = dir / "mesh.h5";
  ASSERT_EQ(test::run_command(mesh_command(mesh, 0.0025), &out), 0) << out;
  // Two Newton iterations cannot reach 1e-9 K.
  EXPECT_EQ(test::run_command(heat_command(mesh, dir / "stopped.h5",
                                           "--newton-max-iterations 2 --newton-tolerance-K 1e-9 --dt-min 0.1"),
                              &out),
            1)
      << out;
  EXPECT_NE(out.find("did not converge"), std::string::npos) << out;
  EXPECT_NE(out.find("stopped.h5 keeps the snapshots up to step 0"), std::string::npos) << out;
  {
    io::CheckpointReader r(dir / "stopped.h5", {io::Stage::heat});
    EXPECT_EQ(r.status().rfind("stopped: heat conduction did not converge", 0), 0u) << r.status();
    ASSERT_EQ(r.steps().size(), 1u);
    EXPECT_TRUE(r.has_state("heat"));
  }
  ASSERT_EQ(test::run_command(heat_command(mesh, dir / "finished.h5", "--resume " + (dir / "stopped.h5").string()), &out), 0)
      << out;
  io::CheckpointReader r(dir / "finished.h5", {io::Stage::heat});
  EXPECT_EQ(r.status(), "complete");
  EXPECT_NEAR(r.steps().back().time, 7.6, 1e-9);
  EXPECT_NEAR(r.read_series("control").column("setpoint").back(), units::celsius_to_kelvin(300.0), 1e-9);
  // The state kept is the last completed step's as an uninterrupted run sees it (the step to
  // try, the Newton count): the resume takes the failed step again from the same dt, so it
  // equals a run made with the resume's settings from the start.
  ASSERT_EQ(test::run_command(heat_command(mesh, dir / "whole.h5", ""), &out), 0) << out;
  for (const char* object : {"/data", "/series", "/state"})
    EXPECT_EQ(test::h5diff(dir / "whole.h5", dir / "finished.h5", object, &out), 0) << object << ": " << out;
}
