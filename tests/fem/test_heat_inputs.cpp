// solidus-heat's refusals of bad input (exit 2, one line naming the option or file) and a resume
// from a run stopped off the snapshot schedule; also the material loader's refusals.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>

#include "core/error.hpp"
#include "fem/heating_stage.hpp"
#include "io/checkpoint.hpp"
#include "materials/material.hpp"
#include "test_support.hpp"

using namespace solidus;

namespace {

std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// A coarse Gleeble cylinder; and the command line of a short heat run on it (ramp to 300 degC
// in 5.6 s, hold 2 s; dt 0.2 s, a snapshot every second) with `extra` options.
void make_mesh(const std::filesystem::path& mesh) {
  std::string out;
  ASSERT_EQ(test::run_command(std::string(SOLIDUS_MESH_EXE) + " -q -o " + mesh.string() + " --element-size 0.0025", &out), 0)
      << out;
}
std::string heat(const std::filesystem::path& mesh, const std::filesystem::path& out, const std::string& extra,
                 const std::string& material = SOLIDUS_C45_FILE) {
  return std::string(SOLIDUS_HEAT_EXE) + " -q -i " + mesh.string() + " -o " + out.string() + " --material " + material +
         " --programme 'ramp 50 300; hold 2' --snapshot-interval 1 " + extra;
}
// The same mesh open loop at 1.5 V, a snapshot every second, with `extra` options.
std::string open_loop_heat(const std::filesystem::path& mesh, const std::filesystem::path& out, const std::string& extra) {
  return std::string(SOLIDUS_HEAT_EXE) + " -q -i " + mesh.string() + " -o " + out.string() + " --material " +
         SOLIDUS_C45_FILE + " --fixed-voltage 1.5 --snapshot-interval 1 " + extra;
}

// heating_settings' InputError message for options `o`, or "(no error)".
std::string settings_error(const fem::HeatStageOptions& o) {
  try {
    fem::heating_settings(o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(HeatTool, RefusesToOverwriteItsMaterialOrMesh) {
  test::TempDir dir;
  std::string out;
  const auto mesh = dir / "mesh.h5";
  make_mesh(mesh);
  const auto material = dir / "m.csv";
  std::filesystem::copy_file(SOLIDUS_C45_FILE, material);
  const std::string before = read_file(material), mesh_before = read_file(mesh);
  EXPECT_EQ(test::run_command(heat(mesh, material, "", material.string()), &out), 2) << out;
  EXPECT_NE(out.find("--output is the same file as --material"), std::string::npos) << out;
  EXPECT_EQ(test::run_command(heat(mesh, dir.path() / "." / "mesh.h5", ""), &out), 2) << out;
  EXPECT_NE(out.find("--output is the same file as --input"), std::string::npos) << out;
  EXPECT_EQ(read_file(material), before);
  EXPECT_EQ(read_file(mesh), mesh_before);
}

// Probe names become columns of /series/probes beside "time" and "control" (HDF5 datasets).
TEST(HeatStage, RefusesReservedRepeatedAndOddProbeNames) {
  fem::HeatStageOptions o;
  EXPECT_EQ(settings_error(o), "(no error)");
  o.probes = {"time:0,0,0.06"};
  EXPECT_NE(settings_error(o).find("--probe: probe name 'time' is taken"), std::string::npos) << settings_error(o);
  o.probes = {"control:0,0,0.06"};
  EXPECT_NE(settings_error(o).find("--probe: probe name 'control' is taken"), std::string::npos) << settings_error(o);
  o.probes = {"a:0,0,0.06", "b:0,0,0.05", "a:0,0,0.04"};
  EXPECT_NE(settings_error(o).find("--probe: probe name 'a' is given twice"), std::string::npos) << settings_error(o);
  o.probes = {"a/b:0,0,0.06"};
  EXPECT_NE(settings_error(o).find("--probe: probe name 'a/b' must be letters, digits"), std::string::npos)
      << settings_error(o);
  o.probes = {"centre-1.5_x:0,0,0.06"};
  EXPECT_EQ(settings_error(o), "(no error)");
}

TEST(HeatStage, RefusesRepeatedTagsTemperaturesBelowZeroAndContradictions) {
  fem::HeatStageOptions o;
  o.radiation_tags = "lateral, end_low lateral";
  EXPECT_NE(settings_error(o).find("--radiation-tags: tag 'lateral' is given twice"), std::string::npos) << settings_error(o);
  o = {};
  o.contact_tags = "grip_low grip_low";
  EXPECT_NE(settings_error(o).find("--contact-tags: tag 'grip_low' is given twice"), std::string::npos) << settings_error(o);
  o = {};
  o.initial_C = -300.0;
  EXPECT_NE(settings_error(o).find("--initial-C: -300 degC, expected a finite temperature >= -273.15 degC"),
            std::string::npos)
      << settings_error(o);
  o = {};
  o.ambient_C = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(settings_error(o).find("--ambient-C"), std::string::npos) << settings_error(o);
  o = {};
  o.emissivity = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(settings_error(o).find("--emissivity"), std::string::npos) << settings_error(o);
  o = {};
  o.fixed_voltage = 2.0;
  o.end_time = 1.0;
  EXPECT_EQ(settings_error(o), "(no error)");  // the default programme, as a stored configuration lists it
  o.programme = "ramp 10 500";
  EXPECT_NE(settings_error(o).find("--programme: not used with --fixed-voltage"), std::string::npos) << settings_error(o);
}

TEST(HeatTool, OptionsOutOfRangeAndMessagesNameTheOptionAndMesh) {
  test::TempDir dir;
  std::string out;
  const auto mesh = dir / "mesh.h5";
  make_mesh(mesh);
  const auto bad = dir / "bad.h5";
  for (const char* option : {"--dt inf", "--emissivity nan", "--initial-C nan", "--initial-C inf", "--initial-C -300",
                             "--ambient-C -500", "--grip-C -274", "--convection-ambient-C inf"}) {
    EXPECT_EQ(test::run_command(heat(mesh, bad, option), &out), 2) << option << ": " << out;
    const std::string name = std::string(option).substr(0, std::string(option).find(' '));
    EXPECT_NE(out.find(name), std::string::npos) << option << ": " << out;
  }
  EXPECT_EQ(test::run_command(heat(mesh, bad, "--radiation-tags nowhere"), &out), 2) << out;
  EXPECT_NE(out.find("--radiation-tags: boundary tag 'nowhere' is not in " + mesh.string()), std::string::npos) << out;
  EXPECT_EQ(test::run_command(heat(mesh, bad, "--probe far:1,1,1"), &out), 2) << out;
  EXPECT_NE(out.find("--probe: probe 'far' lies"), std::string::npos) << out;
  EXPECT_EQ(test::run_command(heat(mesh, bad, "--control-point 1,1,1"), &out), 2) << out;
  EXPECT_NE(out.find("--control-point: probe 'control' lies"), std::string::npos) << out;
  EXPECT_EQ(test::run_command(heat(mesh, bad, "--electrode-low grip_high"), &out), 2) << out;
  EXPECT_NE(out.find("--electrode-high 'grip_high' and --electrode-low 'grip_high' touch in " + mesh.string()),
            std::string::npos)
      << out;
  EXPECT_FALSE(std::filesystem::exists(bad));
}

// The mesh input must be a finished mesh stage, as every stage's input.
TEST(HeatTool, RefusesAMeshCheckpointThatIsNotComplete) {
  test::TempDir dir;
  std::string out;
  const auto mesh = dir / "mesh.h5";
  make_mesh(mesh);
  const auto stopped = dir / "stopped.h5";
  {
    const io::CheckpointReader r(mesh, {io::Stage::mesh});
    io::Header header;
    header.stage = io::Stage::mesh;
    header.tool = "solidus-mesh";
    io::CheckpointWriter w(stopped, header);
    w.write_mesh(r.read_mesh());
    w.set_status("stopped: a test");
    w.commit();
  }
  EXPECT_EQ(test::run_command(heat(stopped, dir / "bad.h5", ""), &out), 2) << out;
  EXPECT_NE(out.find(stopped.string() + ": status 'stopped: a test'"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.h5"));
}

// Open loop: no controller, so no control error (it would print as nan).
TEST(HeatTool, FixedVoltageReportsNoControlError) {
  test::TempDir dir;
  std::string out;
  const auto mesh = dir / "mesh.h5";
  make_mesh(mesh);
  ASSERT_EQ(test::run_command(std::string(SOLIDUS_HEAT_EXE) + " -i " + mesh.string() + " -o " + (dir / "fv.h5").string() +
                                  " --material " + SOLIDUS_C45_FILE + " --fixed-voltage 1 --end-time 0.6",
                              &out),
            0)
      << out;
  EXPECT_NE(out.find("done:"), std::string::npos) << out;
  EXPECT_EQ(out.find("nan"), std::string::npos) << out;
  EXPECT_EQ(out.find("control error"), std::string::npos) << out;
}

// A run stopped by --max-steps off the snapshot schedule (step 13, t = 2.6 s, snapshots every
// 1 s) keeps a snapshot there; resumed, the output equals the uninterrupted run, which has no
// snapshot at step 13: the resume removes it once it has gone past it. A resume to an earlier
// step is refused.
TEST(HeatTool, ResumeFromAnOffScheduleStopEqualsUninterruptedRun) {
  test::TempDir dir;
  std::string out;
  const auto mesh = dir / "mesh.h5";
  make_mesh(mesh);
  ASSERT_EQ(test::run_command(heat(mesh, dir / "whole.h5", ""), &out), 0) << out;
  ASSERT_EQ(test::run_command(heat(mesh, dir / "part.h5", "--max-steps 13"), &out), 0) << out;
  {
    io::CheckpointReader part(dir / "part.h5", {io::Stage::heat});
    ASSERT_EQ(part.steps().back().step, 13);  // the stop's snapshot, off the 1 s schedule
  }
  // Resumed to the same step: nothing to continue, the snapshot stays.
  ASSERT_EQ(test::run_command(heat(mesh, dir / "same.h5", "--max-steps 13 --resume " + (dir / "part.h5").string()), &out), 0)
      << out;
  EXPECT_EQ(io::CheckpointReader(dir / "same.h5", {io::Stage::heat}).steps().back().step, 13);
  // To an earlier step it would go back: refused, one line, no output.
  EXPECT_EQ(test::run_command(heat(mesh, dir / "back.h5", "--max-steps 12 --resume " + (dir / "part.h5").string()), &out), 2)
      << out;
  EXPECT_NE(out.find("--max-steps 12: " + (dir / "part.h5").string() + " is already at step 13; a resumed run can only go further"),
            std::string::npos)
      << out;
  EXPECT_FALSE(std::filesystem::exists(dir / "back.h5"));
  // Resumed in two legs, the second from another off-schedule stop.
  ASSERT_EQ(test::run_command(heat(mesh, dir / "leg.h5", "--max-steps 22 --resume " + (dir / "part.h5").string()), &out), 0)
      << out;
  ASSERT_EQ(test::run_command(heat(mesh, dir / "resumed.h5", "--resume " + (dir / "leg.h5").string()), &out), 0) << out;
  for (const char* object : {"/data", "/series", "/state"})
    EXPECT_EQ(test::h5diff(dir / "whole.h5", dir / "resumed.h5", object, &out), 0) << object << ": " << out;
  io::CheckpointReader resumed(dir / "resumed.h5", {io::Stage::heat});
  for (const auto& s : resumed.steps()) {
    EXPECT_NE(s.step, 13);
    EXPECT_NE(s.step, 22);
  }
}

// A run that stops in its first step (one Newton iteration cannot converge) keeps the state of
// step 0; resumed with workable settings it equals the uninterrupted run, with one series row
// per step and the first. (h5diff exits 0 on datasets of other lengths, "not comparable": the
// row counts are checked on their own.)
TEST(HeatTool, ResumeFromAStopInTheFirstStepEqualsUninterruptedRun) {
  test::TempDir dir;
  std::string out;
  const auto mesh = dir / "mesh.h5";
  make_mesh(mesh);
  auto open_loop = [&](const std::filesystem::path& output, const std::string& extra) {
    return open_loop_heat(mesh, output, "--end-time 2 " + extra);
  };
  ASSERT_EQ(test::run_command(open_loop(dir / "whole.h5", ""), &out), 0) << out;
  EXPECT_EQ(test::run_command(open_loop(dir / "stopped.h5", "--newton-max-iterations 1 --dt-min 0.2"), &out), 1) << out;
  EXPECT_NE(out.find("keeps the snapshots up to step 0 and the state of step 0"), std::string::npos) << out;
  ASSERT_EQ(test::run_command(open_loop(dir / "resumed.h5", "--resume " + (dir / "stopped.h5").string()), &out), 0) << out;
  for (const char* object : {"/data", "/series", "/state"})
    EXPECT_EQ(test::h5diff(dir / "whole.h5", dir / "resumed.h5", object, &out), 0) << object << ": " << out;
  io::CheckpointReader whole(dir / "whole.h5", {io::Stage::heat}), resumed(dir / "resumed.h5", {io::Stage::heat});
  const auto steps = whole.read_state("heat").integers.at("step").front();
  for (const char* series : {"probes", "energy", "control"}) {
    EXPECT_EQ(whole.read_series(series).rows(), std::size_t(steps) + 1) << series;
    EXPECT_EQ(resumed.read_series(series).rows(), std::size_t(steps) + 1) << series;
  }
}

// Open loop (--fixed-voltage) to an --end-time off the --dt grid: the last steps are shortened
// to land there (0.9 -> 1.0 s with dt 0.3 s; 0.6 -> 0.775 -> 0.95 s, split to avoid a sliver).
// Resumed to a later end, the run goes on from before those steps, as the uninterrupted run,
// which takes full steps there; an earlier end is refused.
TEST(HeatTool, LaterEndTimeEqualsUninterruptedRun) {
  test::TempDir dir;
  std::string out;
  const auto mesh = dir / "mesh.h5";
  make_mesh(mesh);
  auto open_loop = [&](const std::filesystem::path& output, const std::string& extra) {
    return open_loop_heat(mesh, output, "--dt 0.3 " + extra);
  };
  const std::string whole = (dir / "whole.h5").string();
  ASSERT_EQ(test::run_command(open_loop(whole, "--end-time 3"), &out), 0) << out;
  // 1.0 s, then 2.0 s, then 3.0 s.
  ASSERT_EQ(test::run_command(open_loop(dir / "a.h5", "--end-time 1"), &out), 0) << out;
  EXPECT_NEAR(io::CheckpointReader(dir / "a.h5", {io::Stage::heat}).steps().back().time, 1.0, 1e-12);
  ASSERT_EQ(test::run_command(open_loop(dir / "b.h5", "--end-time 2 --resume " + (dir / "a.h5").string()), &out), 0) << out;
  ASSERT_EQ(test::run_command(open_loop(dir / "c.h5", "--end-time 3 --resume " + (dir / "b.h5").string()), &out), 0) << out;
  for (const char* object : {"/data", "/series", "/state"})
    EXPECT_EQ(test::h5diff(whole, dir / "c.h5", object, &out), 0) << object << ": " << out;
  // Stopped by --max-steps after the split step to 0.775 s of a run to 0.95 s, then to 3 s.
  ASSERT_EQ(test::run_command(open_loop(dir / "d.h5", "--end-time 0.95 --max-steps 3"), &out), 0) << out;
  EXPECT_NEAR(io::CheckpointReader(dir / "d.h5", {io::Stage::heat}).steps().back().time, 0.775, 1e-12);
  ASSERT_EQ(test::run_command(open_loop(dir / "e.h5", "--end-time 3 --resume " + (dir / "d.h5").string()), &out), 0) << out;
  for (const char* object : {"/data", "/series", "/state"})
    EXPECT_EQ(test::h5diff(whole, dir / "e.h5", object, &out), 0) << object << ": " << out;
  EXPECT_EQ(test::run_command(open_loop(dir / "f.h5", "--end-time 0.5 --resume " + (dir / "a.h5").string()), &out), 2)
      << out;
  EXPECT_NE(out.find("--end-time 0.5 s: " + (dir / "a.h5").string() + " was run to 1 s; a resumed run can only go further"),
            std::string::npos)
      << out;
  EXPECT_FALSE(std::filesystem::exists(dir / "f.h5"));
}

// ---- the material loader

namespace {
std::string material_error(const std::string& text) {
  test::TempDir dir;
  const auto file = dir / "bad.csv";
  std::ofstream(file, std::ios::binary) << text;
  try {
    materials::load_material(file);
  } catch (const InputError& e) {
    const std::string m = e.what();
    const auto at = m.find("bad.csv");
    return at == std::string::npos ? m : m.substr(at);
  }
  return "(no error)";
}
const std::string scalars = "solidus [degC] = 1400\nliquidus [degC] = 1500\nlatent_heat [J/kg] = 250000\n";
const std::string head = "T [degC], k [W/(m*K)], cp [J/(kg*K)], rho [kg/m^3]\n";
}  // namespace

TEST(Material, RefusesRepeatedNamesNonFiniteValuesAndTemperaturesBelowZero) {
  EXPECT_EQ(material_error(scalars + head + "20, 50, 480, 7850\n1000, 30, 650, 7600\n"), "(no error)");
  EXPECT_EQ(material_error(scalars + head + "20, 50, nan, 7850\n1000, 30, 650, 7600\n"), "(no error)");  // nan: not known
  EXPECT_EQ(material_error(scalars + "T [degC], k [W/(m*K)], cp [J/(kg*K)], k [W/(m*K)], rho [kg/m^3]\n20, 50, 480, 60, 7850\n"),
            "bad.csv:4: column 'k' is given twice");
  EXPECT_EQ(material_error(scalars + "solidus [degC] = 1300\n" + head + "20, 50, 480, 7850\n"),
            "bad.csv:4: 'solidus' is given twice (first on line 1)");
  EXPECT_EQ(material_error(scalars + head + "20, inf, 480, 7850\n"),
            "bad.csv:5: column 'k': 'inf', expected a finite number (or nan: not known)");
  EXPECT_EQ(material_error("solidus [degC] = 1400\nliquidus [degC] = nan\nlatent_heat [J/kg] = 250000\n" + head + "20, 50, 480, 7850\n"),
            "bad.csv:2: 'liquidus' = 'nan', expected a finite number");
  EXPECT_EQ(material_error("solidus [degC] = 1400\nliquidus [degC] = 1500\nlatent_heat [J/kg] = nan\n" + head + "20, 50, 480, 7850\n"),
            "bad.csv:3: 'latent_heat' = 'nan', expected a finite number");
  EXPECT_EQ(material_error(scalars + head + "-300, 50, 480, 7850\n20, 50, 480, 7850\n"),
            "bad.csv:5: temperature -300 [degC] is below absolute zero");
  EXPECT_EQ(material_error(scalars + "T [K], k [W/(m*K)], cp [J/(kg*K)], rho [kg/m^3]\n-1, 50, 480, 7850\n"),
            "bad.csv:5: temperature -1 [K] is below absolute zero");
  // A binary file: one short line, no raw bytes.
  const std::string binary("\x89HDF\r\n\x1a\n\0\0\0\xff\xfe garbage", 21);
  const std::string msg = material_error(binary);
  EXPECT_EQ(msg.find('\x89'), std::string::npos) << msg;
  EXPECT_NE(msg.find("not a text file"), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

// Numbers are decimal: the hexadecimal floats and other forms strtod takes are refused, with
// the text as written (0x584 is not silently 1412); nan (any case) and a sign, a leading or
// trailing point and an exponent are decimal notation.
TEST(Material, AcceptsOnlyDecimalNumbers) {
  EXPECT_EQ(material_error("solidus [degC] = 0x584\nliquidus [degC] = 1500\nlatent_heat [J/kg] = 250000\n" + head +
                           "20, 50, 480, 7850\n"),
            "bad.csv:1: 'solidus' = '0x584', expected a decimal number");
  EXPECT_EQ(material_error("solidus [degC] = 1400\nliquidus [degC] = 0x1.77p10\nlatent_heat [J/kg] = 250000\n" + head +
                           "20, 50, 480, 7850\n"),
            "bad.csv:2: 'liquidus' = '0x1.77p10', expected a decimal number");
  EXPECT_EQ(material_error(scalars + head + "20, 0x32, 480, 7850\n"), "bad.csv:5: '0x32' is not a decimal number");
  EXPECT_EQ(material_error(scalars + head + "20, 50, nan(1), 7850\n"), "bad.csv:5: 'nan(1)' is not a decimal number");
  EXPECT_EQ(material_error(scalars + head + "20, 50, 480, 7850e\n"), "bad.csv:5: '7850e' is not a decimal number");
  EXPECT_EQ(material_error(scalars + head + "20, 50, ., 7850\n"), "bad.csv:5: '.' is not a decimal number");
  EXPECT_EQ(material_error(scalars + head + "+20, 5.0e1, NaN, 7850.\n1.0E3, .3e2, 650, 7.6e+3\n"), "(no error)");
  EXPECT_EQ(material_error(scalars + head + "20, 50, 480, 7850\n1000, 30, 650, 1e999\n"),
            "bad.csv:6: '1e999' is not a decimal number");
}

// A UTF-8 byte-order mark at the start (as spreadsheets write) is skipped, not read as a column.
TEST(Material, SkipsALeadingByteOrderMark) {
  const std::string bom = "\xEF\xBB\xBF";
  EXPECT_EQ(material_error(bom + "# a comment\n" + scalars + head + "20, 50, 480, 7850\n"), "(no error)");
  EXPECT_EQ(material_error(bom + scalars + head + "20, 50, 480, 7850\n"), "(no error)");
  EXPECT_EQ(material_error(bom + head + "20, 50, 480, 7850\n" + scalars), "(no error)");
  test::TempDir dir;
  const auto file = dir / "bom.csv";
  std::ofstream(file, std::ios::binary) << bom << "name = x\n" << scalars << head << "20, 50, 480, 7850\n";
  EXPECT_EQ(materials::load_material(file).name, "x");
}

// --resume continues the run: a programme that does not begin with the run's own, or an
// option the first run did not have (empty then, so absent from its stored configuration),
// is refused; more segments after the run's programme are not.
TEST(HeatTool, ResumeOnlyAddsToTheProgramme) {
  test::TempDir dir;
  std::string out;
  const auto mesh = dir / "mesh.h5";
  make_mesh(mesh);
  ASSERT_EQ(test::run_command(heat(mesh, dir / "part.h5", "--max-steps 10"), &out), 0) << out;
  const std::string resume = " --resume " + (dir / "part.h5").string();
  auto with_programme = [&](const std::string& programme, const std::string& extra) {
    return std::string(SOLIDUS_HEAT_EXE) + " -q -i " + mesh.string() + " -o " + (dir / "x.h5").string() +
           " --material " + SOLIDUS_C45_FILE + " --programme '" + programme + "' --snapshot-interval 1 " + extra;
  };
  EXPECT_EQ(test::run_command(with_programme("ramp 50 400; hold 2", resume), &out), 2) << out;
  EXPECT_NE(out.find("does not continue the programme"), std::string::npos) << out;
  EXPECT_EQ(test::run_command(heat(mesh, dir / "x.h5", "--convection-tags lateral" + resume), &out), 2) << out;
  EXPECT_NE(out.find("the run was made with convection-tags=(none)"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir / "x.h5"));
  EXPECT_EQ(test::run_command(with_programme("ramp 50 300; hold 2; hold 1", "--max-steps 12" + resume), &out), 0) << out;
  // The run goes on on --input's mesh and keeps the resumed file's: another mesh under the
  // same name is refused.
  std::string mesh_out;
  ASSERT_EQ(test::run_command(std::string(SOLIDUS_MESH_EXE) + " -q -o " + mesh.string() +
                                  " --element-size 0.0025 --length 0.12 --grip-high-start 0.08",
                              &mesh_out),
            0)
      << mesh_out;
  EXPECT_EQ(test::run_command(heat(mesh, dir / "y.h5", resume), &out), 2) << out;
  EXPECT_NE(out.find("its mesh is not the mesh of --input " + mesh.string()), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir / "y.h5"));
}
