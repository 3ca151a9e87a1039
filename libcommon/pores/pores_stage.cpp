#include "pores/pores_stage.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "core/sha256.hpp"
#include "core/version.hpp"
#include "io/checkpoint.hpp"
#include "materials/material.hpp"
#include "pores/pore_closure.hpp"
#include "pores/vdb_ops.hpp"
#include "solidification/solidification_history.hpp"

namespace solidus::pores {

namespace {
// A fraction strictly between 0 and 1: at 0 nothing is void, at 1 everything is.
CLI::Validator open_unit_interval() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        try {
          std::size_t used = 0;
          const double v = std::stod(s, &used);
          if (used == s.size() && v > 0.0 && v < 1.0) return {};
        } catch (const std::exception&) {
        }
        return "expected a number strictly between 0 and 1, got '" + s + "'";
      },
      "strictly between 0 and 1");
}
}  // namespace

void add_pores_options(CLI::App& app, PoresOptions& o) {
  app.add_option("--input,-i", o.input, "checkpoint of the seed or SPH stage (HDF5)")->required();
  app.add_option("--output,-o", o.output, "the OpenVDB file to write (.vdb)")->required();
  app.add_option("--table", o.table, "pores table, CSV (default: the output with extension .csv)");
  app.add_option("--summary", o.summary,
                 "HDF5 summary, a pores-stage checkpoint (default: the output with extension .pores.h5)");
  app.add_option("--species", o.species, "particle species to read (default: the first of the step)");
  app.add_option("--step", o.step, "snapshot step number; negative: the last [1]")->capture_default_str();
  app.add_option("--material", o.material,
                 "material file: solid fraction from its solidus and liquidus when the particles "
                 "carry no solid_fraction (default: none, the grid is then omitted)");
  app.add_flag("--include-boundary", o.include_boundary,
               "count dynamic boundary particles as specimen material (default: off)");
  app.add_flag("--include-coupled", o.include_coupled,
               "count particles fixed to FE nodes (kind fe_coupled) as specimen particles; by default "
               "the mesh stands for them (default: off)");
  app.add_flag("--niyama", o.niyama,
               "also the niyama grid (G/sqrt(Tdot) as each particle crossed the solidus, from every "
               "snapshot up to --step) and the pores' closure times; needs --material (default: off)");
  app.add_option("--voxel-size", o.extract.voxel_size,
                 "voxel edge length [m], at most the particle spacing dp = median (m/rho)^(1/3); "
                 "0: dp/2")
      ->check(cli::non_negative())->capture_default_str();
  app.add_option("--void-threshold", o.extract.void_threshold,
                 "a voxel is void where the kernel-summed particle volume fraction is below this [1]")
      ->check(open_unit_interval())->capture_default_str();
  app.add_option("--closing-radius", o.extract.closing_radius,
                 "radius of the morphological closing of the particle cloud [m]; 0: 2 dp")
      ->check(cli::non_negative())->capture_default_str();
  app.add_option("--min-pore-volume", o.extract.min_pore_volume,
                 "enclosed voids smaller than this are not counted as pores [m^3]")
      ->check(cli::non_negative())->capture_default_str();
}

namespace {

std::string fmt(double v, int digits = 9) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

// The particles the stage measures: boundary particles are walls, not specimen, unless asked.
particles::ParticleSet specimen_particles(const particles::ParticleSet& all, bool include_boundary,
                                          bool include_coupled,
                                          std::vector<double>* solid_fraction_out,
                                          const std::vector<double>* solid_fraction_in) {
  particles::ParticleSet p;
  p.reserve(all.size());
  for (std::size_t j = 0; j < all.size(); ++j) {
    const auto kind = all.kind.empty() ? particles::Kind::fluid : particles::Kind(all.kind[j]);
    if (kind == particles::Kind::boundary && !include_boundary) continue;
    // Particles fixed to FE nodes sit at the mesh's node spacing, not the lattice's, so their
    // kernel sum would read as void; the FE solid they stand for is the mesh itself.
    if (kind == particles::Kind::fe_coupled && !include_coupled) continue;
    p.push_back(all.x[j], all.y[j], all.z[j], all.mass[j], all.density[j], all.smoothing_length[j]);
    p.temperature.back() = all.temperature[j];
    p.id.back() = all.id[j];
    if (solid_fraction_in) solid_fraction_out->push_back((*solid_fraction_in)[j]);
  }
  return p;
}

}  // namespace

std::string pores_csv(const PorosityResult& r) {
  std::ostringstream s;
  s << "id,voxels,volume [m^3],voxel_volume [m^3],equivalent_diameter [m],centroid_x [m],centroid_y [m],centroid_z [m],"
       "bbox_min_x [m],bbox_min_y [m],bbox_min_z [m],bbox_max_x [m],bbox_max_y [m],bbox_max_z [m],"
       "temperature [K],closure_time [s],closure_temperature [K]\n";
  for (const Pore& p : r.pores) {
    s << p.id << ',' << p.voxels << ',' << fmt(p.volume) << ',' << fmt(p.voxel_volume) << ','
      << fmt(p.equivalent_diameter);
    for (const auto* v : {&p.centroid, &p.bbox_min, &p.bbox_max})
      for (int d = 0; d < 3; ++d) s << ',' << fmt((*v)[d]);
    s << ',' << fmt(p.temperature) << ',' << fmt(p.closure_time) << ',' << fmt(p.closure_temperature) << '\n';
  }
  return s.str();
}

namespace {

io::Series pores_series(const PorosityResult& r) {
  io::Series s;
  const std::vector<std::pair<const char*, const char*>> cols = {
      {"id", "1"}, {"voxels", "1"}, {"volume", "m^3"}, {"voxel_volume", "m^3"},
      {"equivalent_diameter", "m"},
      {"centroid_x", "m"}, {"centroid_y", "m"}, {"centroid_z", "m"},
      {"bbox_min_x", "m"}, {"bbox_min_y", "m"}, {"bbox_min_z", "m"},
      {"bbox_max_x", "m"}, {"bbox_max_y", "m"}, {"bbox_max_z", "m"},
      {"temperature", "K"}, {"closure_time", "s"}, {"closure_temperature", "K"}};
  for (const auto& [name, unit] : cols) s.add_column(name, unit);
  for (const Pore& p : r.pores)
    s.add_row({double(p.id), double(p.voxels), p.volume, p.voxel_volume, p.equivalent_diameter, p.centroid.x(),
               p.centroid.y(), p.centroid.z(), p.bbox_min.x(), p.bbox_min.y(), p.bbox_min.z(),
               p.bbox_max.x(), p.bbox_max.y(), p.bbox_max.z(), p.temperature, p.closure_time,
               p.closure_temperature});
  return s;
}

io::Series totals_series(const PorosityResult& r, std::size_t particles) {
  io::Series s;
  s.add_column("total_porosity", "%");
  s.add_column("pore_count", "1");
  s.add_column("pore_volume", "m^3");
  s.add_column("envelope_volume", "m^3");
  s.add_column("envelope_voxel_volume", "m^3");
  s.add_column("mean_void_fraction", "1");
  s.add_column("core_void_fraction", "1");
  s.add_column("open_voids_rejected", "1");
  s.add_column("small_voids_rejected", "1");
  s.add_column("voxel_size", "m");
  s.add_column("particle_spacing", "m");
  s.add_column("particles", "1");
  s.add_row({r.total_porosity_percent, double(r.pores.size()), r.pore_volume, r.envelope_volume, r.envelope_voxel_volume,
             r.mean_void_fraction, r.core_void_fraction, double(r.rejected_open_voids), double(r.rejected_small_voids),
             r.fields.box.voxel_size, r.particle_spacing, double(particles)});
  return s;
}

namespace fs = std::filesystem;

fs::path beside(const fs::path& output, const char* ext) {
  fs::path p = output;
  p.replace_extension(ext);
  return p;
}

// refuse_same_file, and for a name the stage chose itself (no option given) a message that says
// so and how to choose another.
void refuse_clash(const fs::path& output, const std::string& option, bool defaulted,
                  const std::vector<std::pair<fs::path, std::string>>& others) {
  try {
    refuse_same_file(output, defaulted ? "the default " + option : option, others);
  } catch (const InputError& e) {
    if (!defaulted) throw;
    throw InputError(std::string(e.what()) + "; name that file with " + option);
  }
}

// Every output of the run against the files it reads and against each other, before any work:
// a clash would destroy an input or leave one output overwriting another.
void refuse_clashes(const PoresOptions& o, const PoresReport& r) {
  const std::string table = o.table.empty() ? "the default --table" : "--table";
  const std::string summary = o.summary.empty() ? "the default --summary" : "--summary";
  const fs::path xdmf = r.summary.string() + ".xmf";  // CheckpointWriter writes it beside the summary
  std::vector<std::pair<fs::path, std::string>> read = {
      {o.input, "--input"}, {o.input.string() + ".xmf", "the --input's XDMF file"}, {o.material, "--material"}};
  refuse_clash(r.vdb, "--output", false, read);
  read.emplace_back(r.vdb, "--output");
  refuse_clash(r.table, "--table", o.table.empty(), read);
  read.emplace_back(r.table, table);
  refuse_clash(r.summary, "--summary", o.summary.empty(), read);
  read.emplace_back(r.summary, summary);
  refuse_clash(xdmf, "the XDMF file beside " + summary, false, read);
}

// Porosity is a volume measure: a 2D run's particles are discs of a unit depth (dp = cube root of
// m/rho is then meaningless) and the 3D kernel would sum them wrongly.
void refuse_2d(const io::CheckpointReader& reader, const particles::ParticleSet& p) {
  if (reader.dimension() != 3)
    throw InputError(reader.path().string() + ": a " + std::to_string(reader.dimension()) +
                     "D checkpoint (root attribute dimension); porosity needs a 3D checkpoint");
  // Files written before the attribute: a 2D run stores z = 0 for every particle.
  if (p.size() < 2) return;
  const std::vector<double>* axes[3] = {&p.x, &p.y, &p.z};
  for (int d = 0; d < 3; ++d) {
    const auto [lo, hi] = std::minmax_element(axes[d]->begin(), axes[d]->end());
    if (*lo == *hi)
      throw InputError(reader.path().string() + ": all " + std::to_string(p.size()) + " particles lie in the plane " +
                       "xyz"[d] + " = " + fmt(*lo) + " (a 2D run?); porosity needs a 3D checkpoint");
  }
}

// The text into an AtomicOutput's temporary file (renamed later, with the other outputs).
void write_text(const AtomicOutput& out, const std::string& text) {
  std::ofstream f(out.temporary(), std::ios::binary);
  f << text;
  f.close();
  if (!f) throw RunError(out.target().string() + ": cannot write file (disk full or file-size limit?)");
}

}  // namespace

PoresReport run_pores(const PoresOptions& o, const cli::ToolContext& context) {
  if (o.output.extension() != ".vdb")
    throw InputError("--output " + o.output.string() + ": expected a file name ending in .vdb");
  PoresReport report;
  report.vdb = o.output;
  // The summary's default is <stem>.pores.h5, not <stem>.h5: `-i run.h5 -o run.vdb` is the
  // natural call, and <stem>.h5 would be its input.
  report.table = o.table.empty() ? beside(o.output, ".csv") : o.table;
  report.summary = o.summary.empty() ? beside(o.output, ".pores.h5") : o.summary;
  refuse_clashes(o, report);

  io::CheckpointReader reader(o.input, {io::Stage::seed, io::Stage::sph});
  reader.require_complete();
  report.step = reader.resolve_step(o.step);
  io::StepInfo info;
  for (const auto& s : reader.steps())
    if (s.step == report.step) info = s;
  report.time = info.time;
  if (info.species.empty())
    throw InputError(o.input.string() + ": step " + std::to_string(report.step) + " has no particle species");
  report.species = o.species.empty() ? info.species.front() : o.species;
  if (std::find(info.species.begin(), info.species.end(), report.species) == info.species.end())
    throw InputError("--species " + report.species + ": not in step " + std::to_string(report.step) +
                     " of " + o.input.string());
  const particles::ParticleSet all = reader.read_particles(report.step, report.species);
  refuse_2d(reader, all);

  // Solid fraction: the SPH stage's own, else from the material's solidus/liquidus.
  std::optional<materials::Material> material;
  if (!o.material.empty()) material = materials::load_material(o.material);
  if (o.niyama && !material)
    throw InputError("--niyama: needs --material (the solidus temperature the particles cross)");
  std::vector<double> fs_all;
  if (auto it = all.extra.find("solid_fraction"); it != all.extra.end()) {
    fs_all = it->second.values;
    report.notes = "solid_fraction from the particles";
  } else if (material) {
    fs_all.resize(all.size());
    for (std::size_t j = 0; j < all.size(); ++j) fs_all[j] = 1.0 - material->liquid_fraction(all.temperature[j]);
    report.notes = "solid_fraction from the solidus/liquidus of " + o.material.string();
  } else {
    report.notes = "no solid_fraction grid: the particles carry none and no --material was given";
  }
  std::vector<double> fs;
  const particles::ParticleSet p =
      specimen_particles(all, o.include_boundary, o.include_coupled || !reader.has_mesh(), &fs, fs_all.empty() ? nullptr : &fs_all);
  report.particles = p.size();
  if (p.size() == 0)
    throw InputError(o.input.string() + ": species " + report.species + " has no specimen particles" +
                     " (boundary and FE-coupled particles excluded; see --include-boundary, --include-coupled)");

  // Every output is opened before the computation, so a missing or unwritable directory is
  // refused at once; each is written to its temporary file and all are renamed at the end.
  AtomicOutput vdb_out(report.vdb);
  AtomicOutput table_out(report.table);
  io::Header header;
  header.stage = io::Stage::pores;
  header.tool = context.tool.empty() ? "solidus-pores" : context.tool;
  header.config = context.config;
  header.inputs = {o.input};
  io::CheckpointWriter writer(report.summary, header);

  std::optional<mesh::TetMesh> mesh;
  if (reader.has_mesh()) mesh = reader.read_mesh();
  // The solidification history: every snapshot of the species up to the analysed step.
  ParticleScalars extra;
  std::vector<double> crossing_time;
  std::size_t crossed = 0;
  double niyama_min = std::numeric_limits<double>::quiet_NaN();
  if (o.niyama) {
    solidification::SolidusTracker tracker(p, material->solidus);
    std::size_t snapshots = 0;
    for (const auto& s : reader.steps()) {
      if (s.step > report.step) break;
      if (std::find(s.species.begin(), s.species.end(), report.species) == s.species.end()) continue;
      tracker.add(s.time, reader.read_particles(s.step, report.species));
      ++snapshots;
      if (context.progress)
        context.progress->report("solidification history: step " + std::to_string(s.step) + " (t = " +
                                 fmt(s.time, 6) + " s)");
    }
    const solidification::SolidusCrossings& x = tracker.crossings();
    crossing_time = x.time;
    for (double v : x.niyama)
      if (!std::isnan(v)) {
        ++crossed;
        if (!(v >= niyama_min)) niyama_min = v;
      }
    extra["niyama"] = {solidification::niyama_unit, x.niyama};
    extra["solidus_time"] = {"s", x.time};
    report.notes += "; niyama from " + std::to_string(snapshots) + " snapshots: " + std::to_string(crossed) +
                    " of " + std::to_string(p.size()) + " particles crossed the solidus";
    if (crossed > 0)
      report.notes += ", lowest Ny " + fmt(niyama_min * solidification::niyama_si_to_celsius_minute_cm, 4) +
                      " (degC min)^0.5/cm";
  }
  report.result = extract_porosity(p, mesh ? &*mesh : nullptr, fs_all.empty() ? nullptr : &fs, o.extract,
                                   extra.empty() ? nullptr : &extra);
  if (o.niyama) assign_closure_times(report.result, p, crossing_time);
  const PorosityResult& r = report.result;

  GridMetadata meta;
  // As given on the command line, like the checkpoints' provenance `path`: the same command in
  // another directory then writes the same file (an absolute path would not), and
  // source_sha256 identifies the content.
  meta["source_checkpoint"] = o.input.string();
  meta["source_sha256"] = sha256_of_file(o.input);
  meta["source_step"] = std::to_string(report.step);
  meta["source_time [s]"] = fmt(report.time, 17);
  meta["species"] = report.species;
  meta["voxel_size [m]"] = fmt(r.fields.box.voxel_size, 17);
  meta["particle_spacing [m]"] = fmt(r.particle_spacing, 17);
  meta["void_threshold [1]"] = fmt(r.void_threshold, 17);
  meta["closing_radius [m]"] = fmt(r.closing_radius, 17);
  meta["min_pore_volume [m^3]"] = fmt(r.min_pore_volume, 17);
  meta["envelope"] = to_string(r.envelope_source);
  meta["kernel"] = "Wendland C2 (3D), support 2h";
  meta["total_porosity [%]"] = fmt(r.total_porosity_percent, 17);
  meta["pore_count"] = std::to_string(r.pores.size());
  meta["tool"] = header.tool;
  meta["tool_version"] = version();
  meta["source_revision"] = source_revision();
  write_vdb(vdb_out.temporary(), r, meta);
  write_text(table_out, pores_csv(r));

  writer.write_series("pores", pores_series(r));
  writer.write_series("porosity", totals_series(r, p.size()));
  auto& f = writer.file();
  f.set_attr("/", "total_porosity_percent", r.total_porosity_percent);
  // Relative to the summary's directory (the bare file name when they sit together, as by default).
  f.set_attr("/", "vdb_file",
             fs::absolute(report.vdb).lexically_normal().lexically_relative(
                 fs::absolute(report.summary).lexically_normal().parent_path()).string());
  f.set_attr("/", "source_step", report.step);
  f.set_attr("/", "envelope", to_string(r.envelope_source));
  if (o.niyama) {
    f.set_attr("/", "niyama_unit", std::string(solidification::niyama_unit));
    f.set_attr("/", "niyama_min", niyama_min);
    f.set_attr("/", "solidus_crossings", std::int64_t(crossed));
  }
  // The summary first (it also writes its XDMF file): if it fails, the .vdb and the table are
  // still temporaries and go with it; the two renames after it hardly can.
  writer.commit();
  vdb_out.commit();
  table_out.commit();

  std::ostringstream t;
  const double mm = 1e3;
  t << "solidus-pores: step " << report.step << " (t = " << fmt(report.time, 6) << " s) of "
    << o.input.string() << ", species " << report.species << ": " << p.size() << " particles, dp = "
    << fmt(r.particle_spacing * mm, 4) << " mm, voxel " << fmt(r.fields.box.voxel_size * mm, 4)
    << " mm; envelope (" << to_string(r.envelope_source) << ") " << fmt(r.envelope_volume * 1e9, 6)
    << " mm^3. Found " << r.pores.size() << " pore" << (r.pores.size() == 1 ? "" : "s") << ", "
    << fmt(r.pore_volume * 1e9, 6) << " mm^3 in all: total porosity " << fmt(r.total_porosity_percent, 4)
    << " %";
  if (!r.pores.empty()) {
    const Pore& big = r.pores.front();
    t << "; the largest (id 1) has d_eq = " << fmt(big.equivalent_diameter * mm, 4) << " mm at ("
      << fmt(big.centroid.x() * mm, 5) << ", " << fmt(big.centroid.y() * mm, 5) << ", "
      << fmt(big.centroid.z() * mm, 5) << ") mm";
  }
  t << ". Mean void fraction " << fmt(100.0 * r.mean_void_fraction, 3) << " % over the envelope, "
    << fmt(100.0 * r.core_void_fraction, 3) << " % over its core (beyond one kernel support from the surface); "
    << r.rejected_open_voids << " void region(s) open to the outside and " << r.rejected_small_voids
    << " below --min-pore-volume not counted; " << report.notes << ". Wrote " << report.vdb.string()
    << ", " << report.table.string() << ", " << report.summary.string() << ".";
  report.text = t.str();
  return report;
}

}  // namespace solidus::pores
