// The checkpoint format: round trips, reproducibility, atomic writes, validating readers.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/error.hpp"
#include "core/sha256.hpp"
#include "io/checkpoint.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace solidus;
using solidus::test::TempDir;

namespace {

mesh::TetMesh two_tets() {
  mesh::TetMesh m;
  m.nodes = {{0, 0, 0}, {1e-3, 0, 0}, {0, 1e-3, 0}, {0, 0, 1e-3}, {1e-3, 1e-3, 1e-3 / 3.0}};
  m.tets = {{0, 1, 2, 3}, {1, 2, 3, 4}};
  m.tet_regions = {0, 1};
  m.region_names = {"core", "rim"};
  m.faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}};
  m.face_tags = {0, 1, 1};
  m.tag_names = {"end_low", "lateral"};
  m.node_sets["probe"] = {4};
  return m;
}

particles::ParticleSet some_particles(std::size_t n) {
  particles::ParticleSet p;
  for (std::size_t i = 0; i < n; ++i)
    p.push_back(0.1 * std::sin(double(i)), 1.0 / 3.0 + i, std::exp(-double(i)), 1e-6 * (i + 1), 7000.0 + i,
                1.3e-3, i % 3 == 0 ? particles::Kind::boundary : particles::Kind::fluid);
  p.node_id[1] = 4;
  p.kind[1] = static_cast<std::int8_t>(particles::Kind::fe_coupled);
  for (std::size_t i = 0; i < n; ++i) {
    p.vx[i] = 1e-17 * i;
    p.temperature[i] = 1700.0 + std::sqrt(2.0) * i;
    p.enthalpy[i] = 1.1e6 + M_PI * i;
    p.id[i] = 1000 + 7 * i;
  }
  p.extra["pressure"] = {"Pa", std::vector<double>(n, 0.0)};
  for (std::size_t i = 0; i < n; ++i) p.extra["pressure"].values[i] = -3.5 * i + 1e-300;
  return p;
}

io::Header header(io::Stage stage, std::vector<fs::path> inputs = {}) {
  return {stage, "solidus-test", "[section]\nkey = 1\n", std::move(inputs)};
}

void write_full(const fs::path& target) {
  io::CheckpointWriter w(target, header(io::Stage::sph));
  w.write_mesh(two_tets());
  io::Snapshot s;
  s.step = 12;
  s.time = 0.125;
  s.dt = 1e-5;
  s.nodal["temperature"] = {"K", {300, 400, 500, 600, 700.25}, 1};
  s.nodal["gradient"] = {"K/m", std::vector<double>(15, 2.5), 3};
  s.element["joule_power_density"] = {"W/m^3", {1e9, 2e9}, 1};
  s.particles["steel"] = some_particles(7);
  w.write_snapshot(s);
  io::Series series;
  series.add_column("time", "s");
  series.add_column("T_centre", "K");
  series.add_row({0.0, 293.15});
  series.add_row({0.5, std::numeric_limits<double>::quiet_NaN()});  // NaN = not measured
  w.write_series("probes", series);
  io::SolverState st;
  st.reals["rho_prev"] = {7000.000000000001, 1e-300, -0.0};
  st.integers["step"] = {12};
  st.text["integrator"] = "verlet";
  w.write_state("sph", st);
  w.commit();
}

}  // namespace

TEST(Checkpoint, EveryGroupRoundTripsBitExactly) {
  TempDir dir;
  const auto file = dir / "full.h5";
  write_full(file);
  io::CheckpointReader r(file, {io::Stage::sph});
  EXPECT_EQ(r.stage(), io::Stage::sph);
  EXPECT_EQ(r.tool(), "solidus-test");
  EXPECT_EQ(r.config(), "[section]\nkey = 1\n");
  EXPECT_EQ(r.status(), "complete");

  const auto m = r.read_mesh();
  const auto ref = two_tets();
  ASSERT_EQ(m.nodes.size(), ref.nodes.size());
  for (std::size_t i = 0; i < m.nodes.size(); ++i) EXPECT_TRUE(m.nodes[i] == ref.nodes[i]);  // exact
  EXPECT_EQ(m.tets, ref.tets);
  EXPECT_EQ(m.tet_regions, ref.tet_regions);
  EXPECT_EQ(m.region_names, ref.region_names);
  EXPECT_EQ(m.faces, ref.faces);
  EXPECT_EQ(m.face_tags, ref.face_tags);
  EXPECT_EQ(m.tag_names, ref.tag_names);
  EXPECT_EQ(m.node_sets, ref.node_sets);

  const auto steps = r.steps();
  ASSERT_EQ(steps.size(), 1u);
  EXPECT_EQ(steps[0].step, 12);
  EXPECT_EQ(steps[0].time, 0.125);
  EXPECT_EQ(steps[0].dt, 1e-5);
  const auto snap = r.read_snapshot(-1);
  EXPECT_EQ(snap.nodal.at("temperature").values, (std::vector<double>{300, 400, 500, 600, 700.25}));
  EXPECT_EQ(snap.nodal.at("temperature").unit, "K");
  EXPECT_EQ(snap.nodal.at("gradient").components, 3);
  EXPECT_EQ(snap.element.at("joule_power_density").values, (std::vector<double>{1e9, 2e9}));

  const auto p = snap.particles.at("steel");
  const auto q = some_particles(7);
  EXPECT_EQ(p.x, q.x); EXPECT_EQ(p.y, q.y); EXPECT_EQ(p.z, q.z);
  EXPECT_EQ(p.vx, q.vx); EXPECT_EQ(p.vy, q.vy); EXPECT_EQ(p.vz, q.vz);
  EXPECT_EQ(p.mass, q.mass); EXPECT_EQ(p.density, q.density);
  EXPECT_EQ(p.enthalpy, q.enthalpy); EXPECT_EQ(p.temperature, q.temperature);
  EXPECT_EQ(p.smoothing_length, q.smoothing_length);
  EXPECT_EQ(p.kind, q.kind); EXPECT_EQ(p.node_id, q.node_id); EXPECT_EQ(p.id, q.id);
  EXPECT_EQ(p.extra.at("pressure").values, q.extra.at("pressure").values);
  EXPECT_EQ(p.extra.at("pressure").unit, "Pa");

  const auto s = r.read_series("probes");
  EXPECT_EQ(s.names, (std::vector<std::string>{"time", "T_centre"}));
  EXPECT_EQ(s.units, (std::vector<std::string>{"s", "K"}));
  EXPECT_EQ(s.column("T_centre")[0], 293.15);
  EXPECT_TRUE(std::isnan(s.column("T_centre")[1]));

  const auto st = r.read_state("sph");
  ASSERT_EQ(st.reals.at("rho_prev").size(), 3u);
  EXPECT_EQ(st.reals.at("rho_prev")[0], 7000.000000000001);
  EXPECT_EQ(st.reals.at("rho_prev")[1], 1e-300);
  EXPECT_TRUE(std::signbit(st.reals.at("rho_prev")[2]));
  EXPECT_EQ(st.integers.at("step"), std::vector<std::int64_t>{12});
  EXPECT_EQ(st.text.at("integrator"), "verlet");

  // The XDMF beside it references the datasets that exist.
  std::ifstream xmf(file.string() + ".xmf");
  ASSERT_TRUE(xmf.good());
  const std::string text((std::istreambuf_iterator<char>(xmf)), {});
  EXPECT_NE(text.find("full.h5:/mesh/tetrahedra"), std::string::npos);
  EXPECT_NE(text.find("full.h5:/data/12/particles/steel/position/x"), std::string::npos);
  EXPECT_NE(text.find("full.h5:/data/12/mesh/nodal/temperature"), std::string::npos);
  EXPECT_NE(text.find("Polyvertex"), std::string::npos);
  EXPECT_NE(text.find("<Time Value=\"0.125\"/>"), std::string::npos);
}

TEST(Checkpoint, ProvenanceChainsBackThroughInputs) {
  TempDir dir;
  const auto a = dir / "a.h5", b = dir / "b.h5", c = dir / "c.h5";
  {
    io::CheckpointWriter w(a, header(io::Stage::mesh));
    w.write_mesh(two_tets());
    w.commit();
  }
  {
    io::CheckpointWriter w(b, header(io::Stage::heat, {a}));
    w.commit();
  }
  {
    io::CheckpointWriter w(c, header(io::Stage::seed, {b}));
    w.commit();
  }
  const auto chain = io::CheckpointReader(c).provenance();
  ASSERT_EQ(chain.size(), 2u);
  EXPECT_EQ(chain[0].stage, "mesh");
  EXPECT_EQ(chain[0].path, a.string());
  EXPECT_EQ(chain[1].stage, "heat");
  EXPECT_EQ(chain[1].sha256, sha256_of_file(b));
  EXPECT_EQ(chain[0].sha256.size(), 64u);
}

TEST(Checkpoint, TwoEqualWritesAreH5diffEqual) {
  TempDir dir;
  write_full(dir / "one.h5");
  write_full(dir / "two.h5");
  std::string out;
  EXPECT_EQ(test::run_command("h5diff " + (dir / "one.h5").string() + " " + (dir / "two.h5").string(), &out), 0)
      << out;
  // With object timestamps off the files are byte-identical too.
  EXPECT_EQ(sha256_of_file(dir / "one.h5"), sha256_of_file(dir / "two.h5"));
}

TEST(Checkpoint, InterruptedWriteLeavesNoFile) {
  TempDir dir;
  const auto target = dir / "out.h5";
  try {
    io::CheckpointWriter w(target, header(io::Stage::mesh));
    w.write_mesh(two_tets());
    throw std::runtime_error("simulated crash half-way");
  } catch (const std::runtime_error&) {
  }
  EXPECT_FALSE(fs::exists(target));
  EXPECT_FALSE(fs::exists(target.string() + ".xmf"));
  EXPECT_TRUE(fs::is_empty(dir.path())) << "the temporary file was left behind";

  // An existing good file survives a failed rewrite untouched.
  write_full(target);
  const auto before = sha256_of_file(target);
  try {
    io::CheckpointWriter w(target, header(io::Stage::mesh));
    w.write_mesh(two_tets());
    throw std::runtime_error("simulated crash");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(sha256_of_file(target), before);
}

TEST(Checkpoint, WriterRefusesNonFiniteValues) {
  TempDir dir;
  io::CheckpointWriter w(dir / "nan.h5", header(io::Stage::sph));
  io::Snapshot s;
  s.particles["steel"] = some_particles(3);
  s.particles["steel"].density[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(w.write_snapshot(s), RunError);
}

TEST(Checkpoint, AppendContinuesAnExistingFile) {
  TempDir dir;
  const auto file = dir / "run.h5";
  {
    io::CheckpointWriter w(file, header(io::Stage::sph));
    io::Snapshot s;
    s.step = 0;
    s.particles["steel"] = some_particles(4);
    w.write_snapshot(s);
    w.commit();
  }
  {
    auto w = io::CheckpointWriter::append(file, file, header(io::Stage::sph));
    io::Snapshot s;
    s.step = 100;
    s.time = 1.0;
    s.particles["steel"] = some_particles(4);
    w->write_snapshot(s);
    w->commit();
  }
  const auto steps = io::CheckpointReader(file).steps();
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_EQ(steps[1].step, 100);
  EXPECT_THROW(io::CheckpointWriter::append(file, file, header(io::Stage::heat)), InputError);
}

// flush() keeps <target>.partial a complete checkpoint as of the last flush: writes after it
// do not reach it until the next flush; a writer destroyed uncommitted (a failure; a SIGKILL
// leaves the same files) leaves it with no temporary file; append() continues it into the
// target, and the commit removes it.
TEST(Checkpoint, FlushKeepsAPartialFileThatAppendContinues) {
  TempDir dir;
  const auto target = dir / "run.h5";
  const auto partial = io::CheckpointWriter::partial_path(target);
  EXPECT_EQ(partial, dir / "run.h5.partial");
  auto snapshot = [](std::int64_t step) {
    io::Snapshot s;
    s.step = step;
    s.time = 0.5 * double(step);
    s.particles["steel"] = some_particles(4);
    return s;
  };
  auto steps_in = [](const fs::path& f) {
    std::vector<std::int64_t> out;
    for (const auto& s : io::CheckpointReader(f).steps()) out.push_back(s.step);
    return out;
  };
  {
    io::CheckpointWriter w(target, header(io::Stage::sph));
    w.write_snapshot(snapshot(0));
    EXPECT_FALSE(fs::exists(partial)) << "a .partial before the first flush";
    w.flush();
    EXPECT_EQ(steps_in(partial), std::vector<std::int64_t>{0});
    w.write_snapshot(snapshot(1));
    {
      // A reader of the .partial in another process (solidus-info during the run) holds
      // libhdf5's shared flock on it: the flush, which swaps it and reopens it for writing,
      // must not fail for that.
      const int reader = ::open(partial.c_str(), O_RDONLY);
      ASSERT_GE(reader, 0);
      ASSERT_EQ(::flock(reader, LOCK_SH), 0);
      EXPECT_NO_THROW(w.flush());
      ::close(reader);
    }
    w.write_snapshot(snapshot(2));
    w.remove("/data/0");
    EXPECT_EQ(steps_in(partial), (std::vector<std::int64_t>{0, 1})) << "a write after the flush reached the .partial";
    EXPECT_EQ(io::CheckpointReader(partial).status(), "incomplete");
  }
  EXPECT_FALSE(fs::exists(target));
  EXPECT_FALSE(fs::exists(io::CheckpointWriter::temporary_path(target)));
  ASSERT_EQ(steps_in(partial), (std::vector<std::int64_t>{0, 1}));
  {
    auto w = io::CheckpointWriter::append(partial, target, header(io::Stage::sph));
    w->write_snapshot(snapshot(2));
    w->flush();
    EXPECT_EQ(steps_in(partial), (std::vector<std::int64_t>{0, 1, 2}));
    w->write_snapshot(snapshot(3));
    w->commit();
  }
  EXPECT_FALSE(fs::exists(partial));
  EXPECT_EQ(steps_in(target), (std::vector<std::int64_t>{0, 1, 2, 3}));
  EXPECT_EQ(io::CheckpointReader(target).status(), "complete");
}

// A stage's input must be a finished run: a stopped or temporary checkpoint is refused (a
// resume still reads it).
TEST(CheckpointReader, RequireCompleteRefusesAStoppedRun) {
  TempDir dir;
  const auto file = dir / "stopped.h5";
  {
    io::CheckpointWriter w(file, header(io::Stage::sph));
    io::Snapshot s;
    s.particles["steel"] = some_particles(4);
    w.write_snapshot(s);
    w.set_status("stopped: density runaway at step 12");
    w.commit();
  }
  io::CheckpointReader r(file);
  EXPECT_EQ(r.steps().size(), 1u);
  try {
    r.require_complete();
    ADD_FAILURE() << "a stopped checkpoint passed require_complete()";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(file.string() + ": status 'stopped: density runaway at step 12', expected a complete sph"),
              std::string::npos) << msg;
  }
  const auto done = dir / "done.h5";
  write_full(done);
  EXPECT_NO_THROW(io::CheckpointReader(done).require_complete());
}

// ---- validating readers: each failure names the file, the dataset and what was expected.

namespace {
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// Writes a full checkpoint then edits it with the raw h5 layer.
fs::path tampered(const TempDir& dir, const std::function<void(h5::File&)>& edit) {
  const auto file = dir / "tampered.h5";
  write_full(file);
  auto f = h5::File::open_rw(file);
  edit(f);
  f.close();
  return file;
}
}  // namespace

TEST(CheckpointReader, RejectsAFileThatIsNotHDF5) {
  TempDir dir;
  const auto file = dir / "notes.h5";
  std::ofstream(file) << "not hdf5\n";
  const auto msg = error_of([&] { io::CheckpointReader r(file); });
  EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
  EXPECT_NE(msg.find("not an HDF5 file"), std::string::npos) << msg;
  EXPECT_NE(error_of([&] { io::CheckpointReader r(dir / "missing.h5"); }).find("no such file"), std::string::npos);
}

TEST(CheckpointReader, RejectsWrongSchemaVersionAndStage) {
  TempDir dir;
  auto file = tampered(dir, [](h5::File& f) { f.set_attr("/", "schema", std::string("other-format")); });
  EXPECT_NE(error_of([&] { io::CheckpointReader r(file); }).find("schema is 'other-format', expected 'solidus-checkpoint'"),
            std::string::npos);
  file = tampered(dir, [](h5::File& f) { f.set_attr("/", "schema_version", std::int64_t{99}); });
  EXPECT_NE(error_of([&] { io::CheckpointReader r(file); }).find("schema version 99, this build reads version 1"),
            std::string::npos);
  file = dir / "ok.h5";
  write_full(file);
  const auto msg = error_of([&] { io::CheckpointReader r(file, {io::Stage::heat}); });
  EXPECT_NE(msg.find("is a 'sph' checkpoint, expected heat"), std::string::npos) << msg;
}

TEST(CheckpointReader, RejectsMissingDatasetWrongShapeAndNaN) {
  TempDir dir;
  auto file = tampered(dir, [](h5::File& f) { f.remove("/mesh/tetrahedra"); });
  auto msg = error_of([&] { io::CheckpointReader(file).read_mesh(); });
  EXPECT_NE(msg.find("/mesh/tetrahedra: missing dataset"), std::string::npos) << msg;
  EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;

  file = tampered(dir, [](h5::File& f) { f.write("/mesh/nodes", std::vector<double>(10, 0.0), {5, 2}, "m"); });
  msg = error_of([&] { io::CheckpointReader(file).read_mesh(); });
  EXPECT_NE(msg.find("/mesh/nodes: expected shape (any, 3), found (5, 2)"), std::string::npos) << msg;

  file = tampered(dir, [](h5::File& f) {
    std::vector<double> d(7, 1.0);
    d[3] = std::numeric_limits<double>::infinity();
    f.write("/data/12/particles/steel/density", d, {7}, "kg/m^3");
  });
  msg = error_of([&] { io::CheckpointReader(file).read_particles(12, "steel"); });
  EXPECT_NE(msg.find("/data/12/particles/steel/density: value 3 is Inf, expected finite values"), std::string::npos)
      << msg;

  file = tampered(dir, [](h5::File& f) {
    f.write("/data/12/particles/steel/mass", std::vector<double>(6, 1.0), {6}, "kg");
  });
  msg = error_of([&] { io::CheckpointReader(file).read_particles(12, "steel"); });
  EXPECT_NE(msg.find("/data/12/particles/steel/mass: expected shape (7,), found (6,)"), std::string::npos) << msg;

  file = tampered(dir, [](h5::File& f) {
    f.write("/data/12/mesh/nodal/temperature", std::vector<double>(4, 1.0), {4}, "K");
  });
  msg = error_of([&] { io::CheckpointReader(file).read_nodal(-1, "temperature"); });
  EXPECT_NE(msg.find("expected shape (5,), found (4,)"), std::string::npos) << msg;

  file = tampered(dir, [](h5::File& f) { f.write("/mesh/tetrahedra", std::vector<std::int32_t>{0, 1, 2, 3, 1, 2, 3, 9}, {2, 4}); });
  msg = error_of([&] { io::CheckpointReader(file).read_mesh(); });
  EXPECT_NE(msg.find("refers to node 9, expected 0..4"), std::string::npos) << msg;
}

// Values no stage writes, in a file read as input: one line naming the file and dataset.
TEST(CheckpointReader, RejectsImpossibleParticleValuesSnapshotsAndTemperatures) {
  TempDir dir;
  auto particles_error = [&](const std::function<void(h5::File&)>& edit) {
    const auto file = tampered(dir, edit);
    return error_of([&] { io::CheckpointReader(file).read_particles(12, "steel"); });
  };
  const std::string species = "/data/12/particles/steel: ";
  std::vector<double> mass(7, 1e-6);
  mass[2] = -1.0;
  auto msg = particles_error([&](h5::File& f) { f.write("/data/12/particles/steel/mass", mass, {7}, "kg"); });
  EXPECT_NE(msg.find(species + "record 'mass' is -1 at particle 2, expected a positive value"), std::string::npos) << msg;
  std::vector<double> h(7, 1.3e-3);
  h[4] = 0.0;
  msg = particles_error([&](h5::File& f) { f.write("/data/12/particles/steel/smoothing_length", h, {7}, "m"); });
  EXPECT_NE(msg.find("record 'smoothing_length' is 0 at particle 4"), std::string::npos) << msg;
  msg = particles_error([](h5::File& f) {
    f.write("/data/12/particles/steel/id", std::vector<std::uint64_t>{1, 2, 3, 4, 5, 3, 7}, {7});
  });
  EXPECT_NE(msg.find("record 'id' holds 3 twice"), std::string::npos) << msg;
  // Particle 1 is fixed to FE node 4 of a 5-node mesh: node 5 does not exist; a fluid particle
  // names no node.
  std::vector<std::int64_t> node(7, -1);
  node[1] = 5;
  msg = particles_error([&](h5::File& f) { f.write("/data/12/particles/steel/node_id", node, {7}); });
  EXPECT_NE(msg.find("record 'node_id' is 5 at particle 1, expected an FE node (0 to 4)"), std::string::npos) << msg;
  node[1] = 4;
  node[2] = 3;
  msg = particles_error([&](h5::File& f) { f.write("/data/12/particles/steel/node_id", node, {7}); });
  EXPECT_NE(msg.find("record 'node_id' is 3 at particle 2, expected -1"), std::string::npos) << msg;
  std::vector<double> t(7, 1700.0);
  t[6] = -5.0;
  msg = particles_error([&](h5::File& f) { f.write("/data/12/particles/steel/temperature", t, {7}, "K"); });
  EXPECT_NE(msg.find("record 'temperature' is -5 K at particle 6, below absolute zero"), std::string::npos) << msg;

  auto file = tampered(dir, [](h5::File& f) {
    f.write("/data/12/mesh/nodal/temperature", std::vector<double>{300, 400, -1, 600, 700}, {5}, "K");
  });
  msg = error_of([&] { io::CheckpointReader(file).read_nodal(12, "temperature"); });
  EXPECT_NE(msg.find("/data/12/mesh/nodal/temperature: holds -1.000000 K, below absolute zero"), std::string::npos) << msg;
  file = tampered(dir, [](h5::File& f) { f.set_attr("/data/12", "time", std::numeric_limits<double>::quiet_NaN()); });
  msg = error_of([&] { io::CheckpointReader(file).steps(); });
  EXPECT_NE(msg.find("/data/12: attributes 'time' and 'dt' must be finite"), std::string::npos) << msg;
}

// An input that is not a regular file would block (a FIFO) or escape as a library error.
TEST(CheckpointReader, RefusesAFifoADirectoryAndALinkLoop) {
  TempDir dir;
  ASSERT_EQ(mkfifo((dir / "pipe.h5").c_str(), 0600), 0);
  fs::create_symlink("loop.h5", dir / "loop.h5");
  EXPECT_NE(error_of([&] { io::CheckpointReader r(dir / "pipe.h5"); }).find("pipe.h5: is a FIFO (named pipe), expected an HDF5 checkpoint"),
            std::string::npos);
  EXPECT_NE(error_of([&] { io::CheckpointReader r(dir / "loop.h5"); }).find("loop.h5: a loop of symbolic links"),
            std::string::npos);
  EXPECT_NE(error_of([&] { io::CheckpointReader r(dir.path()); }).find("is a directory, expected an HDF5 checkpoint"),
            std::string::npos);
}

// A mesh edited after a generator or the Gmsh reader checked it: an inverted, flat or repeated
// tetrahedron is refused by every reader, naming the file.
TEST(CheckpointReader, RejectsInvertedFlatAndRepeatedTetrahedra) {
  TempDir dir;
  auto mesh_error = [&](std::vector<std::int32_t> tets) {
    const auto file = tampered(dir, [&](h5::File& f) { f.write("/mesh/tetrahedra", tets, {2, 4}); });
    return error_of([&] { io::CheckpointReader(file).read_mesh(); });
  };
  auto msg = mesh_error({1, 0, 2, 3, 1, 2, 3, 4});
  EXPECT_NE(msg.find("tampered.h5: /mesh: tetrahedron 0 is inverted"), std::string::npos) << msg;
  msg = mesh_error({0, 1, 2, 3, 1, 2, 3, 3});
  EXPECT_NE(msg.find("tetrahedron 1 is degenerate"), std::string::npos) << msg;
  msg = mesh_error({0, 1, 2, 3, 0, 1, 2, 3});
  EXPECT_NE(msg.find("tetrahedron 1 repeats tetrahedron 0"), std::string::npos) << msg;
}
