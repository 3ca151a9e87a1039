// Gmsh MSH 4.1 ASCII import. Reads $PhysicalNames, $Entities (which entity carries which
// physical group), $Nodes and $Elements; keeps 4-node tetrahedra (type 4) as the volume and
// 3-node triangles (type 2) of physical surfaces as tagged boundary faces. Boundary faces
// that no physical surface covers are tagged "untagged". Nodes that no tetrahedron uses
// (Gmsh also stores the nodes of geometry points and curves) are dropped. Every count is
// checked against the file's size before anything is allocated for it.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <unordered_map>

#include "core/error.hpp"
#include "meshing/boundary.hpp"
#include "meshing/generators.hpp"

namespace solidus::meshing {

using mesh::Index;

namespace {

class Reader {
 public:
  explicit Reader(const std::filesystem::path& p) : path_(p), in_(p) {
    if (!in_) throw InputError(p.string() + ": cannot open the Gmsh file");
    std::error_code ec;
    const auto size = std::filesystem::file_size(p, ec);
    bytes_ = ec ? 0 : static_cast<std::int64_t>(size);
  }
  bool next(std::string& line) {
    while (std::getline(in_, line)) {
      ++line_no_;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.find_first_not_of(" \t") != std::string::npos) return true;
    }
    return false;
  }
  std::istringstream row() {
    std::string line;
    if (!next(line)) fail("unexpected end of file");
    return std::istringstream(line);
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(path_.string() + ":" + std::to_string(line_no_) + ": " + what);
  }
  template <class T>
  T get(std::istringstream& s, const char* what) {
    T v{};
    if (!(s >> v)) fail(std::string("expected ") + what);
    return v;
  }
  // A count of items that each take at least `bytes_each` bytes of the file: refused when
  // negative or when the file is too small to hold them (a corrupt count must not make the
  // reader allocate without bound).
  std::size_t count(std::istringstream& s, const char* what, std::int64_t bytes_each = 2) {
    long long v = 0;
    if (!(s >> v)) fail(std::string("expected ") + what);
    if (v < 0) fail(std::string(what) + " is " + std::to_string(v) + ", expected a count >= 0");
    if (v > bytes_ / bytes_each)
      fail(std::string(what) + " is " + std::to_string(v) + ", more than a file of " + std::to_string(bytes_) +
           " bytes can hold");
    return static_cast<std::size_t>(v);
  }
  long line() const { return line_no_; }
  void skip_to(const std::string& end) {
    std::string line;
    while (next(line))
      if (line.rfind(end, 0) == 0) return;
    fail("missing " + end);
  }

 private:
  std::filesystem::path path_;
  std::ifstream in_;
  long line_no_ = 0;
  std::int64_t bytes_ = 0;
};

std::string format_g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

mesh::TetMesh read_gmsh(const std::filesystem::path& path) {
  Reader r(path);
  std::map<int, std::string> surface_names, volume_names;     // physical tag -> name
  std::map<int, std::vector<int>> surface_phys, volume_phys;   // entity tag -> physical tags
  std::unordered_map<std::size_t, Index> node_index;            // Gmsh node tag -> index
  mesh::TetMesh m;
  std::vector<std::pair<std::array<std::size_t, 3>, int>> tagged_tris;  // node tags, entity
  std::vector<int> tet_entity;
  std::vector<std::array<std::size_t, 4>> tet_tags;
  std::vector<long> tet_line;                                    // file line of each tetrahedron
  std::unordered_map<std::size_t, long> node_line;               // Gmsh node tag -> line of its tag
  std::vector<std::size_t> node_tags;                            // in file order
  std::vector<Eigen::Vector3d> node_xyz;
  bool format_seen = false;
  std::string line;
  while (r.next(line)) {
    if (line == "$MeshFormat") {
      auto s = r.row();
      const auto version = r.get<double>(s, "the format version");
      const auto file_type = r.get<int>(s, "the file type");
      if (version < 4.1 - 1e-9 || version >= 5.0) r.fail("MSH version 4.1 expected, found " + format_g(version));
      if (file_type != 0) r.fail("ASCII MSH expected (binary files are not supported)");
      format_seen = true;
      r.skip_to("$EndMeshFormat");
    } else if (line == "$PhysicalNames") {
      auto s = r.row();
      const std::size_t n = r.count(s, "the number of physical names", 8);
      for (std::size_t i = 0; i < n; ++i) {
        auto row = r.row();
        const int dim = r.get<int>(row, "a dimension");
        const int tag = r.get<int>(row, "a physical tag");
        std::string rest;
        std::getline(row, rest);
        const auto q0 = rest.find('"'), q1 = rest.rfind('"');
        if (q0 == std::string::npos || q1 == q0) r.fail("expected a quoted physical name");
        const std::string name = rest.substr(q0 + 1, q1 - q0 - 1);
        if (dim == 2) surface_names[tag] = name;
        if (dim == 3) volume_names[tag] = name;
      }
      r.skip_to("$EndPhysicalNames");
    } else if (line == "$Entities") {
      auto s = r.row();
      std::array<std::size_t, 4> count{};
      for (auto& c : count) c = r.count(s, "an entity count", 8);
      for (int dim = 0; dim < 4; ++dim) {
        for (std::size_t i = 0; i < count[dim]; ++i) {
          auto row = r.row();
          const int tag = r.get<int>(row, "an entity tag");
          const int nbox = dim == 0 ? 3 : 6;
          for (int b = 0; b < nbox; ++b) r.get<double>(row, "a bounding-box coordinate");
          const std::size_t nphys = r.count(row, "the number of physical tags");
          std::vector<int> phys(nphys);
          for (auto& p : phys) p = std::abs(r.get<int>(row, "a physical tag"));
          if (dim == 2) surface_phys[tag] = phys;
          if (dim == 3) volume_phys[tag] = phys;
        }
      }
      r.skip_to("$EndEntities");
    } else if (line == "$Nodes") {
      auto s = r.row();
      const auto blocks = r.count(s, "the number of node blocks", 8);
      for (std::size_t b = 0; b < blocks; ++b) {
        auto head = r.row();
        r.get<int>(head, "an entity dimension");
        r.get<int>(head, "an entity tag");
        const int parametric = r.get<int>(head, "the parametric flag");
        // Each node takes a tag line and a coordinate line: at least 8 bytes.
        const auto n = r.count(head, "the number of nodes in the block", 8);
        if (parametric != 0) r.fail("parametric node coordinates are not supported");
        std::vector<std::size_t> tags(n);
        for (auto& t : tags) {
          auto row = r.row();
          t = r.get<std::size_t>(row, "a node tag");
          if (!node_line.try_emplace(t, r.line()).second)
            r.fail("node " + std::to_string(t) + " is defined twice (first on line " + std::to_string(node_line[t]) + ")");
        }
        for (std::size_t i = 0; i < n; ++i) {
          auto row = r.row();
          Eigen::Vector3d x;
          for (int d = 0; d < 3; ++d) x[d] = r.get<double>(row, "a coordinate");
          if (!x.allFinite()) r.fail("node " + std::to_string(tags[i]) + " has a coordinate that is not finite");
          node_tags.push_back(tags[i]);
          node_xyz.push_back(x);
        }
      }
      r.skip_to("$EndNodes");
    } else if (line == "$Elements") {
      auto s = r.row();
      const auto blocks = r.count(s, "the number of element blocks", 8);
      for (std::size_t b = 0; b < blocks; ++b) {
        auto head = r.row();
        const int dim = r.get<int>(head, "an entity dimension");
        const int entity = r.get<int>(head, "an entity tag");
        const int type = r.get<int>(head, "an element type");
        const auto n = r.count(head, "the number of elements in the block", 4);
        for (std::size_t i = 0; i < n; ++i) {
          auto row = r.row();
          r.get<std::size_t>(row, "an element tag");
          if (type == 4 && dim == 3) {
            std::array<std::size_t, 4> t{};
            for (auto& v : t) v = r.get<std::size_t>(row, "a node tag");
            tet_tags.push_back(t);
            tet_entity.push_back(entity);
            tet_line.push_back(r.line());
          } else if (type == 2 && dim == 2) {
            std::array<std::size_t, 3> t{};
            for (auto& v : t) v = r.get<std::size_t>(row, "a node tag");
            tagged_tris.push_back({t, entity});
          } else if (dim == 3) {
            r.fail("only 4-node tetrahedra (type 4) are supported as volume elements, found type " +
                   std::to_string(type));
          }
        }
      }
      r.skip_to("$EndElements");
    } else if (!line.empty() && line[0] == '$' && line.rfind("$End", 0) != 0) {
      r.skip_to("$End" + line.substr(1));
    }
  }
  if (!format_seen) throw InputError(path.string() + ": not a Gmsh file (no $MeshFormat section)");
  if (tet_tags.empty()) throw InputError(path.string() + ": no tetrahedra (element type 4) found");
  const std::string file = path.string();
  for (std::size_t t = 0; t < tet_tags.size(); ++t)
    for (std::size_t tag : tet_tags[t])
      if (!node_line.count(tag))
        throw InputError(file + ":" + std::to_string(tet_line[t]) + ": tetrahedron refers to node " + std::to_string(tag) +
                         ", which is not defined");
  // The nodes the tetrahedra use, numbered in file order; the others are dropped (the FE
  // solvers need every node in some element).
  {
    std::unordered_map<std::size_t, bool> used;
    for (const auto& t : tet_tags)
      for (std::size_t tag : t) used[tag] = true;
    for (std::size_t i = 0; i < node_tags.size(); ++i) {
      if (!used.count(node_tags[i])) continue;
      node_index[node_tags[i]] = static_cast<Index>(m.nodes.size());
      m.nodes.push_back(node_xyz[i]);
    }
  }
  auto node = [&](std::size_t tag) {
    auto it = node_index.find(tag);
    if (it == node_index.end())
      throw InputError(file + ": element refers to node " + std::to_string(tag) + ", which is not defined");
    return it->second;
  };
  // Regions: physical volume names (first physical tag of the entity), else one region.
  std::map<std::string, Index> region_of;
  for (std::size_t t = 0; t < tet_tags.size(); ++t) {
    m.tets.push_back({node(tet_tags[t][0]), node(tet_tags[t][1]), node(tet_tags[t][2]), node(tet_tags[t][3])});
    std::string name = "volume";
    if (auto it = volume_phys.find(tet_entity[t]); it != volume_phys.end() && !it->second.empty()) {
      const int p = it->second.front();
      name = volume_names.count(p) ? volume_names[p] : "physical_" + std::to_string(p);
    }
    auto [it, inserted] = region_of.try_emplace(name, static_cast<Index>(m.region_names.size()));
    if (inserted) m.region_names.push_back(name);
    m.tet_regions.push_back(it->second);
  }
  // A flat or repeated tetrahedron is the file's fault: refuse it by its line, before the
  // generators' checks (which report a bug of theirs) would see it.
  std::map<std::array<Index, 4>, long> seen;
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    const auto& e = m.tets[t];
    double longest = 0.0;
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b) longest = std::max(longest, (m.nodes[e[a]] - m.nodes[e[b]]).norm());
    const double volume = mesh::tet_volume(m, t);
    // Zero up to round-off: 6 |V| against the cube of the longest edge (1/sqrt(2) for a regular tet).
    if (!(6.0 * std::abs(volume) > 1e-12 * longest * longest * longest))
      throw InputError(file + ":" + std::to_string(tet_line[t]) + ": tetrahedron is degenerate (volume " +
                       format_g(volume) + " m^3)");
    auto key = e;
    std::sort(key.begin(), key.end());
    if (auto [it, inserted] = seen.try_emplace(key, tet_line[t]); !inserted)
      throw InputError(file + ":" + std::to_string(tet_line[t]) + ": tetrahedron repeats the one on line " +
                       std::to_string(it->second));
  }
  orient_positively(m);
  // Physical surface names by sorted face.
  std::map<std::array<Index, 3>, std::string> face_name;
  std::vector<std::string> order;
  for (const auto& [tags, entity] : tagged_tris) {
    auto it = surface_phys.find(entity);
    if (it == surface_phys.end() || it->second.empty()) continue;
    const int p = it->second.front();
    const std::string name = surface_names.count(p) ? surface_names[p] : "physical_" + std::to_string(p);
    // A triangle on dropped nodes cannot be a face of the tetrahedra.
    bool on_dropped_node = false;
    for (std::size_t tag : tags) {
      if (!node_line.count(tag))
        throw InputError(file + ": triangle refers to node " + std::to_string(tag) + ", which is not defined");
      if (!node_index.count(tag)) on_dropped_node = true;
    }
    if (on_dropped_node) continue;
    if (std::find(order.begin(), order.end(), name) == order.end()) order.push_back(name);
    std::array<Index, 3> key{node(tags[0]), node(tags[1]), node(tags[2])};
    std::sort(key.begin(), key.end());
    face_name[key] = name;
  }
  try {
    tag_boundary(m, [&](const std::array<Index, 3>& f) -> std::string {
      auto key = f;
      std::sort(key.begin(), key.end());
      auto it = face_name.find(key);
      return it == face_name.end() ? std::string("untagged") : it->second;
    }, order);
  } catch (const RunError& e) {  // a non-manifold mesh: the file's fault here, not a generator's
    throw InputError(file + ": " + e.what());
  }
  m.validate(file);
  return m;
}

}  // namespace solidus::meshing
