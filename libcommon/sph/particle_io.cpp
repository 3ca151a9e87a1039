#include "sph/particle_io.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <string>
#include <type_traits>

#include "core/error.hpp"

namespace solidus::sph {

namespace {

// Calls copy(record_array, field_array) for every field that has a record in the set.
template <class Set, class Arrays, class Copy>
void for_each_recorded_field(Set& set, Arrays& p, Copy&& copy) {
  ParticleArrays::for_each_field(p, [&](const FieldInfo& info, auto& field) {
    if (!info.record) return;
    bool found = false;
    particles::ParticleSet::for_each_record(set, [&](const char* name, auto& record) {
      if (std::strcmp(name, info.record) != 0) return;
      found = true;
      copy(record, field);
    });
    if (!found) throw RunError(std::string("particle fields: no snapshot record '") + info.record + "'");
  });
}

template <class T>
constexpr bool is_real = std::is_floating_point_v<T>;

}  // namespace

particles::ParticleSet snapshot_particles(const ParticleArrays& p, double h, const TaitEos& eos,
                                          const PhaseChangeSettings* phase) {
  const bool solidifies = phase && phase->on;
  const std::size_t n = p.size();
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return p.id[a] < p.id[b]; });
  particles::ParticleSet s;
  s.resize(n);
  for_each_recorded_field(s, p, [&](auto& record, const auto& field) {
    using R = typename std::remove_reference_t<decltype(record)>::value_type;
    for (std::size_t k = 0; k < n; ++k) record[k] = static_cast<R>(field[order[k]]);
  });
  std::fill(s.smoothing_length.begin(), s.smoothing_length.end(), h);
  auto& pressure = s.extra["pressure"];
  pressure.unit = "Pa";
  pressure.values.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    TaitEos e = eos;
    e.rho_ref = p.rho_ref[order[k]];
    pressure.values[k] = e.pressure(p.rho[order[k]]);
    if (solidifies) pressure.values[k] = std::max(pressure.values[k], phase->cavitation_pressure);
  }
  if (solidifies)
    for (const auto& [name, field] : {std::pair{"solid_fraction", &p.solid_fraction}, std::pair{"void_fraction", &p.void_fraction}}) {
      auto& extra = s.extra[name];
      extra.unit = "1";
      extra.values.resize(n);
      for (std::size_t k = 0; k < n; ++k) extra.values[k] = (*field)[order[k]];
    }
  return s;
}

void save_state(const ParticleArrays& p, io::SolverState& st) {
  ParticleArrays::for_each_field(p, [&](const FieldInfo& info, const auto& field) {
    using T = typename std::remove_reference_t<decltype(field)>::value_type;
    if constexpr (is_real<T>)
      st.reals[info.state_name] = field;
    else {
      auto& out = st.integers[info.state_name];
      out.resize(field.size());
      for (std::size_t i = 0; i < field.size(); ++i) out[i] = static_cast<std::int64_t>(field[i]);
    }
  });
}

ParticleArrays restore_state(const io::SolverState& st, std::size_t n, const std::filesystem::path& file) {
  ParticleArrays p;
  p.resize(n);
  ParticleArrays::for_each_field(p, [&](const FieldInfo& info, auto& field) {
    using T = typename std::remove_reference_t<decltype(field)>::value_type;
    const auto& group = [&]() -> const auto& {
      if constexpr (is_real<T>) return st.reals; else return st.integers;
    }();
    const auto it = group.find(info.state_name);
    if (it == group.end() || it->second.size() != n)
      throw InputError(file.string() + ": /state/sph/" + (is_real<T> ? "reals/" : "integers/") + info.state_name +
                       " missing or not of length " + std::to_string(n));
    for (std::size_t i = 0; i < n; ++i) field[i] = static_cast<T>(it->second[i]);
  });
  // The state is copied into the output's snapshots: values no run can hold are refused (the
  // integers are checked before their narrowing above could hide them: kind and motion are
  // re-read from the state).
  const auto& kind = st.integers.at("kind");
  const auto& motion = st.integers.at("motion");
  for (std::size_t i = 0; i < n; ++i)
    if (kind[i] < 0 || kind[i] > 2 || motion[i] < -1 || motion[i] > INT32_MAX || !(p.mass[i] > 0.0) ||
        !(p.rho[i] > 0.0) || !(p.rho_ref[i] > 0.0) || !(p.nu[i] >= 0.0) || st.integers.at("rigid")[i] < 0 ||
        st.integers.at("rigid")[i] > 1 || !(p.solid_fraction[i] >= 0.0 && p.solid_fraction[i] <= 1.0) ||
        !(p.void_fraction[i] >= 0.0 && p.void_fraction[i] < 1.0) ||
        !std::isfinite(p.x[i] + p.y[i] + p.z[i] + p.vx[i] + p.vy[i] + p.vz[i] + p.rho_prev[i] + p.vx_prev[i] +
                       p.vy_prev[i] + p.vz_prev[i] + p.rho_ref[i] + p.nu[i]))
      throw InputError(file.string() + ": /state/sph: particle " + std::to_string(i) +
                       " has a kind, motion, mass, density, material, phase, position or velocity no run holds");
  std::vector<std::uint64_t> sorted(p.id);
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
    throw InputError(file.string() + ": /state/sph/integers/id holds an id twice, expected one per particle");
  return p;
}

ParticleArrays particles_from_set(const particles::ParticleSet& set) {
  ParticleArrays p;
  const std::size_t n = set.size();
  p.resize(n);
  for_each_recorded_field(set, p, [&](const auto& record, auto& field) {
    using F = typename std::remove_reference_t<decltype(field)>::value_type;
    for (std::size_t i = 0; i < n; ++i) field[i] = static_cast<F>(record[i]);
  });
  for (std::size_t i = 0; i < n; ++i)
    if (p.kind[i] != Kind::fluid) p.vx[i] = p.vy[i] = p.vz[i] = 0.0;
  p.start_history();
  return p;
}

}  // namespace solidus::sph
