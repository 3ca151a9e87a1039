#include "io/describe.hpp"

#include <algorithm>
#include <ostream>
#include <sstream>

namespace solidus::io {

namespace {

// A pores checkpoint's result in one line: the series alone would show only column names.
void describe_porosity(std::ostream& o, const CheckpointReader& r) {
  const auto& f = r.file();
  o << "  porosity:   ";
  if (f.has_attr("/", "total_porosity_percent")) o << f.attr_double("/", "total_porosity_percent") << " % total";
  const auto series = r.series_names();
  if (std::find(series.begin(), series.end(), "porosity") != series.end()) {
    const Series s = r.read_series("porosity");
    const auto has = [&](const char* c) { return std::find(s.names.begin(), s.names.end(), c) != s.names.end(); };
    if (s.rows() > 0 && has("pore_count")) {
      const auto n = static_cast<long long>(s.column("pore_count").front());
      o << ", " << n << " pore" << (n == 1 ? "" : "s");
    }
    if (s.rows() > 0 && has("pore_volume")) o << ", " << s.column("pore_volume").front() * 1e9 << " mm^3";
    if (s.rows() > 0 && has("envelope_volume"))
      o << " in an envelope of " << s.column("envelope_volume").front() * 1e9 << " mm^3";
  }
  if (f.has_attr("/", "envelope")) o << " (" << f.attr_string("/", "envelope") << ")";
  if (f.has_attr("/", "source_step")) o << ", step " << f.attr_int("/", "source_step");
  o << "\n";
  if (f.has_attr("/", "vdb_file")) o << "    grids: " << f.attr_string("/", "vdb_file") << " (path relative to this file's folder)\n";
}

// A run that did not finish: what it keeps and how it goes on. "incomplete" is the status of a
// CheckpointWriter's files until commit(): the <output>.partial of a run that was killed (or is
// still running), complete up to its last flushed snapshot.
void describe_unfinished(std::ostream& o, const CheckpointReader& r) {
  const std::string status = r.status();
  const bool stopped = status.rfind("stopped", 0) == 0;
  if (status != "incomplete" && !stopped) return;
  const std::string path = r.path().string();
  const std::string solver = to_string(r.stage());
  const auto steps = r.steps();
  const std::string kept = steps.empty() ? std::string("no snapshot")
                                         : "the snapshots up to step " + std::to_string(steps.back().step) + " (t = " +
                                               [&] { std::ostringstream t; t.precision(6); t << steps.back().time; return t.str(); }() + " s)";
  if (!stopped) {
    const std::string suffix = ".partial";
    const bool partial = path.size() > suffix.size() && path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
    o << "  unfinished: " << (partial ? "left by a run that was killed (or is still running); " : "a run's temporary file; ")
      << "complete up to its last snapshot: " << kept << "\n";
    if (r.has_state(solver) && !steps.empty())
      o << "    continue: " << r.tool() << " --resume " << path
        << (partial ? " --output " + path.substr(0, path.size() - suffix.size()) : std::string()) << " (and the run's options)\n";
    else
      o << "    continue: not resumable (no /state/" << solver << " and snapshot yet); run the stage again\n";
  } else if (r.has_state(solver)) {
    o << "  stopped:    keeps " << kept << "; continue with " << r.tool() << " --resume " << path << "\n";
  }
}

}  // namespace

std::string describe(const CheckpointReader& r, bool verbose) {
  std::ostringstream o;
  o.precision(6);
  o << r.path().string() << ": Solidus checkpoint, schema " << schema_name << " v" << schema_version << "\n";
  o << "  stage:      " << to_string(r.stage()) << " (written by " << r.tool() << " " << r.tool_version()
    << ", source " << r.source_revision() << ")\n";
  o << "  status:     " << r.status() << "\n";
  describe_unfinished(o, r);
  const auto chain = r.provenance();
  if (chain.empty()) {
    o << "  provenance: none (first stage)\n";
  } else {
    o << "  provenance: " << chain.size() << " ancestor" << (chain.size() > 1 ? "s" : "") << ", oldest first\n";
    for (const auto& e : chain)
      o << "    " << e.stage << "  " << e.path << "  sha256 " << e.sha256.substr(0, 16) << "…  (" << e.tool << " "
        << e.tool_version << ")\n";
  }
  if (r.has_mesh()) {
    const auto m = r.read_mesh();
    o << "  mesh:       " << m.node_count() << " nodes, " << m.tet_count() << " tetrahedra, "
      << m.faces.size() << " boundary faces\n";
    std::vector<std::size_t> per_tag(m.tag_names.size(), 0);
    for (auto t : m.face_tags) ++per_tag[static_cast<std::size_t>(t)];
    o << "    boundary tags:";
    for (std::size_t i = 0; i < m.tag_names.size(); ++i) o << " " << m.tag_names[i] << " (" << per_tag[i] << ")";
    o << "\n";
    if (!m.node_sets.empty()) {
      o << "    node sets:";
      for (const auto& [n, s] : m.node_sets) o << " " << n << " (" << s.size() << ")";
      o << "\n";
    }
    if (!m.region_names.empty()) {
      o << "    regions:";
      for (const auto& n : m.region_names) o << " " << n;
      o << "\n";
    }
  } else {
    o << "  mesh:       none\n";
  }
  const auto steps = r.steps();
  if (steps.empty()) {
    o << "  snapshots:  none\n";
  } else {
    o << "  snapshots:  " << steps.size() << ", steps " << steps.front().step << ".." << steps.back().step
      << ", t = " << steps.front().time << " .. " << steps.back().time << " s\n";
    const auto& last = steps.back();
    if (!last.nodal.empty() || !last.element.empty()) {
      o << "    fields (last):";
      for (const auto& n : last.nodal) o << " " << n << " [node]";
      for (const auto& n : last.element) o << " " << n << " [element]";
      o << "\n";
    }
    for (const auto& sp : last.species) {
      const auto p = r.read_particles(last.step, sp);
      std::size_t kinds[3] = {0, 0, 0};
      for (auto k : p.kind) ++kinds[static_cast<std::size_t>(k)];
      o << "    particles '" << sp << "' (last): " << p.size() << " (" << kinds[0] << " fluid, " << kinds[1]
        << " boundary, " << kinds[2] << " FE-coupled)";
      if (!p.extra.empty()) {
        o << "; extra records:";
        for (const auto& [n, e] : p.extra) o << " " << n << " [" << e.unit << "]";
      }
      o << "\n";
    }
    if (verbose)
      for (const auto& s : steps) {
        o << "    step " << s.step << "  t = " << s.time << " s  dt = " << s.dt << " s";
        for (const auto& sp : s.species) o << "  " << sp;
        o << "\n";
      }
  }
  const auto series = r.series_names();
  if (series.empty()) {
    o << "  series:     none\n";
  } else {
    o << "  series:\n";
    for (const auto& n : series) {
      const auto s = r.read_series(n);
      o << "    " << n << ": " << s.rows() << " rows;";
      for (std::size_t i = 0; i < s.names.size(); ++i) o << " " << s.names[i] << " [" << s.units[i] << "]";
      o << "\n";
    }
  }
  const auto& f = r.file();
  if (r.stage() == Stage::pores) describe_porosity(o, r);
  const auto solvers = f.children("/state");
  if (!solvers.empty()) {
    o << "  resume state:";
    for (const auto& s : solvers) o << " " << s;
    o << "\n";
  }
  if (verbose) o << "  configuration:\n" << r.config() << "\n";
  return o.str();
}

}  // namespace solidus::io
