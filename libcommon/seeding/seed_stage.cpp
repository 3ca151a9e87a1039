#include "seeding/seed_stage.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "cli/tool.hpp"
#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "core/units.hpp"
#include "io/checkpoint.hpp"

namespace solidus::seeding {

namespace {

// A temperature option [degC] in K; InputError naming it unless finite and >= absolute zero.
double kelvin(double celsius, const char* option) {
  if (!(std::isfinite(celsius) && celsius >= -273.15))
    throw InputError(std::string(option) + ": expected a finite temperature >= -273.15 degC");
  return units::celsius_to_kelvin(celsius);
}

Eigen::Vector3d vector3(const std::vector<double>& v, const std::string& option) {
  if (v.size() != 3) throw InputError(option + ": expected three values x,y,z in m");
  return {v[0], v[1], v[2]};
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string format(const char* fmt, double a, double b = 0.0, double c = 0.0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}

}  // namespace

std::string species_name_problem(const std::string& name) {
  const bool plain = !name.empty() && name != "." && name != ".." &&
                     std::all_of(name.begin(), name.end(), [](unsigned char c) {
                       return std::isalnum(c) || c == '_' || c == '.' || c == '-';
                     });
  if (plain) return "";
  return "species name '" + name + "' must be letters, digits, '_', '.' or '-' (it names an HDF5 group)";
}

void check_species_name(const std::string& name, const std::string& option) {
  if (const std::string problem = species_name_problem(name); !problem.empty()) throw InputError(option + ": " + problem);
}

std::vector<double> parse_optional_point(const std::string& text, const std::string& option) {
  if (text.empty()) return {};
  const Eigen::Vector3d p = cli::parse_point(text, option);
  return {p.x(), p.y(), p.z()};
}

SeedSpec seed_spec_from(const SeedStageOptions& o, const materials::Material& material) {
  SeedSpec s;
  s.lattice = lattice_type_from_string(o.lattice);
  if (!(o.dp > 0.0)) throw InputError("--dp: expected a positive lattice spacing in m");
  s.spacing = o.dp;
  s.h_factor = o.h_factor;
  s.support_factor = o.support_factor;
  s.couple_to_fe = o.couple_to_fe;
  s.region.kind = region_kind_from_string(o.region);
  // Options of another region would be ignored: refused, so that a run does what it says.
  const bool threshold = s.region.kind == RegionKind::threshold, box = s.region.kind == RegionKind::box,
             cylinder = s.region.kind == RegionKind::cylinder;
  if (o.threshold_C && !threshold) throw InputError("--threshold-C: only with --region threshold (not " + o.region + ")");
  // margin_K's default is in every stored configuration: only another value contradicts.
  if (o.margin_K != SeedStageOptions{}.margin_K) {
    if (!threshold) throw InputError("--margin-K: only with --region threshold (not " + o.region + ")");
    if (o.threshold_C) throw InputError("--margin-K: not used with --threshold-C (the threshold is given)");
  }
  if (!box && !o.box_lower.empty()) throw InputError("--box-lower: only with --region box (not " + o.region + ")");
  if (!box && !o.box_upper.empty()) throw InputError("--box-upper: only with --region box (not " + o.region + ")");
  if (!cylinder && !o.cylinder_base.empty())
    throw InputError("--cylinder-base: only with --region cylinder (not " + o.region + ")");
  if (!cylinder && !o.cylinder_axis.empty())
    throw InputError("--cylinder-axis: only with --region cylinder (not " + o.region + ")");
  if (!cylinder && o.cylinder_radius != 0.0)
    throw InputError("--cylinder-radius: only with --region cylinder (not " + o.region + ")");
  switch (s.region.kind) {
    case RegionKind::whole:
      break;
    case RegionKind::threshold:
      if (!(o.margin_K >= 0.0)) throw InputError("--margin-K: expected a non-negative temperature difference");
      s.region.threshold = o.threshold_C ? kelvin(*o.threshold_C, "--threshold-C") : material.solidus - o.margin_K;
      break;
    case RegionKind::box:
      s.region.box_lower = vector3(o.box_lower, "--box-lower");
      s.region.box_upper = vector3(o.box_upper, "--box-upper");
      break;
    case RegionKind::cylinder:
      s.region.cylinder_base = vector3(o.cylinder_base, "--cylinder-base");
      s.region.cylinder_axis = vector3(o.cylinder_axis, "--cylinder-axis");
      s.region.cylinder_radius = o.cylinder_radius;
      break;
  }
  return s;
}

RegionIntegrals fluid_totals(const SeedResult& r) {
  RegionIntegrals t;
  const auto& p = r.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != static_cast<std::int8_t>(particles::Kind::fluid)) continue;
    t.volume += r.volume_per_point;
    t.mass += p.mass[i];
    t.enthalpy += p.mass[i] * p.enthalpy[i];
  }
  return t;
}

SeedStageSummary run_seed_stage(const SeedStageOptions& o, const cli::ToolContext& ctx) {
  Progress quiet_progress(true);
  Progress& progress = ctx.progress ? *ctx.progress : quiet_progress;
  if (o.output.empty()) throw InputError("--output: expected a file name");
  // Before anything is written: the output must not replace an input.
  refuse_same_file(o.output, "--output", {{o.input, "--input"}, {o.material, "--material"}});
  check_species_name(o.species, "--species");
  const materials::Material material = materials::load_material(o.material);
  const auto enthalpy = material.enthalpy(materials::enthalpy_model_from_string(o.enthalpy_model));
  const SeedSpec spec = seed_spec_from(o, material);

  // ---- input: the mesh and the nodal temperature of the chosen snapshot
  const io::CheckpointReader reader(o.input, {io::Stage::heat, io::Stage::mesh});
  reader.require_complete();
  const mesh::TetMesh mesh = reader.read_mesh();
  io::Snapshot carried;  // the FE state carried forward
  std::vector<double> nodal_t;
  if (reader.stage() == io::Stage::heat) {
    if (o.temperature_C) throw InputError("--temperature-C: only for a mesh-stage input; " + o.input.string() + " is a heat checkpoint");
    const std::int64_t step = reader.resolve_step(o.step);
    carried = reader.read_snapshot(step);
    const auto it = carried.nodal.find("temperature");
    if (it == carried.nodal.end() || it->second.components != 1) {
      throw InputError(o.input.string() + ": /data/" + std::to_string(step) + "/mesh/nodal/temperature: expected a scalar nodal field");
    }
    if (it->second.unit != "K") {
      throw InputError(o.input.string() + ": /data/" + std::to_string(step) + "/mesh/nodal/temperature: expected unit K, got '" + it->second.unit + "'");
    }
    nodal_t = it->second.values;
    carried.particles.clear();
  } else {
    if (!o.temperature_C) throw InputError("--temperature-C: needed for a mesh-stage input " + o.input.string() + " (it has no temperature)");
    if (o.step >= 0) throw InputError("--step: " + o.input.string() + " is a mesh-stage input, which has no snapshots");
    nodal_t.assign(mesh.node_count(), kelvin(*o.temperature_C, "--temperature-C"));
    carried.nodal["temperature"] = io::Field{"K", nodal_t, 1};
  }
  const std::int64_t source_step = carried.step;

  // ---- seeding
  auto t0 = std::chrono::steady_clock::now();
  progress.report("locating lattice points (dp = " + format("%g", spec.spacing) + " m)", true);
  const TetLocator locator(mesh);
  SeedResult result = seed_particles(locator, nodal_t, material, *enthalpy, spec);
  SeedStageSummary summary;
  summary.seconds_seeding = seconds_since(t0);
  summary.fluid = result.fluid;
  summary.coupled = result.coupled;
  summary.threshold = spec.region.threshold;
  summary.smoothing_length = result.smoothing_length;
  summary.volume_per_point = result.volume_per_point;
  if (result.fluid == 0) {
    if (spec.region.kind == RegionKind::threshold) {
      double tmax = -1e300;
      for (double t : nodal_t) tmax = std::max(tmax, t);
      throw InputError("--threshold-C: no particle seeded: the threshold " +
                       format("%.2f", units::kelvin_to_celsius(spec.region.threshold)) +
                       " °C is above the hottest FE node (" + format("%.2f", units::kelvin_to_celsius(tmax)) +
                       " °C) or the region is thinner than dp");
    }
    throw InputError("--region " + o.region + ": no lattice point of spacing --dp falls inside both the mesh and the region");
  }

  // ---- balance: particle sums against the FE integrals over the region
  t0 = std::chrono::steady_clock::now();
  summary.fe = integrate_region(mesh, nodal_t, Region(spec.region), material, *enthalpy);
  summary.particles = fluid_totals(result);
  summary.seconds_integrals = seconds_since(t0);
  progress.report(std::to_string(result.fluid) + " fluid + " + std::to_string(result.coupled) +
                      " FE-coupled particles, h = " + format("%.4g m", result.smoothing_length) +
                      format("; mass %.6g kg vs FE integral %.6g kg (%+.3g %%)", summary.particles.mass,
                             summary.fe.mass, 100.0 * (summary.particles.mass / summary.fe.mass - 1.0)) +
                      format(", enthalpy %+.3g %%; %.2f s seeding", 100.0 * (summary.particles.enthalpy / summary.fe.enthalpy - 1.0),
                             summary.seconds_seeding) +
                      format(", %.2f s FE integrals", summary.seconds_integrals),
                  true);

  // ---- output
  io::Header header;
  header.stage = io::Stage::seed;
  header.tool = ctx.tool.empty() ? "solidus-seed" : ctx.tool;
  header.config = ctx.config;
  header.inputs = {o.input};
  io::CheckpointWriter writer(o.output, header);
  writer.write_mesh(mesh);
  io::Snapshot snap = std::move(carried);
  snap.step = 0;
  snap.dt = 0.0;  // no particle step taken yet: the SPH stage chooses its own
  std::vector<double> in_region(result.node_in_region.begin(), result.node_in_region.end());
  snap.nodal["in_particle_region"] = io::Field{"1", std::move(in_region), 1};
  snap.particles[o.species] = std::move(result.particles);
  writer.write_snapshot(snap);
  writer.file().set_attr("/data/0", "source_step", source_step);
  writer.file().set_attr("/data/0", "lattice", to_string(spec.lattice));
  writer.file().set_attr("/data/0", "lattice_spacing", spec.spacing);
  writer.file().set_attr("/data/0", "region", to_string(spec.region.kind));
  if (spec.region.kind == RegionKind::threshold) writer.file().set_attr("/data/0", "threshold", spec.region.threshold);
  if (reader.file().exists("/state")) {
    for (const auto& solver : reader.file().children("/state")) writer.write_state(solver, reader.read_state(solver));
  }
  io::Series balance;
  const std::pair<const char*, const char*> columns[] = {
      {"fe_volume", "m^3"}, {"fe_mass", "kg"}, {"fe_enthalpy", "J"},
      {"particle_volume", "m^3"}, {"particle_mass", "kg"}, {"particle_enthalpy", "J"},
      {"fluid_particles", "1"}, {"coupled_particles", "1"}};
  for (const auto& [name, unit] : columns) balance.add_column(name, unit);
  balance.add_row({summary.fe.volume, summary.fe.mass, summary.fe.enthalpy, summary.particles.volume,
                   summary.particles.mass, summary.particles.enthalpy, double(summary.fluid),
                   double(summary.coupled)});
  writer.write_series("seed_balance", balance);
  writer.commit();
  progress.report("wrote " + o.output.string(), true);
  return summary;
}

}  // namespace solidus::seeding
