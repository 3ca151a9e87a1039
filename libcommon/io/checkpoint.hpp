#pragma once
// The Solidus checkpoint: one HDF5 file per stage output, specified in docs/checkpoint-format.md.
//
//   /                      attrs: schema, schema_version, stage, tool, tool_version,
//                                 source_revision, config (resolved options, INI text), status,
//                                 openPMD attrs (openPMD, basePath, particlesPath, ...)
//   /provenance/           one row per ancestor stage, oldest first (stage, tool, tool_version,
//                          source_revision, path, sha256, config): the chain back to the mesh
//   /mesh/                 nodes (N,3) m, tetrahedra (M,4), tet_regions, region_names,
//                          boundary/faces (F,3), boundary/face_tags (F), boundary/tag_names,
//                          node_sets/<name>
//   /data/<step>/          attrs time, dt (s); openPMD iteration
//       mesh/nodal/<f>     nodal field (N) or (N,c), attr unit
//       mesh/element/<f>   element field (M) or (M,c), attr unit
//       particles/<sp>/    openPMD species: position/{x,y,z}, velocity/{x,y,z}, mass, density,
//                          enthalpy, temperature, smoothing_length, kind, node_id, id, extras
//   /series/<name>/        a table: one 1-D dataset per column (attr unit), attr columns
//   /state/<solver>/       everything a solver needs to resume bit-exactly
//
// An XDMF file (<target>.xmf) is written beside each checkpoint on commit().
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <variant>
#include <vector>

#include "core/atomic_output.hpp"
#include "io/h5.hpp"
#include "mesh/tet_mesh.hpp"
#include "parallel/communicator.hpp"
#include "particles/particle_set.hpp"

namespace solidus::io {

inline constexpr const char* schema_name = "solidus-checkpoint";
inline constexpr std::int64_t schema_version = 1;

enum class Stage { mesh, heat, seed, sph, pores };
std::string to_string(Stage s);
Stage stage_from_string(const std::string& s);  // InputError on an unknown name

struct ProvenanceEntry {
  std::string stage, tool, tool_version, source_revision, path, sha256, config;
};

// What a writing tool says about itself; provenance is derived from `inputs`.
struct Header {
  Stage stage = Stage::mesh;
  std::string tool;                         // e.g. "solidus-heat"
  std::string config;                       // complete resolved configuration (CLI11 INI text)
  std::vector<std::filesystem::path> inputs;  // input checkpoints read by the stage
  // 2 for a run in the x-y plane (SPH scenes): its particle masses are per metre of depth.
  int dimension = 3;
};

// A nodal or element field: `components` values per entity, row-major.
struct Field {
  std::string unit;
  std::vector<double> values;
  int components = 1;
};

// One time step's content. Any part may be empty.
struct Snapshot {
  std::int64_t step = 0;
  double time = 0.0;  // s
  double dt = 0.0;    // s
  std::map<std::string, Field> nodal;    // length node_count * components
  std::map<std::string, Field> element;  // length tet_count * components
  std::map<std::string, particles::ParticleSet> particles;  // by species name
};

// A table of equal-length columns (probe temperatures, energy balance...).
struct Series {
  std::vector<std::string> names;
  std::vector<std::string> units;
  std::vector<std::vector<double>> columns;

  void add_column(std::string name, std::string unit);
  // Appends a row; `row.size()` must equal the number of columns.
  void add_row(const std::vector<double>& row);
  std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
  const std::vector<double>& column(const std::string& name) const;  // InputError if absent
};

// Solver state for bit-exact resume: arrays of doubles / integers and text, by name.
struct SolverState {
  std::map<std::string, std::vector<double>> reals;
  std::map<std::string, std::vector<std::int64_t>> integers;
  std::map<std::string, std::string> text;
};

// The rows of a snapshot's particles and of a state's per-particle arrays that one process of a
// run holds when several write one checkpoint (solidus-sph under mpirun): [offset, offset + its
// count) of `total`, in id order.
struct Rows {
  std::int64_t offset = 0, total = 0;
};

// Writes a checkpoint to a temporary file beside `target`, ".<name>.tmp"; nothing appears at
// `target` until commit(). Destroying an uncommitted writer removes the temporary file.
//
// A long run (solidus-heat, solidus-sph) calls flush() after each snapshot. The first flush()
// renames the temporary file to "<target>.partial" and goes on in a copy of it; every later
// one closes the temporary file and swaps the two names (one rename, atomic), then applies
// what the last flush brought to the older file, now the temporary one. So "<target>.partial"
// is always a closed, complete HDF5 file as of the last flush, whatever happens to the process
// (SIGKILL, a full disk) while it writes: a checkpoint of status "incomplete" that --resume
// continues. commit() removes it. A write that fails (a full disk, a file-size limit) makes
// every later call fail with the same one-line message, which names what the .partial keeps.
class CheckpointWriter {
 public:
  CheckpointWriter(const std::filesystem::path& target, const Header& header);
  // Continues an unfinished or finished checkpoint (resume): its content is copied to the
  // temporary file, which is then appended to. Stage and tool must match the header.
  // `existing` may be the target's own .partial.
  static std::unique_ptr<CheckpointWriter> append(const std::filesystem::path& existing,
                                                  const std::filesystem::path& target,
                                                  const Header& header);
  ~CheckpointWriter();

  // "<target>.partial" and ".<target's name>.tmp" beside the target.
  static std::filesystem::path partial_path(const std::filesystem::path& target);
  static std::filesystem::path temporary_path(const std::filesystem::path& target);

  void write_mesh(const mesh::TetMesh& mesh);
  void write_snapshot(const Snapshot& snapshot);
  void write_series(const std::string& name, const Series& series);  // replaces an existing one
  void write_state(const std::string& solver, const SolverState& state);  // replaces
  void remove(const std::string& object);  // a group or dataset; nothing if absent
  // "complete" by default; a solver that stopped itself sets e.g. "stopped: density runaway at step 1200".
  void set_status(const std::string& status);
  // Makes what was written so far the content of "<target>.partial" (above).
  void flush();
  // Writes the XDMF, closes, fsyncs and renames both files into place; removes the .partial.
  void commit();

  // ---- Several processes, one file (solidus-sph under mpirun, the MPI build). Process 0's
  // writer lays the file out as on one process, with each per-particle dataset at its full
  // length; then every process writes its own rows into it, at once, through parallel HDF5
  // (MPI-IO, h5::SharedFile). The file holds what a process alone writes (h5diff-equal), so
  // every later stage reads it unchanged.
  //
  // Makes this writer process 0's of `comm`: from here the two calls below and flush() are
  // collective (each process of `comm` makes them, in the same order); the others are process
  // 0's alone.
  void share_with(const parallel::Communicator& comm);
  // The writer of a process other than 0 of `comm`, for the file process 0's writer of `target`
  // writes: it makes the collective calls; every other call does nothing.
  static std::unique_ptr<CheckpointWriter> follower(const std::filesystem::path& target,
                                                    const parallel::Communicator& comm);
  // `s`'s particles (every species) are this process's `rows` of the snapshot's; the rest of `s`
  // is process 0's. RunError on every process when one refuses its rows or a write fails.
  void write_snapshot(const Snapshot& s, const Rows& rows);
  // `per_particle`'s arrays are this process's `rows` of the state's (names apart from
  // `state`'s, whose arrays are process 0's).
  void write_state(const std::string& solver, const SolverState& state, const SolverState& per_particle,
                   const Rows& rows);

  // Direct access for what the writer has no call for (solidus-mesh's quality attributes):
  // only before the first flush(), as what is written through it is not carried to the
  // .partial's copy.
  h5::File& file();
  const std::filesystem::path& target() const { return target_; }

 private:
  using Op = std::function<void(h5::File&)>;
  // One process's rows of the datasets an Op reserved (by path), for h5::SharedFile.
  using RowValues = std::variant<std::vector<double>, std::vector<std::int64_t>, std::vector<std::int8_t>,
                                 std::vector<std::uint64_t>>;
  struct RowsToWrite {
    std::int64_t offset = 0;
    std::vector<std::pair<std::string, RowValues>> datasets;
  };
  struct Pending {  // a write since the last flush: process 0's op, then every process's rows
    Op op;
    std::shared_ptr<const RowsToWrite> rows;
  };
  CheckpointWriter(AtomicOutput output, std::unique_ptr<h5::File> file);
  CheckpointWriter(const std::filesystem::path& target, const parallel::Communicator& comm);  // follower()
  bool leads() const { return output_.has_value(); }  // process 0's writer (or the only one)
  // Collective: process 0 applies `layout` (which reserves the datasets of `rows`), then every
  // process writes its rows into the temporary file.
  void apply_shared(Op layout, std::shared_ptr<const RowsToWrite> rows);
  void write_rows(const RowsToWrite& rows);
  // Collective: an error one process met (its message) becomes every process's RunError.
  // `sticky`: the error is a failed write, which every later call repeats (fail()).
  void agree(const std::string& error, bool sticky);
  void check_snapshot(const Snapshot& s) const;
  static AtomicOutput claim(const std::filesystem::path& target, bool resuming_its_partial);
  void write_header(const Header& header);
  // Runs `op` on the temporary file and, once there is a .partial, keeps it for the copy.
  void apply(Op op);
  [[noreturn]] void fail();
  std::string failure();  // fail()'s message, from here every call's
  void lock_temporary();
  void unlock_temporary();
  std::optional<AtomicOutput> output_;  // none on a follower
  std::filesystem::path target_, temporary_;
  parallel::Communicator comm_;  // this process alone, unless share_with() or follower()
  std::unique_ptr<h5::File> file_;  // process 0's view of the temporary file (none on a follower)
  int dimension_ = 3;
  bool has_partial_ = false;
  std::vector<Pending> since_flush_;   // applied to the temporary file since the last flush
  std::int64_t last_step_ = -1;        // of the last snapshot written
  std::int64_t partial_last_step_ = -1;  // ... and the last one the .partial holds
  std::string failed_;                 // once a write failed: the message every call throws
  int lock_fd_ = -1;                   // holds lock_temporary()'s flock
  struct WrittenSeries {
    std::vector<std::string> names, units;
    std::size_t rows = 0;
    std::vector<double> last_row;
  };
  std::map<std::string, WrittenSeries> written_series_;  // what write_series() wrote last, by name
};

struct StepInfo {
  std::int64_t step = 0;
  double time = 0.0, dt = 0.0;
  std::vector<std::string> nodal, element, species;
};

// Opens and validates a checkpoint: HDF5, schema name and version, and (when given) one of
// the accepted stages. Every read validates shape and finiteness; errors are InputError
// naming the file and the dataset.
class CheckpointReader {
 public:
  explicit CheckpointReader(const std::filesystem::path& path,
                            const std::set<Stage>& accepted_stages = {});

  const std::filesystem::path& path() const { return file_.path(); }
  Stage stage() const { return stage_; }
  int dimension() const { return dimension_; }  // the root attribute; 3 for files written before it
  std::string tool() const;
  std::string tool_version() const;
  std::string source_revision() const;
  std::string config() const;
  std::string status() const;
  // InputError unless the status is "complete": a stage's input must be a finished run, not
  // one that stopped itself ("stopped: ...") or a temporary file ("incomplete"). A resume
  // reads such files; the next stage does not.
  void require_complete() const;
  std::vector<ProvenanceEntry> provenance() const;

  bool has_mesh() const;
  mesh::TetMesh read_mesh() const;

  std::vector<StepInfo> steps() const;  // sorted by step number
  // Step numbers: `step` < 0 means the last one. InputError if there is none.
  std::int64_t resolve_step(std::int64_t step) const;
  Snapshot read_snapshot(std::int64_t step) const;  // all fields and species of that step
  Field read_nodal(std::int64_t step, const std::string& name) const;
  particles::ParticleSet read_particles(std::int64_t step, const std::string& species) const;

  std::vector<std::string> series_names() const;
  Series read_series(const std::string& name) const;
  bool has_state(const std::string& solver) const;
  SolverState read_state(const std::string& solver) const;

  const h5::File& file() const { return file_; }

 private:
  h5::File file_;
  Stage stage_ = Stage::mesh;
  int dimension_ = 3;
  mutable std::optional<std::size_t> node_count_, tet_count_;
};

// The XDMF text for a checkpoint (written by commit(); exposed for tests).
std::string xdmf_for(const h5::File& file, const std::string& h5_file_name);

}  // namespace solidus::io
