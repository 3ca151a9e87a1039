// Inputs other than a fluid block in a tank: a seed checkpoint's particles (fe_coupled ones held
// fixed as boundary particles, species name kept), and a boundary plate under prescribed motion
// (its particles follow r0 + v t + A sin(2 pi f t) exactly).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "io/checkpoint.hpp"
#include "sph_test_support.hpp"
#include "test_support.hpp"

using namespace solidus;
using namespace solidus::sph;

TEST(SphInputs, SeedCheckpointParticles) {
  solidus::test::TempDir dir;
  // A seed checkpoint: a 10^3 block of fluid steel resting on 3 layers of fe_coupled particles.
  const double dp = 0.005, rho = 7000.0;
  particles::ParticleSet p;
  for (int k = -3; k < 10; ++k)
    for (int j = 0; j < 10; ++j)
      for (int i = 0; i < 10; ++i) {
        const auto kind = k < 0 ? particles::Kind::fe_coupled : particles::Kind::fluid;
        p.push_back((i + 0.5) * dp, (j + 0.5) * dp, (k + 0.5) * dp, rho * dp * dp * dp, rho, 1.3 * dp, kind,
                    k < 0 ? std::int64_t(i + 10 * j) : -1);
        p.temperature.back() = 1800.0;
        p.enthalpy.back() = 1.2e6;
      }
  {
    io::Header h;
    h.stage = io::Stage::seed;
    h.tool = "solidus-seed";
    io::CheckpointWriter w(dir / "seed.h5", h);
    io::Snapshot s;
    s.particles.emplace("steel", p);
    w.write_snapshot(s);
    w.commit();
  }
  SphOptions o;
  o.input = dir / "seed.h5";
  o.output = dir / "sph.h5";
  o.sound_speed = 10.0;
  o.max_steps = 40;
  o.snapshot_interval = 0.0;
  o.threads = 1;
  const auto sum = run_sph(o, sphtest::quiet_context());
  EXPECT_EQ(sum.particles, 1300u);
  EXPECT_EQ(sum.fluid, 1000u);
  io::CheckpointReader r(o.output, {io::Stage::sph});
  const auto out = r.read_particles(r.resolve_step(-1), "steel");
  ASSERT_EQ(out.size(), p.size());
  bool fluid_moved = false;
  for (std::size_t i = 0; i < out.size(); ++i) {
    ASSERT_EQ(out.id[i], p.id[i]);
    EXPECT_EQ(out.kind[i], p.kind[i]);
    EXPECT_EQ(out.node_id[i], p.node_id[i]);
    EXPECT_EQ(out.temperature[i], 1800.0);
    EXPECT_NEAR(out.smoothing_length[i], 1.3 * dp, 1e-15);
    if (p.kind[i] == std::int8_t(particles::Kind::fe_coupled)) {
      EXPECT_EQ(out.x[i], p.x[i]);
      EXPECT_EQ(out.z[i], p.z[i]);
      EXPECT_EQ(out.vz[i], 0.0);
    } else if (out.z[i] < p.z[i]) {
      fluid_moved = true;  // gravity acts on the fluid
    }
  }
  EXPECT_TRUE(fluid_moved);
  // The provenance names the seed file.
  const auto prov = r.provenance();
  ASSERT_FALSE(prov.empty());
  EXPECT_EQ(prov.back().stage, "seed");
}

TEST(SphInputs, PlateFollowsItsPrescribedMotion) {
  solidus::test::TempDir dir;
  SphOptions o;
  o.dimension = 2;
  o.dp = 0.01;
  o.fluid_blocks = {"0 0.05 0.1 0.15"};
  o.boundary_plates = {"-0.05 0 0.15 0.03"};
  o.plate_motions = {"0 0.2 0 0 0 0.01 0 5"};  // 0.2 m/s along x plus 1 cm at 5 Hz along y
  o.sound_speed = 15.0;
  o.end_time = 0.05;
  o.snapshot_interval = 0.0;
  o.output = dir / "plate.h5";
  o.threads = 1;
  run_sph(o, sphtest::quiet_context());
  io::CheckpointReader r(o.output, {io::Stage::sph});
  const auto first = r.read_particles(0, "fluid");
  const auto last_info = r.steps().back();
  const auto last = r.read_particles(last_info.step, "fluid");
  const double t = last_info.time, w = 2 * std::numbers::pi * 5.0;
  int plate = 0;
  for (std::size_t i = 0; i < last.size(); ++i) {
    if (last.kind[i] == 0) continue;
    ++plate;
    EXPECT_NEAR(last.x[i], first.x[i] + 0.2 * t, 1e-12);
    EXPECT_NEAR(last.y[i], first.y[i] + 0.01 * std::sin(w * t), 1e-12);
    EXPECT_NEAR(last.vy[i], 0.01 * w * std::cos(w * t), 1e-12);
  }
  EXPECT_EQ(plate, 20 * 3);
}
