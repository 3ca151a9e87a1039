// The particle field list (ParticleArrays::for_each_field) is the one place that names the
// per-particle arrays: resize, permute, the resume state and the snapshots walk it. These
// tests give every field values of its own and check that each of those walks carries every
// one of them, so that a field added to the struct but not to the list, or listed with a
// record the snapshot lacks, fails here rather than in a resumed run.
#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <string>
#include <type_traits>

#include "core/error.hpp"
#include "sph/particle_io.hpp"
#include "sph/particles.hpp"

using namespace solidus;
using namespace solidus::sph;

namespace {

// Every field of particle i gets a value that identifies field and particle: field f of
// particle i holds 1000 f + i (kind cycles through the three kinds and rigid through 0 and 1,
// which fix their own; the fractions hold 0.001 f + 0.01 i, within [0, 1)).
ParticleArrays distinct_particles(std::size_t n) {
  ParticleArrays p;
  p.resize(n);
  int f = 0;
  ParticleArrays::for_each_field(p, [&](const FieldInfo&, auto& a) {
    using T = typename std::remove_reference_t<decltype(a)>::value_type;
    ++f;
    for (std::size_t i = 0; i < n; ++i) {
      if constexpr (std::is_same_v<T, Kind>)
        a[i] = Kind(i % 3);
      else if (&a == static_cast<void*>(&p.rigid))
        a[i] = T(i % 2);
      else if (&a == static_cast<void*>(&p.solid_fraction) || &a == static_cast<void*>(&p.void_fraction))
        a[i] = T(0.001 * f + 0.01 * double(i));  // fractions: within [0, 1)
      else
        a[i] = T(1000 * f + int(i));
    }
  });
  return p;
}

// Every field's values as doubles, in list order.
std::vector<std::vector<double>> columns(const ParticleArrays& p) {
  std::vector<std::vector<double>> out;
  ParticleArrays::for_each_field(p, [&](const FieldInfo&, const auto& a) {
    out.emplace_back();
    for (const auto& v : a) out.back().push_back(double(v));
  });
  return out;
}

std::size_t byte_size(const ParticleArrays& p) {
  std::size_t bytes = 0;
  ParticleArrays::for_each_field(p, [&](const FieldInfo&, const auto& a) { bytes += sizeof(a); });
  return bytes;
}

}  // namespace

TEST(SphParticleFields, TheListNamesEveryArrayOnce) {
  // Every member of ParticleArrays is a std::vector listed by for_each_field: a member left out
  // of the list makes the struct larger than the vectors the list visits.
  const ParticleArrays p;
  EXPECT_EQ(sizeof(ParticleArrays), byte_size(p));
  std::set<std::string> names, records;
  ParticleArrays::for_each_field(p, [&](const FieldInfo& info, const auto&) {
    EXPECT_TRUE(names.insert(info.state_name).second) << "state name listed twice: " << info.state_name;
    if (info.record) EXPECT_TRUE(records.insert(info.record).second) << "record listed twice: " << info.record;
    EXPECT_NE(std::string(info.unit), "");
  });
}

TEST(SphParticleFields, ResizeAndPermuteCarryEveryField) {
  const std::size_t n = 7;
  ParticleArrays p = distinct_particles(n);
  const ParticleArrays before = p;
  const std::vector<std::uint32_t> order = {3, 0, 6, 1, 5, 2, 4};
  p.permute(order);
  int fields = 0;
  ParticleArrays::for_each_field(p, [&](const FieldInfo& info, const auto& a) {
    ++fields;
    ASSERT_EQ(a.size(), n) << info.state_name;
  });
  const auto now = columns(p), was = columns(before);
  for (std::size_t f = 0; f < now.size(); ++f)
    for (std::size_t k = 0; k < n; ++k) EXPECT_EQ(now[f][k], was[f][order[k]]) << "field " << f << ", entry " << k;
  p.resize(n + 2);
  EXPECT_EQ(p.kind[n], Kind::fluid);
  EXPECT_EQ(p.motion[n + 1], -1);
  EXPECT_EQ(p.node_id[n], -1);
  EXPECT_EQ(p.x[n + 1], 0.0);
  EXPECT_GT(fields, 20);
}

TEST(SphParticleFields, TheResumeStateRestoresEveryField) {
  const std::size_t n = 5;
  ParticleArrays p = distinct_particles(n);
  for (std::size_t i = 0; i < n; ++i) p.motion[i] = -1;  // no prescribed motion: a valid state
  io::SolverState state;
  save_state(p, state);
  const ParticleArrays q = restore_state(state, n, "state.h5");
  EXPECT_EQ(columns(p), columns(q));
  // A missing field is named.
  state.reals.erase("reference_density");
  try {
    restore_state(state, n, "state.h5");
    FAIL() << "a state without reference_density was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("state.h5: /state/sph/reals/reference_density"), std::string::npos) << e.what();
  }
}

TEST(SphParticleFields, SnapshotsAndImportCarryEveryRecordedField) {
  const std::size_t n = 6;
  ParticleArrays p = distinct_particles(n);
  // Ids in reverse memory order: the snapshot is in id order.
  for (std::size_t i = 0; i < n; ++i) p.id[i] = n - 1 - i;
  TaitEos eos;
  const particles::ParticleSet s = snapshot_particles(p, 0.013, eos);
  ASSERT_EQ(s.size(), n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = n - 1 - k;  // the particle of id k
    EXPECT_EQ(s.id[k], k);
    EXPECT_EQ(s.x[k], p.x[i]);
    EXPECT_EQ(s.vz[k], p.vz[i]);
    EXPECT_EQ(s.density[k], p.rho[i]);
    EXPECT_EQ(s.mass[k], p.mass[i]);
    EXPECT_EQ(s.temperature[k], p.temperature[i]);
    EXPECT_EQ(s.enthalpy[k], p.enthalpy[i]);
    EXPECT_EQ(s.kind[k], std::int8_t(p.kind[i]));
    EXPECT_EQ(s.node_id[k], p.node_id[i]);
    EXPECT_EQ(s.smoothing_length[k], 0.013);
    eos.rho_ref = p.rho_ref[i];
    EXPECT_EQ(s.extra.at("pressure").values[k], eos.pressure(p.rho[i]));
  }
  // Read back as an input: the recorded fields return, history starts from them, and only the
  // fluid keeps its velocity.
  const ParticleArrays q = particles_from_set(s);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = n - 1 - k;
    EXPECT_EQ(q.x[k], p.x[i]);
    EXPECT_EQ(q.x_ref[k], p.x[i]);
    EXPECT_EQ(q.rho_prev[k], p.rho[i]);
    EXPECT_EQ(q.kind[k], p.kind[i]);
    EXPECT_EQ(q.vx[k], p.kind[i] == Kind::fluid ? p.vx[i] : 0.0);
    EXPECT_EQ(q.vx_prev[k], q.vx[k]);
    EXPECT_EQ(q.id[k], p.id[i]);
  }
}
