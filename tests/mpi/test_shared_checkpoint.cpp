// One checkpoint written by every process of a run (io::CheckpointWriter's rows, parallel HDF5):
// each process writes only its block of the particles, yet the file read back holds every
// particle once, in id order, with its values, in every snapshot and in the last state, across
// flushes (which replay the last writes into the older of the two files) and the commit. A
// process that refuses its rows stops the write on every process, and the run goes on. Under
// `mpirun -np 3` in the MPI build (ctest label mpi); on one process in the serial build.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <memory>

#include "core/error.hpp"
#include "io/checkpoint.hpp"
#include "parallel/communicator.hpp"

namespace solidus::io {
namespace {

namespace fs = std::filesystem;

const parallel::Communicator& world() {
  static const parallel::Communicator c = parallel::Communicator::world();
  return c;
}

// A folder every process sees: process 0 makes it and tells the others its name.
fs::path shared_folder() {
  std::vector<char> name;
  if (world().rank() == 0) {
    std::string pattern = (fs::temp_directory_path() / "solidus-shared-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp");
    name.assign(pattern.begin(), pattern.end());
  }
  name = world().broadcast(name, 0);
  return fs::path(std::string(name.begin(), name.end()));
}

// The values a particle of id i has at `step` (each record its own function of both).
double value(std::uint64_t i, int step, int record) { return double(i) * (record + 1) + 0.25 * step; }

// This process's rows [first, first + count) of a snapshot at `step`.
particles::ParticleSet rows_of(std::int64_t first, std::int64_t count, int step) {
  particles::ParticleSet p;
  p.resize(std::size_t(count));
  auto& pressure = p.extra["pressure"];
  pressure.unit = "Pa";
  pressure.values.resize(std::size_t(count));
  for (std::size_t k = 0; k < std::size_t(count); ++k) {
    const std::uint64_t i = std::uint64_t(first) + k;
    p.id[k] = i;
    p.x[k] = value(i, step, 0), p.y[k] = value(i, step, 1), p.z[k] = value(i, step, 2);
    p.vx[k] = value(i, step, 3), p.vy[k] = value(i, step, 4), p.vz[k] = value(i, step, 5);
    p.mass[k] = 1.0 + value(i, step, 6), p.density[k] = 7000.0 + value(i, step, 7);
    p.enthalpy[k] = value(i, step, 8), p.temperature[k] = 300.0 + value(i, step, 9);
    p.smoothing_length[k] = 1e-3;
    p.kind[k] = std::int8_t(i % 3);
    p.node_id[k] = p.kind[k] == 2 ? std::int64_t(i) : -1;
    pressure.values[k] = -value(i, step, 10);
  }
  return p;
}

TEST(SharedCheckpoint, EveryProcessWritesItsRowsAndTheFileHoldsEachParticleOnce) {
  const int me = world().rank(), size = world().size();
  const fs::path folder = shared_folder(), out = folder / "shared.h5";
  const std::int64_t total = 1001;  // blocks of unequal length on 2 and more processes
  const Rows rows{total * me / size, total};
  const std::int64_t count = total * (me + 1) / size - rows.offset;
  Header header;
  header.stage = Stage::sph;
  header.tool = "test_shared_checkpoint";
  std::unique_ptr<CheckpointWriter> w;
  if (me == 0) {
    w = std::make_unique<CheckpointWriter>(out, header);
    if (size > 1) w->share_with(world());
  } else {
    w = CheckpointWriter::follower(out, world());
  }
  Series series;
  series.add_column("step", "1");
  const int steps = 4;
  for (int step = 0; step < steps; ++step) {
    Snapshot s;
    s.step = step;
    s.time = 0.1 * step;
    s.particles.emplace("melt", rows_of(rows.offset, count, step));
    if (step == 2) {  // one process's rows refused: every process hears of it, and nothing is written
      Snapshot bad = s;
      if (me == size - 1) bad.particles.at("melt").x[std::size_t(count - 1)] = std::numeric_limits<double>::quiet_NaN();
      EXPECT_THROW(w->write_snapshot(bad, rows), RunError);
    }
    w->write_snapshot(s, rows);
    SolverState state, particles;
    state.reals["time"] = {s.time};
    state.text["layout"] = "id order";
    const auto& p = s.particles.at("melt");
    particles.reals["x"] = p.x;
    particles.integers["id"] = std::vector<std::int64_t>(p.id.begin(), p.id.end());
    w->write_state("test", state, particles, rows);
    series.add_row({double(step)});
    w->write_series("run", series);
    if (step < steps - 1) w->flush();  // the last snapshot reaches the file by the commit alone
  }
  w->commit();
  world().barrier();
  if (me == 0) {
    EXPECT_FALSE(fs::exists(CheckpointWriter::partial_path(out)));
    const CheckpointReader r(out, {Stage::sph});
    EXPECT_EQ(r.status(), "complete");
    ASSERT_EQ(r.steps().size(), std::size_t(steps));
    for (int step = 0; step < steps; ++step) {
      const particles::ParticleSet p = r.read_particles(step, "melt");
      ASSERT_EQ(std::int64_t(p.size()), total);
      const particles::ParticleSet expected = rows_of(0, total, step);
      for (std::size_t k = 0; k < p.size(); ++k) {
        ASSERT_EQ(p.id[k], k) << "step " << step;
        ASSERT_EQ(p.x[k], expected.x[k]) << "step " << step << ", particle " << k;
        ASSERT_EQ(p.vz[k], expected.vz[k]);
        ASSERT_EQ(p.temperature[k], expected.temperature[k]);
        ASSERT_EQ(p.kind[k], expected.kind[k]);
        ASSERT_EQ(p.node_id[k], expected.node_id[k]);
        ASSERT_EQ(p.extra.at("pressure").values[k], expected.extra.at("pressure").values[k]);
      }
    }
    const SolverState st = r.read_state("test");
    ASSERT_EQ(st.reals.at("x").size(), std::size_t(total));
    for (std::size_t k = 0; k < std::size_t(total); ++k) {
      ASSERT_EQ(st.integers.at("id")[k], std::int64_t(k));
      ASSERT_EQ(st.reals.at("x")[k], value(k, steps - 1, 0));
    }
    EXPECT_EQ(st.reals.at("time")[0], 0.1 * (steps - 1));
    EXPECT_EQ(r.read_series("run").rows(), std::size_t(steps));
    fs::remove_all(folder);
  }
}

}  // namespace
}  // namespace solidus::io
