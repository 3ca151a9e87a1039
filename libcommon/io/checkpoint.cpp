#include "io/checkpoint.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <type_traits>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <csignal>

#include "core/error.hpp"
#include "core/sha256.hpp"
#include "core/version.hpp"

namespace solidus::io {
namespace fs = std::filesystem;

namespace {

const char* const stage_names[] = {"mesh", "heat", "seed", "sph", "pores"};

// openPMD unitDimension: powers of (L, M, T, I, theta, N, J).
std::vector<double> unit_dimension(const std::string& unit) {
  if (unit == "m") return {1, 0, 0, 0, 0, 0, 0};
  if (unit == "m/s") return {1, 0, -1, 0, 0, 0, 0};
  if (unit == "m/s^2") return {1, 0, -2, 0, 0, 0, 0};
  if (unit == "kg") return {0, 1, 0, 0, 0, 0, 0};
  if (unit == "kg/m") return {-1, 1, 0, 0, 0, 0, 0};
  if (unit == "kg/m^3") return {-3, 1, 0, 0, 0, 0, 0};
  if (unit == "J/kg") return {2, 0, -2, 0, 0, 0, 0};
  if (unit == "K") return {0, 0, 0, 0, 1, 0, 0};
  if (unit == "Pa") return {-1, 1, -2, 0, 0, 0, 0};
  if (unit == "s") return {0, 0, 1, 0, 0, 0, 0};
  if (unit == "W/m^3") return {-1, 1, -3, 0, 0, 0, 0};
  if (unit == "Pa*s") return {-1, 1, -1, 0, 0, 0, 0};
  if (unit == "K/m") return {-1, 0, 0, 0, 1, 0, 0};
  if (unit == "K/s") return {0, 0, -1, 0, 1, 0, 0};
  return {0, 0, 0, 0, 0, 0, 0};
}

// Fault injection for tests/reliability: with SOLIDUS_KILLPOINT=N in the environment the
// process kills itself (SIGKILL) at the N-th point it passes: before and after each write of a
// checkpoint writer, and between the parts of a flush. No effect otherwise.
void killpoint(const char*) {
  static const long target = [] {
    const char* v = std::getenv("SOLIDUS_KILLPOINT");
    return v ? std::atol(v) : 0L;
  }();
  static long passed = 0;
  if (target > 0 && ++passed == target) ::raise(SIGKILL);
}

std::string step_path(std::int64_t step) { return "/data/" + std::to_string(step); }

void require_finite(const std::vector<double>& v, const std::string& what) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      throw RunError(what + ": value " + std::to_string(i) + " is not finite; refusing to write it");
}

// Mass per unit of the run's measure: kg in 3D, kg per metre of depth in 2D.
const char* mass_unit(int dimension) { return dimension == 2 ? "kg/m" : "kg"; }

// A dataset in other units (mm, degC) would be read as SI and give a wrong result silently.
// A field in kelvin is an absolute temperature.
void require_not_below_absolute_zero(const Field& f, const std::string& where) {
  if (f.unit != "K") return;
  for (double v : f.values)
    if (v < 0.0) throw InputError(where + "holds " + std::to_string(v) + " K, below absolute zero");
}

void require_unit(const h5::File& f, const std::string& path, const std::string& unit) {
  if (!f.exists(path)) return;  // the read that follows names the missing dataset
  if (!f.has_attr(path, "unit")) throw InputError(f.where(path) + "no 'unit' attribute, expected '" + unit + "'");
  const auto found = f.attr_string(path, "unit");
  if (found != unit) throw InputError(f.where(path) + "unit is '" + found + "', expected '" + unit + "'");
}

// A stage never writes over its input checkpoint (a resume may write over the file it resumes).
// Nor does its XDMF file (written beside it) replace the input or the input's.
void refuse_overwriting_inputs(const fs::path& target, const Header& header) {
  const fs::path xmf = target.string() + ".xmf";
  for (const auto& in : header.inputs) {
    const fs::path in_xmf = in.string() + ".xmf";
    refuse_same_file(target, "the output", {{in, "its input"}, {in_xmf, "its input's XDMF file"}});
    refuse_same_file(xmf, "the output's XDMF file", {{in, "its input"}, {in_xmf, "its input's XDMF file"}});
  }
}

// Every per-particle dataset of a species, in the order written: f(record, component or
// nullptr, values, unit). One list for writing them whole, for reserving them at the full length
// of a run on several processes, and for each process's rows of them.
template <class F>
void for_each_particle_dataset(const particles::ParticleSet& p, int dimension, F&& f) {
  for (const auto& [c, v] : {std::pair{"x", &p.x}, std::pair{"y", &p.y}, std::pair{"z", &p.z}}) f("position", c, *v, "m");
  for (const auto& [c, v] : {std::pair{"x", &p.vx}, std::pair{"y", &p.vy}, std::pair{"z", &p.vz}}) f("velocity", c, *v, "m/s");
  f("mass", nullptr, p.mass, mass_unit(dimension));
  f("density", nullptr, p.density, "kg/m^3");
  f("enthalpy", nullptr, p.enthalpy, "J/kg");
  f("temperature", nullptr, p.temperature, "K");
  f("smoothing_length", nullptr, p.smoothing_length, "m");
  f("kind", nullptr, p.kind, "1");
  f("node_id", nullptr, p.node_id, "1");
  f("id", nullptr, p.id, "1");
  for (const auto& [name, e] : p.extra) f(name.c_str(), nullptr, e.values, e.unit);
}

// A species with openPMD's attributes. `total`: its datasets are reserved at that length for
// the processes of a run to write their rows into (h5::SharedFile), not written from `p`.
void write_particles(h5::File& f, const std::string& base, const particles::ParticleSet& p, int dimension,
                     std::optional<std::int64_t> total = std::nullopt) {
  const std::int64_t n = total.value_or(static_cast<std::int64_t>(p.size()));
  f.ensure_group(base);
  for_each_particle_dataset(p, dimension, [&](const std::string& record, const char* component, const auto& v,
                                              const std::string& unit) {
    using T = typename std::remove_reference_t<decltype(v)>::value_type;
    const std::string path = base + "/" + record + (component ? std::string("/") + component : std::string());
    if (total) f.reserve<T>(path, {n}, unit); else f.write(path, v, {n}, unit);
    f.set_attr(path, "unitSI", 1.0);
    if (component && std::string(component) != "z") return;
    const std::string r = base + "/" + record;
    f.set_attr(r, "unitDimension", unit_dimension(unit));
    f.set_attr(r, "timeOffset", 0.0);
    if (record != "position") return;
    // openPMD requires positionOffset; ours is always zero (constant record components).
    f.ensure_group(base + "/positionOffset");
    for (const char* c : {"x", "y", "z"}) {
      const std::string q = base + "/positionOffset/" + c;
      f.ensure_group(q);
      f.set_attr(q, "value", 0.0);
      f.set_attr(q, "shape", std::vector<double>{double(n)});
      f.set_attr(q, "unitSI", 1.0);
    }
    f.set_attr(base + "/positionOffset", "unitDimension", unit_dimension("m"));
    f.set_attr(base + "/positionOffset", "timeOffset", 0.0);
  });
  std::vector<std::string> extras;
  for (const auto& [name, e] : p.extra) extras.push_back(name);
  f.set_attr(base, "extra_records", extras);
}

// What can refuse a species before anything is written (its lengths; values not finite).
void check_particles(const particles::ParticleSet& p, const std::string& where) {
  p.validate(where);
  for (const auto* v : {&p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.mass, &p.density, &p.enthalpy, &p.temperature,
                        &p.smoothing_length})
    require_finite(*v, where);
  for (const auto& [name, e] : p.extra) require_finite(e.values, where + name + ": ");
}

// A species without its values: what reserving its datasets needs (the extra records' names and units).
particles::ParticleSet outline_of(const particles::ParticleSet& p) {
  particles::ParticleSet o;
  for (const auto& [name, e] : p.extra) o.extra[name].unit = e.unit;
  return o;
}

// A snapshot written into `f`: its particles as write_particles() does with `total`.
void write_snapshot_into(h5::File& f, const Snapshot& s, const std::string& base, int dimension,
                         std::optional<std::int64_t> total) {
  f.remove(base);
  f.ensure_group(base);
  f.set_attr(base, "time", s.time);
  f.set_attr(base, "dt", s.dt);
  f.set_attr(base, "timeUnitSI", 1.0);
  auto write_fields = [&](const std::map<std::string, Field>& fields, const char* kind, const char* count_path) {
    if (fields.empty()) return;
    const auto count = f.shape_of(count_path)[0];
    for (const auto& [name, field] : fields) {
      h5::Shape shape{count};
      if (field.components > 1) shape.push_back(field.components);
      f.write(base + "/mesh/" + kind + "/" + name, field.values, shape, field.unit);
    }
  };
  write_fields(s.nodal, "nodal", "/mesh/nodes");
  write_fields(s.element, "element", "/mesh/tetrahedra");
  for (const auto& [species, p] : s.particles) write_particles(f, base + "/particles/" + species, p, dimension, total);
}

// A solver's state written into `f`; the arrays of `reserved` (names: reals or integers) are
// reserved at `total` for the processes' rows.
struct ReservedArrays {
  std::vector<std::string> reals, integers;
  std::int64_t total = 0;
};
void write_state_into(h5::File& f, const SolverState& st, const std::string& base, const ReservedArrays& reserved) {
  // The same arrays as the last state's, of the same lengths (a stage's state with each
  // snapshot): written in place, so that the file does not grow by a state per snapshot.
  auto keys = [](const auto& m, const std::vector<std::string>& more) {
    std::vector<std::string> k = more;
    for (const auto& [name, v] : m) k.push_back(name);
    std::sort(k.begin(), k.end());
    return k;
  };
  if (f.is_group(base) && f.children(base + "/reals") == keys(st.reals, reserved.reals) &&
      f.children(base + "/integers") == keys(st.integers, reserved.integers) &&
      f.children(base + "/text") == keys(st.text, {})) {
    bool in_place = true;
    for (const auto& [k, v] : st.reals) in_place = in_place && f.overwrite(base + "/reals/" + k, v);
    for (const auto& [k, v] : st.integers) in_place = in_place && f.overwrite(base + "/integers/" + k, v);
    for (const auto& k : reserved.reals) in_place = in_place && f.holds_array<double>(base + "/reals/" + k, reserved.total);
    for (const auto& k : reserved.integers)
      in_place = in_place && f.holds_array<std::int64_t>(base + "/integers/" + k, reserved.total);
    if (in_place) {
      for (const auto& [k, v] : st.text) f.write_strings(base + "/text/" + k, {v});
      return;
    }
  }
  f.remove(base);
  f.ensure_group(base + "/reals");
  f.ensure_group(base + "/integers");
  f.ensure_group(base + "/text");
  for (const auto& [k, v] : st.reals) f.write(base + "/reals/" + k, v, {static_cast<std::int64_t>(v.size())}, "");
  for (const auto& [k, v] : st.integers) f.write(base + "/integers/" + k, v, {static_cast<std::int64_t>(v.size())}, "");
  for (const auto& k : reserved.reals) f.reserve<double>(base + "/reals/" + k, {reserved.total}, "");
  for (const auto& k : reserved.integers) f.reserve<std::int64_t>(base + "/integers/" + k, {reserved.total}, "");
  for (const auto& [k, v] : st.text) f.write_strings(base + "/text/" + k, {v});
}

}  // namespace

std::string to_string(Stage s) { return stage_names[static_cast<int>(s)]; }

Stage stage_from_string(const std::string& s) {
  for (int i = 0; i < 5; ++i)
    if (s == stage_names[i]) return static_cast<Stage>(i);
  throw InputError("unknown stage '" + s + "', expected mesh, heat, seed, sph or pores");
}

// ---------------------------------------------------------------- Series

void Series::add_column(std::string name, std::string unit) {
  if (rows() != 0) throw RunError("series: cannot add column '" + name + "' after rows");
  names.push_back(std::move(name));
  units.push_back(std::move(unit));
  columns.emplace_back();
}

void Series::add_row(const std::vector<double>& row) {
  if (row.size() != columns.size())
    throw RunError("series: row of " + std::to_string(row.size()) + " values for " +
                   std::to_string(columns.size()) + " columns");
  for (std::size_t i = 0; i < row.size(); ++i) columns[i].push_back(row[i]);
}

const std::vector<double>& Series::column(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return columns[i];
  throw InputError("series has no column '" + name + "'");
}

// ---------------------------------------------------------------- writer

CheckpointWriter::CheckpointWriter(AtomicOutput output, std::unique_ptr<h5::File> file)
    : output_(std::move(output)), target_(output_->target()), temporary_(output_->temporary()), file_(std::move(file)) {}

CheckpointWriter::CheckpointWriter(const fs::path& target, const parallel::Communicator& comm)
    : target_(target), temporary_(temporary_path(target)), comm_(comm) {}

fs::path CheckpointWriter::partial_path(const fs::path& target) { return target.string() + ".partial"; }

fs::path CheckpointWriter::temporary_path(const fs::path& target) {
  std::string name(".");  // built piecewise: GCC 12 warns falsely (-Wrestrict) on "." + std::string
  name += target.filename().string();
  name += ".tmp";
  return target.parent_path() / name;
}

// The temporary file of an earlier run to the same target is left over from a run that was
// killed: it is never the resumable copy (that is the .partial), so it goes, unless a live run
// holds it (a writer keeps an flock on its temporary file, lock_temporary()).
AtomicOutput CheckpointWriter::claim(const fs::path& target, bool resuming_its_partial) {
  check_output_path(target, "");
  const fs::path tmp = temporary_path(target);
  if (const int fd = ::open(tmp.c_str(), O_RDONLY | O_CLOEXEC); fd >= 0) {
    const bool busy = ::flock(fd, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK;
    ::close(fd);
    if (busy)
      throw InputError(target.string() + ": another run is writing it now (" + tmp.string() +
                       " is locked); wait for it to end or choose another output");
    std::error_code ec;
    fs::remove(tmp, ec);
  }
  const fs::path partial = partial_path(target);
  if (!resuming_its_partial && fs::exists(partial)) {
    std::string what = "a run that did not finish";
    try {
      const CheckpointReader r(partial);
      const auto steps = r.steps();
      if (!steps.empty()) what += " (snapshots up to step " + std::to_string(steps.back().step) + ")";
    } catch (const InputError&) {
    }
    std::fprintf(stderr, "note: %s, left by %s, is replaced by this run once it writes its first snapshot "
                         "(--resume %s would continue it instead)\n",
                 partial.c_str(), what.c_str(), partial.c_str());
  }
  return AtomicOutput(target, tmp);
}

CheckpointWriter::CheckpointWriter(const fs::path& target, const Header& header)
    : output_(claim(target, false)), target_(output_->target()), temporary_(output_->temporary()),
      dimension_(header.dimension) {
  refuse_overwriting_inputs(target, header);
  try {
    file_ = std::make_unique<h5::File>(h5::File::create(temporary_, false));
  } catch (const RunError&) {  // named by the target: the temporary file's name means nothing to the user
    throw RunError(target.string() + ": cannot create a file in its directory");
  }
  lock_temporary();
  write_header(header);
}

std::unique_ptr<CheckpointWriter> CheckpointWriter::append(const fs::path& existing,
                                                          const fs::path& target,
                                                          const Header& header) {
  {
    CheckpointReader check(existing, {header.stage});
    if (check.tool() != header.tool)
      throw InputError(existing.string() + ": written by " + check.tool() + ", cannot be continued by " + header.tool);
    // What is copied becomes part of the output: it must pass the checks any input does
    // (reading it costs about what the copy below does).
    const auto steps = check.steps();
    if (steps.empty()) throw InputError(check.file().where("/data") + "no snapshots to continue from");
    if (check.has_mesh()) check.read_mesh();
    for (const auto& s : steps) check.read_snapshot(s.step);
    for (const auto& name : check.series_names()) check.read_series(name);
  }
  refuse_overwriting_inputs(target, header);
  std::error_code ec;
  const bool its_partial = fs::exists(partial_path(target)) && fs::equivalent(existing, partial_path(target), ec);
  AtomicOutput out = claim(target, its_partial);
  // The copy: `existing` (the .partial too) stays as it is until this run's first flush.
  std::error_code copy_error;
  fs::copy_file(existing, out.temporary(), fs::copy_options::overwrite_existing, copy_error);
  if (copy_error)
    throw RunError(target.string() + ": cannot write checkpoint (" + copy_error.message() +
                   "); nothing was written in its place");
  auto file = std::make_unique<h5::File>(h5::File::open_rw(out.temporary(), false));
  std::unique_ptr<CheckpointWriter> w(new CheckpointWriter(std::move(out), std::move(file)));
  w->lock_temporary();
  w->dimension_ = header.dimension;
  w->file_->set_attr("/", "config", header.config);
  w->file_->set_attr("/", "status", std::string("incomplete"));
  return w;
}

CheckpointWriter::~CheckpointWriter() {
  // AtomicOutput then removes the uncommitted temporary file (the .partial, if any, stays: it
  // holds everything up to the last flush); a close that fails here has nothing left to save.
  try {
    if (file_) file_->close();
  } catch (const std::exception&) {
  }
  unlock_temporary();
}

// The writer's own flock on its temporary file, which claim() tests: libhdf5's would make a
// reader's shared lock on the .partial (solidus-info, h5py) stop the writer from reopening that
// file once the names are swapped, so the writer's files are opened without it.
void CheckpointWriter::lock_temporary() {
  unlock_temporary();
  lock_fd_ = ::open(temporary_.c_str(), O_RDONLY | O_CLOEXEC);
  if (lock_fd_ >= 0) ::flock(lock_fd_, LOCK_EX | LOCK_NB);
}

void CheckpointWriter::unlock_temporary() {
  if (lock_fd_ >= 0) ::close(lock_fd_);
  lock_fd_ = -1;
}

h5::File& CheckpointWriter::file() {
  if (!leads()) throw RunError(target().string() + ": written to directly by a process other than 0 (a bug)");
  if (has_partial_) throw RunError(target().string() + ": written to directly after a flush (a bug)");
  return *file_;
}

void CheckpointWriter::fail() { throw RunError(failure()); }

std::string CheckpointWriter::failure() {
  if (failed_.empty()) {
    const fs::path partial = partial_path(target());
    failed_ = target().string() + ": cannot write checkpoint (disk full or file-size limit?); ";
    if (has_partial_)
      failed_ += partial.string() + " keeps the snapshots up to step " + std::to_string(partial_last_step_) +
                 " (continue with --resume " + partial.string() + ")";
    else
      failed_ += "nothing was written in its place";
  }
  return failed_;
}

void CheckpointWriter::apply(Op op) {
  if (!failed_.empty()) throw RunError(failed_);
  if (!leads()) return;  // process 0's
  killpoint("before a write");
  try {
    op(*file_);
  } catch (const RunError&) {  // what libhdf5 could not write, in the temporary file
    fail();
  }
  killpoint("after a write");
  if (has_partial_) since_flush_.push_back({std::move(op), nullptr});
}

// ---- several processes, one file

void CheckpointWriter::share_with(const parallel::Communicator& comm) {
  if (comm.rank() != 0) throw RunError(target().string() + ": shared from a process other than 0 (a bug)");
  comm_ = comm;
}

std::unique_ptr<CheckpointWriter> CheckpointWriter::follower(const fs::path& target, const parallel::Communicator& comm) {
  if (comm.rank() == 0) throw RunError(target.string() + ": a follower on process 0 (a bug)");
  return std::unique_ptr<CheckpointWriter>(new CheckpointWriter(target, comm));
}

void CheckpointWriter::agree(const std::string& error, bool sticky) {
  if (comm_.alone()) {
    if (!error.empty()) throw RunError(error);
    return;
  }
  const auto failed = comm_.all_gather({error.empty() ? 0 : 1});
  const auto first = std::find(failed.begin(), failed.end(), 1);
  if (first == failed.end()) return;
  const std::vector<char> text = comm_.broadcast(std::vector<char>(error.begin(), error.end()), int(first - failed.begin()));
  const std::string message(text.begin(), text.end());
  if (sticky) failed_ = message;
  throw RunError(message);
}

void CheckpointWriter::write_rows(const RowsToWrite& rows) {
  // Process 0 closes its view of the file, every process opens it through MPI-IO and writes its
  // rows, and process 0 opens it again: libhdf5 opens a file once per process, with one driver.
  std::string error;
  if (leads()) {
    try {
      file_->close();
    } catch (const RunError&) {
      error = failure();
    }
    file_.reset();
  }
  agree(error, true);
  try {
    h5::SharedFile shared(temporary_);
    for (const auto& [path, values] : rows.datasets)
      std::visit([&, &path = path](const auto& v) { shared.write_rows(path, v, rows.offset); }, values);
    shared.close();
  } catch (const RunError& e) {
    error = leads() ? failure() : std::string(e.what());
  }
  if (leads() && error.empty()) {
    try {
      file_ = std::make_unique<h5::File>(h5::File::open_rw(temporary_, false));
    } catch (const std::exception&) {
      error = failure();
    }
  }
  agree(error, true);
}

void CheckpointWriter::apply_shared(Op layout, std::shared_ptr<const RowsToWrite> rows) {
  if (!failed_.empty()) throw RunError(failed_);
  std::string error;
  if (leads()) {
    try {
      layout(*file_);
    } catch (const RunError&) {  // what libhdf5 could not write, in the temporary file
      error = failure();
    }
  }
  agree(error, true);
  write_rows(*rows);
  if (has_partial_) since_flush_.push_back({leads() ? std::move(layout) : Op(), std::move(rows)});
}

void CheckpointWriter::write_snapshot(const Snapshot& s, const Rows& rows) {
  if (comm_.alone()) {  // the rows are all the particles
    for (const auto& [species, p] : s.particles)
      if (rows.offset != 0 || std::int64_t(p.size()) != rows.total)
        throw RunError(target().string() + ": rows " + std::to_string(rows.offset) + " of " + std::to_string(rows.total) +
                       " of species " + species + " on one process (a bug)");
    write_snapshot(s);
    return;
  }
  const std::string base = step_path(s.step);
  std::string error;
  try {
    check_snapshot(s);
  } catch (const std::exception& e) {  // InputError (lengths, kinds) or RunError (values)
    error = e.what();
  }
  agree(error, false);
  auto mine = std::make_shared<RowsToWrite>();
  mine->offset = rows.offset;
  for (const auto& [name, p] : s.particles) {
    const std::string species = base + "/particles/" + name + "/";  // (clang 14 captures no structured binding)
    for_each_particle_dataset(p, dimension_, [&](const std::string& record, const char* component, const auto& v,
                                                 const std::string&) {
      mine->datasets.emplace_back(species + record +
                                      (component ? std::string("/") + component : std::string()),
                                  v);
    });
  }
  Op layout;
  if (leads()) {
    Snapshot outline = s;  // what process 0 lays out: its rows' values are not needed for that
    for (auto& [species, p] : outline.particles) p = outline_of(p);
    layout = [outline, base, dimension = dimension_, total = rows.total](h5::File& f) {
      write_snapshot_into(f, outline, base, dimension, total);
    };
  }
  apply_shared(std::move(layout), std::move(mine));
  last_step_ = s.step;
}

void CheckpointWriter::write_state(const std::string& solver, const SolverState& st, const SolverState& per_particle,
                                   const Rows& rows) {
  for (const auto& [k, v] : per_particle.reals)
    if (st.reals.count(k)) throw RunError(target().string() + ": /state/" + solver + "/reals/" + k + " given twice (a bug)");
  for (const auto& [k, v] : per_particle.integers)
    if (st.integers.count(k))
      throw RunError(target().string() + ": /state/" + solver + "/integers/" + k + " given twice (a bug)");
  if (comm_.alone()) {
    SolverState all = st;
    all.reals.insert(per_particle.reals.begin(), per_particle.reals.end());
    all.integers.insert(per_particle.integers.begin(), per_particle.integers.end());
    write_state(solver, all);
    return;
  }
  const std::string base = "/state/" + solver;
  std::string error;
  try {
    for (const auto& [k, v] : per_particle.reals) require_finite(v, target().string() + ": " + base + "/reals/" + k + ": ");
    if (leads())
      for (const auto& [k, v] : st.reals) require_finite(v, target().string() + ": " + base + "/reals/" + k + ": ");
  } catch (const RunError& e) {
    error = e.what();
  }
  agree(error, false);
  auto mine = std::make_shared<RowsToWrite>();
  mine->offset = rows.offset;
  ReservedArrays reserved;
  reserved.total = rows.total;
  for (const auto& [k, v] : per_particle.reals) {
    mine->datasets.emplace_back(base + "/reals/" + k, v);
    reserved.reals.push_back(k);
  }
  for (const auto& [k, v] : per_particle.integers) {
    mine->datasets.emplace_back(base + "/integers/" + k, v);
    reserved.integers.push_back(k);
  }
  Op layout;
  if (leads()) layout = [st, base, reserved](h5::File& f) { write_state_into(f, st, base, reserved); };
  apply_shared(std::move(layout), std::move(mine));
}

void CheckpointWriter::write_header(const Header& h) {
  h5::File& f = *file_;
  f.set_attr("/", "schema", std::string(schema_name));
  f.set_attr("/", "schema_version", schema_version);
  f.set_attr("/", "stage", to_string(h.stage));
  f.set_attr("/", "tool", h.tool);
  f.set_attr("/", "tool_version", version());
  f.set_attr("/", "source_revision", source_revision());
  f.set_attr("/", "config", h.config);
  f.set_attr("/", "status", std::string("incomplete"));
  f.set_attr("/", "dimension", std::int64_t{h.dimension});
  // openPMD 1.1 base standard attributes (particles only; the FE mesh lives beside /data).
  f.set_attr("/", "openPMD", std::string("1.1.0"));
  f.set_attr("/", "openPMDextension", std::int64_t{0});
  f.set_attr("/", "basePath", std::string("/data/%T/"));
  f.set_attr("/", "particlesPath", std::string("particles/"));
  f.set_attr("/", "iterationEncoding", std::string("groupBased"));
  f.set_attr("/", "iterationFormat", std::string("/data/%T/"));
  f.set_attr("/", "software", std::string("Solidus ") + h.tool);
  f.set_attr("/", "softwareVersion", version());

  // Provenance: each input's own chain, then the input itself.
  std::vector<ProvenanceEntry> chain;
  for (const auto& in : h.inputs) {
    CheckpointReader r(in);
    for (auto& e : r.provenance())
      if (std::none_of(chain.begin(), chain.end(), [&](const auto& c) { return c.sha256 == e.sha256; }))
        chain.push_back(e);
    chain.push_back({to_string(r.stage()), r.tool(), r.tool_version(), r.source_revision(),
                     in.string(), sha256_of_file(in), r.config()});
  }
  f.ensure_group("/provenance");
  std::vector<std::string> cols[7];
  for (const auto& e : chain) {
    cols[0].push_back(e.stage); cols[1].push_back(e.tool); cols[2].push_back(e.tool_version);
    cols[3].push_back(e.source_revision); cols[4].push_back(e.path); cols[5].push_back(e.sha256);
    cols[6].push_back(e.config);
  }
  const char* names[] = {"stage", "tool", "tool_version", "source_revision", "path", "sha256", "config"};
  for (int i = 0; i < 7; ++i) f.write_strings(std::string("/provenance/") + names[i], cols[i]);
}

void CheckpointWriter::write_mesh(const mesh::TetMesh& m) {
  if (!leads()) return;
  m.validate(target().string() + ": mesh");
  std::vector<double> xyz;
  xyz.reserve(3 * m.nodes.size());
  for (const auto& p : m.nodes) { xyz.push_back(p.x()); xyz.push_back(p.y()); xyz.push_back(p.z()); }
  require_finite(xyz, target().string() + ": /mesh/nodes: ");
  apply([m, xyz = std::move(xyz)](h5::File& f) {
    f.write("/mesh/nodes", xyz, {static_cast<std::int64_t>(m.nodes.size()), 3}, "m");
    std::vector<std::int32_t> tets;
    tets.reserve(4 * m.tets.size());
    for (const auto& t : m.tets) tets.insert(tets.end(), t.begin(), t.end());
    f.write("/mesh/tetrahedra", tets, {static_cast<std::int64_t>(m.tets.size()), 4});
    if (!m.tet_regions.empty()) {
      f.write("/mesh/tet_regions", std::vector<std::int32_t>(m.tet_regions), {static_cast<std::int64_t>(m.tet_regions.size())});
      f.write_strings("/mesh/region_names", m.region_names);
    }
    std::vector<std::int32_t> faces;
    faces.reserve(3 * m.faces.size());
    for (const auto& t : m.faces) faces.insert(faces.end(), t.begin(), t.end());
    f.write("/mesh/boundary/faces", faces, {static_cast<std::int64_t>(m.faces.size()), 3});
    f.write("/mesh/boundary/face_tags", std::vector<std::int32_t>(m.face_tags), {static_cast<std::int64_t>(m.face_tags.size())});
    f.write_strings("/mesh/boundary/tag_names", m.tag_names);
    f.ensure_group("/mesh/node_sets");
    for (const auto& [name, set] : m.node_sets)
      f.write("/mesh/node_sets/" + name, std::vector<std::int32_t>(set), {static_cast<std::int64_t>(set.size())});
  });
}

void CheckpointWriter::check_snapshot(const Snapshot& s) const {
  // Everything that can refuse the snapshot does so before anything is written: a failure
  // inside apply() is one of writing.
  const std::string where = target().string() + ": " + step_path(s.step);
  auto check_fields = [&](const std::map<std::string, Field>& fields, const char* kind, const char* count_path) {
    if (fields.empty()) return;
    if (!file_ || !file_->exists(count_path))
      throw RunError(where + ": " + std::string(kind) + " fields need the mesh written first");
    const auto count = file_->shape_of(count_path)[0];
    for (const auto& [name, field] : fields) {
      const std::string p = where + "/mesh/" + kind + "/" + name + ": ";
      if (field.components < 1 || static_cast<std::int64_t>(field.values.size()) != count * field.components)
        throw RunError(p + std::to_string(field.values.size()) + " values, expected " + std::to_string(count) + " x " +
                       std::to_string(field.components));
      require_finite(field.values, p);
    }
  };
  check_fields(s.nodal, "nodal", "/mesh/nodes");
  check_fields(s.element, "element", "/mesh/tetrahedra");
  for (const auto& [species, p] : s.particles) check_particles(p, where + "/particles/" + species + ": ");
}

void CheckpointWriter::write_snapshot(const Snapshot& s) {
  if (!leads()) return;
  check_snapshot(s);
  apply([s, base = step_path(s.step), dimension = dimension_](h5::File& f) {
    write_snapshot_into(f, s, base, dimension, std::nullopt);
  });
  last_step_ = s.step;
}

void CheckpointWriter::write_series(const std::string& name, const Series& s) {
  const std::string base = "/series/" + name;
  if (s.units.size() != s.names.size() || s.columns.size() != s.names.size())
    throw RunError(target().string() + ": " + base + ": names, units and columns differ in number");
  for (std::size_t i = 0; i < s.names.size(); ++i)
    if (s.columns[i].size() != s.rows()) throw RunError(target().string() + ": " + base + ": columns of unequal length");
  // The stages' series only grow: a series this writer wrote before, with the same columns, at
  // least as many rows and the same last row as then (bitwise, NaN included), is taken to start
  // with the rows written then, and only the new rows are added (rewritten whole with each
  // snapshot, a long run's series made the file grow by it per snapshot, docs/reliability.md).
  std::size_t kept = 0;
  const auto row = [&](std::size_t r) {
    std::vector<double> v;
    for (const auto& c : s.columns) v.push_back(c[r]);
    return v;
  };
  if (const auto it = written_series_.find(name); it != written_series_.end()) {
    const WrittenSeries& w = it->second;
    if (w.names == s.names && w.units == s.units && w.rows > 0 && w.rows <= s.rows()) {
      const std::vector<double> then = row(w.rows - 1);
      if (std::memcmp(then.data(), w.last_row.data(), then.size() * sizeof(double)) == 0) kept = w.rows;
    }
  }
  apply([s, base, kept](h5::File& f) {
    if (kept == 0) f.remove(base);
    f.ensure_group(base);
    for (std::size_t i = 0; i < s.names.size(); ++i) f.write_growing(base + "/" + s.names[i], s.columns[i], kept, s.units[i]);
    f.set_attr(base, "columns", s.names);
  });
  written_series_[name] = {s.names, s.units, s.rows(), s.rows() > 0 ? row(s.rows() - 1) : std::vector<double>{}};
}

void CheckpointWriter::write_state(const std::string& solver, const SolverState& st) {
  const std::string base = "/state/" + solver;
  for (const auto& [k, v] : st.reals) require_finite(v, target().string() + ": " + base + "/reals/" + k + ": ");
  apply([st, base](h5::File& f) { write_state_into(f, st, base, {}); });
}

void CheckpointWriter::remove(const std::string& object) {
  apply([object](h5::File& f) { f.remove(object); });
}

void CheckpointWriter::set_status(const std::string& status) {
  apply([status](h5::File& f) { f.set_attr("/", "status", status); });
}

void CheckpointWriter::flush() {
  if (!failed_.empty()) throw RunError(failed_);
  const fs::path tmp = temporary_, partial = partial_path(target());
  bool swapped = false;  // else the .partial is a copy of this file: the older one has nothing to catch up
  std::string error;
  if (leads()) {
    try {
      file_->flush();
      file_->close();
      file_.reset();
      unlock_temporary();  // from here its name is the .partial's, which readers may open
      killpoint("flush: closed");
      if (has_partial_) {
        // The two names swap in one rename: the .partial is this file from then on.
        swapped = ::renameat2(AT_FDCWD, tmp.c_str(), AT_FDCWD, partial.c_str(), RENAME_EXCHANGE) == 0;
        if (!swapped && errno != EINVAL && errno != ENOSYS && errno != EOPNOTSUPP) throw RunError("rename");
      }
      if (!swapped) {  // the first flush, or a file system without RENAME_EXCHANGE: a copy
        std::error_code ec;
        fs::rename(tmp, partial, ec);
        if (ec) throw RunError("rename");
        killpoint("flush: renamed");
        fs::copy_file(partial, tmp, fs::copy_options::overwrite_existing, ec);
        if (ec) throw RunError("copy");
      }
      killpoint("flush: swapped");
      partial_last_step_ = last_step_;
      file_ = std::make_unique<h5::File>(h5::File::open_rw(tmp, false));
      lock_temporary();
    } catch (const std::exception&) {  // InputError, RunError, filesystem_error: the .partial is as it was
      error = failure();
    }
  }
  agree(error, true);
  if (!comm_.alone()) swapped = comm_.broadcast(std::vector<char>{char(swapped ? 1 : 0)})[0] != 0;
  has_partial_ = true;
  if (!swapped) since_flush_.clear();
  // The older file catches up (the .partial is not touched again before the next flush): process
  // 0's writes, and every process's rows of them.
  for (const Pending& p : since_flush_) {
    if (leads() && p.op) {
      try {
        p.op(*file_);
      } catch (const std::exception&) {
        error = failure();
      }
    }
    if (p.rows) {
      agree(error, true);
      write_rows(*p.rows);
    }
  }
  agree(error, true);
  since_flush_.clear();
  if (leads()) killpoint("flush: caught up");
}

void CheckpointWriter::commit() {
  if (!failed_.empty()) throw RunError(failed_);
  if (!leads()) return;  // process 0's
  if (file_->attr_string("/", "status") == "incomplete") set_status("complete");
  const std::string xmf = xdmf_for(*file_, target().filename().string());
  try {
    file_->flush();
    file_->close();
  } catch (const RunError&) {  // nothing is renamed: the target keeps what it held
    fail();
  }
  unlock_temporary();  // the file becomes the target, which readers open with libhdf5's flock
  output_->commit();
  // The .partial (this run's, or the one it resumed, or a stale one) is superseded.
  std::error_code ec;
  fs::remove(partial_path(target()), ec);
  write_text_atomically(fs::path(target().string() + ".xmf"), xmf);
}

// ---------------------------------------------------------------- reader

CheckpointReader::CheckpointReader(const fs::path& path, const std::set<Stage>& accepted)
    : file_(h5::File::open_read(path)) {
  const auto where = path.string() + ": ";
  if (!file_.has_attr("/", "schema"))
    throw InputError(where + "not a Solidus checkpoint (no 'schema' attribute at the root)");
  const auto schema = file_.attr_string("/", "schema");
  if (schema != schema_name)
    throw InputError(where + "schema is '" + schema + "', expected '" + schema_name + "'");
  if (!file_.has_attr("/", "schema_version"))
    throw InputError(where + "no 'schema_version' attribute at the root");
  const auto v = file_.attr_int("/", "schema_version");
  if (v != schema_version)
    throw InputError(where + "schema version " + std::to_string(v) + ", this build reads version " +
                     std::to_string(schema_version));
  for (const char* a : {"stage", "tool", "tool_version", "source_revision", "config", "status"})
    if (!file_.has_attr("/", a)) throw InputError(where + "missing root attribute '" + a + "'");
  try {
    stage_ = stage_from_string(file_.attr_string("/", "stage"));
  } catch (const InputError& e) {
    throw InputError(where + "root attribute 'stage': " + e.what());
  }
  if (file_.has_attr("/", "dimension")) {
    const auto d = file_.attr_int("/", "dimension");
    if (d != 2 && d != 3) throw InputError(where + "root attribute 'dimension' is " + std::to_string(d) + ", expected 2 or 3");
    dimension_ = int(d);
  }
  if (!accepted.empty() && !accepted.count(stage_)) {
    std::string names;
    for (Stage s : accepted) names += (names.empty() ? "" : " or ") + to_string(s);
    throw InputError(where + "is a '" + to_string(stage_) + "' checkpoint, expected " + names);
  }
}

std::string CheckpointReader::tool() const { return file_.attr_string("/", "tool"); }
std::string CheckpointReader::tool_version() const { return file_.attr_string("/", "tool_version"); }
std::string CheckpointReader::source_revision() const { return file_.attr_string("/", "source_revision"); }
std::string CheckpointReader::config() const { return file_.attr_string("/", "config"); }
std::string CheckpointReader::status() const { return file_.attr_string("/", "status"); }

void CheckpointReader::require_complete() const {
  const std::string s = status();
  if (s != "complete")
    throw InputError(file_.path().string() + ": status '" + s + "', expected a complete " + to_string(stage_) +
                     " checkpoint (the run that wrote it did not finish; --resume it, or run it again)");
}

std::vector<ProvenanceEntry> CheckpointReader::provenance() const {
  std::vector<ProvenanceEntry> out;
  if (!file_.exists("/provenance/sha256")) return out;
  const char* names[] = {"stage", "tool", "tool_version", "source_revision", "path", "sha256", "config"};
  std::vector<std::string> cols[7];
  for (int i = 0; i < 7; ++i) cols[i] = file_.read_strings(std::string("/provenance/") + names[i]);
  for (int i = 1; i < 7; ++i)
    if (cols[i].size() != cols[0].size())
      throw InputError(file_.where("/provenance") + "columns of unequal length");
  for (std::size_t r = 0; r < cols[0].size(); ++r)
    out.push_back({cols[0][r], cols[1][r], cols[2][r], cols[3][r], cols[4][r], cols[5][r], cols[6][r]});
  return out;
}

bool CheckpointReader::has_mesh() const { return file_.exists("/mesh/nodes"); }

mesh::TetMesh CheckpointReader::read_mesh() const {
  if (!has_mesh()) throw InputError(file_.where("/mesh") + "missing group (this checkpoint has no mesh)");
  mesh::TetMesh m;
  h5::Shape s;
  const auto xyz = file_.read_doubles("/mesh/nodes", {h5::any, 3}, &s);
  require_unit(file_, "/mesh/nodes", "m");
  m.nodes.resize(static_cast<std::size_t>(s[0]));
  for (std::size_t i = 0; i < m.nodes.size(); ++i) m.nodes[i] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
  const auto tets = file_.read_int32("/mesh/tetrahedra", {h5::any, 4}, &s);
  m.tets.resize(static_cast<std::size_t>(s[0]));
  for (std::size_t i = 0; i < m.tets.size(); ++i)
    for (int k = 0; k < 4; ++k) m.tets[i][k] = tets[4 * i + k];
  if (file_.exists("/mesh/tet_regions")) {
    m.tet_regions = file_.read_int32("/mesh/tet_regions", {static_cast<std::int64_t>(m.tets.size())});
    m.region_names = file_.read_strings("/mesh/region_names");
  }
  const auto faces = file_.read_int32("/mesh/boundary/faces", {h5::any, 3}, &s);
  m.faces.resize(static_cast<std::size_t>(s[0]));
  for (std::size_t i = 0; i < m.faces.size(); ++i)
    for (int k = 0; k < 3; ++k) m.faces[i][k] = faces[3 * i + k];
  m.face_tags = file_.read_int32("/mesh/boundary/face_tags", {static_cast<std::int64_t>(m.faces.size())});
  m.tag_names = file_.read_strings("/mesh/boundary/tag_names");
  for (const auto& name : file_.children("/mesh/node_sets"))
    m.node_sets[name] = file_.read_int32("/mesh/node_sets/" + name, {h5::any});
  m.validate(file_.path().string() + ": /mesh");
  node_count_ = m.nodes.size();
  tet_count_ = m.tets.size();
  return m;
}

std::vector<StepInfo> CheckpointReader::steps() const {
  std::vector<StepInfo> out;
  for (const auto& name : file_.children("/data")) {
    StepInfo si;
    try {
      std::size_t used = 0;
      si.step = std::stoll(name, &used);
      if (used != name.size()) throw std::invalid_argument(name);
    } catch (const std::exception&) {
      throw InputError(file_.where("/data/" + name) + "step group name is not an integer");
    }
    const std::string base = "/data/" + name;
    if (si.step < 0) throw InputError(file_.where(base) + "step number is negative, expected 0 or more");
    si.time = file_.attr_double(base, "time");
    si.dt = file_.attr_double(base, "dt");
    if (!std::isfinite(si.time) || si.time < 0.0 || !std::isfinite(si.dt) || si.dt < 0.0)
      throw InputError(file_.where(base) + "attributes 'time' and 'dt' must be finite and not negative");
    si.nodal = file_.children(base + "/mesh/nodal");
    si.element = file_.children(base + "/mesh/element");
    si.species = file_.children(base + "/particles");
    out.push_back(std::move(si));
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.step < b.step; });
  for (std::size_t k = 1; k < out.size(); ++k)
    if (out[k].time < out[k - 1].time)
      throw InputError(file_.where("/data/" + std::to_string(out[k].step)) + "attribute 'time' is earlier than step " +
                       std::to_string(out[k - 1].step) + "'s: snapshots must go forward in time");
  return out;
}

std::int64_t CheckpointReader::resolve_step(std::int64_t step) const {
  // A step asked by number is looked up directly: reading every snapshot's attributes for it
  // would make a pass over all snapshots (a resume's checks) quadratic in their number.
  if (step >= 0 && file_.is_group(step_path(step))) return step;
  const auto all = steps();
  if (all.empty()) throw InputError(file_.where("/data") + "no snapshots in this checkpoint");
  if (step < 0) return all.back().step;
  for (const auto& s : all)
    if (s.step == step) return step;
  throw InputError(file_.where(step_path(step)) + "no such step (steps " + std::to_string(all.front().step) +
                   ".." + std::to_string(all.back().step) + ")");
}

Field CheckpointReader::read_nodal(std::int64_t step, const std::string& name) const {
  const std::string p = step_path(resolve_step(step)) + "/mesh/nodal/" + name;
  if (!node_count_) node_count_ = static_cast<std::size_t>(file_.shape_of("/mesh/nodes").at(0));
  if (!file_.exists(p)) throw InputError(file_.where(p) + "missing nodal field '" + name + "'");
  Field fld;
  h5::Shape s;
  const auto shape = file_.shape_of(p);
  h5::Shape expected{static_cast<std::int64_t>(*node_count_)};
  if (shape.size() == 2) expected.push_back(h5::any);
  fld.values = file_.read_doubles(p, expected, &s);
  fld.components = s.size() == 2 ? static_cast<int>(s[1]) : 1;
  fld.unit = file_.attr_string(p, "unit");
  require_not_below_absolute_zero(fld, file_.where(p));
  return fld;
}

Snapshot CheckpointReader::read_snapshot(std::int64_t step) const {
  step = resolve_step(step);
  Snapshot snap;
  snap.step = step;
  const std::string base = step_path(step);
  snap.time = file_.attr_double(base, "time");
  snap.dt = file_.attr_double(base, "dt");
  for (const auto& n : file_.children(base + "/mesh/nodal")) snap.nodal[n] = read_nodal(step, n);
  if (!tet_count_ && file_.exists("/mesh/tetrahedra"))
    tet_count_ = static_cast<std::size_t>(file_.shape_of("/mesh/tetrahedra").at(0));
  for (const auto& n : file_.children(base + "/mesh/element")) {
    const std::string p = base + "/mesh/element/" + n;
    Field fld;
    h5::Shape s;
    const auto shape = file_.shape_of(p);
    h5::Shape expected{static_cast<std::int64_t>(tet_count_.value_or(0))};
    if (shape.size() == 2) expected.push_back(h5::any);
    fld.values = file_.read_doubles(p, expected, &s);
    fld.components = s.size() == 2 ? static_cast<int>(s[1]) : 1;
    fld.unit = file_.attr_string(p, "unit");
    require_not_below_absolute_zero(fld, file_.where(p));
    snap.element[n] = std::move(fld);
  }
  for (const auto& sp : file_.children(base + "/particles")) snap.particles[sp] = read_particles(step, sp);
  return snap;
}

particles::ParticleSet CheckpointReader::read_particles(std::int64_t step, const std::string& species) const {
  const std::string base = step_path(resolve_step(step)) + "/particles/" + species;
  if (!file_.exists(base)) throw InputError(file_.where(base) + "missing particle species '" + species + "'");
  auto expect_unit = [&](const std::string& path, const std::string& unit) { require_unit(file_, path, unit); };
  for (const char* c : {"x", "y", "z"}) {
    expect_unit(base + "/position/" + c, "m");
    expect_unit(base + "/velocity/" + c, "m/s");
  }
  expect_unit(base + "/mass", mass_unit(dimension_));
  expect_unit(base + "/density", "kg/m^3");
  expect_unit(base + "/enthalpy", "J/kg");
  expect_unit(base + "/temperature", "K");
  expect_unit(base + "/smoothing_length", "m");
  particles::ParticleSet p;
  h5::Shape s;
  p.x = file_.read_doubles(base + "/position/x", {h5::any}, &s);
  const h5::Shape n{s[0]};
  p.y = file_.read_doubles(base + "/position/y", n);
  p.z = file_.read_doubles(base + "/position/z", n);
  p.vx = file_.read_doubles(base + "/velocity/x", n);
  p.vy = file_.read_doubles(base + "/velocity/y", n);
  p.vz = file_.read_doubles(base + "/velocity/z", n);
  p.mass = file_.read_doubles(base + "/mass", n);
  p.density = file_.read_doubles(base + "/density", n);
  p.enthalpy = file_.read_doubles(base + "/enthalpy", n);
  p.temperature = file_.read_doubles(base + "/temperature", n);
  p.smoothing_length = file_.read_doubles(base + "/smoothing_length", n);
  p.kind = file_.read_int8(base + "/kind", n);
  p.node_id = file_.read_int64(base + "/node_id", n);
  p.id = file_.read_uint64(base + "/id", n);
  if (file_.has_attr(base, "extra_records"))
    for (const auto& name : file_.attr_strings(base, "extra_records")) {
      auto& e = p.extra[name];
      e.values = file_.read_doubles(base + "/" + name, n);
      e.unit = file_.attr_string(base + "/" + name, "unit");
    }
  p.validate_values(file_.where(base), has_mesh() ? file_.shape_of("/mesh/nodes").at(0) : -1);
  return p;
}

std::vector<std::string> CheckpointReader::series_names() const { return file_.children("/series"); }

Series CheckpointReader::read_series(const std::string& name) const {
  const std::string base = "/series/" + name;
  if (!file_.is_group(base)) throw InputError(file_.where(base) + "missing series '" + name + "'");
  Series s;
  const auto cols = file_.attr_strings(base, "columns");
  std::int64_t rows = h5::any;
  for (const auto& c : cols) {
    h5::Shape shape;
    // Series may hold NaN for "not measured" (documented in docs/checkpoint-format.md).
    auto v = file_.read_doubles(base + "/" + c, {rows}, &shape, /*allow_nonfinite=*/true);
    rows = shape[0];
    s.names.push_back(c);
    s.units.push_back(file_.attr_string(base + "/" + c, "unit"));
    s.columns.push_back(std::move(v));
  }
  return s;
}

bool CheckpointReader::has_state(const std::string& solver) const { return file_.is_group("/state/" + solver); }

SolverState CheckpointReader::read_state(const std::string& solver) const {
  const std::string base = "/state/" + solver;
  if (!has_state(solver)) throw InputError(file_.where(base) + "missing solver state '" + solver + "'");
  SolverState st;
  for (const auto& k : file_.children(base + "/reals")) st.reals[k] = file_.read_doubles(base + "/reals/" + k, {h5::any});
  for (const auto& k : file_.children(base + "/integers")) st.integers[k] = file_.read_int64(base + "/integers/" + k, {h5::any});
  for (const auto& k : file_.children(base + "/text")) {
    auto v = file_.read_strings(base + "/text/" + k);
    st.text[k] = v.empty() ? "" : v.front();
  }
  return st;
}

}  // namespace solidus::io
