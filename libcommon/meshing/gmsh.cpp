// Gmsh MSH 4.1 ASCII import. Reads $PhysicalNames, $Entities (which entity carries which
// physical group), $Nodes and $Elements; keeps 4-node tetrahedra (type 4) as the volume and
// 3-node triangles (type 2) of physical surfaces as tagged boundary faces. Boundary faces
// that no physical surface covers are tagged "untagged".
#include <Eigen/Geometry>
#include <algorithm>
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
};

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
  bool format_seen = false;
  std::string line;
  while (r.next(line)) {
    if (line == "$MeshFormat") {
      auto s = r.row();
      const auto version = r.get<double>(s, "the format version");
      const auto file_type = r.get<int>(s, "the file type");
      if (version < 4.1 - 1e-9 || version >= 5.0) r.fail("MSH version 4.1 expected, found " + std::to_string(version));
      if (file_type != 0) r.fail("ASCII MSH expected (binary files are not supported)");
      format_seen = true;
      r.skip_to("$EndMeshFormat");
    } else if (line == "$PhysicalNames") {
      auto s = r.row();
      const int n = r.get<int>(s, "the number of physical names");
      for (int i = 0; i < n; ++i) {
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
      std::array<int, 4> count{};
      for (auto& c : count) c = r.get<int>(s, "an entity count");
      for (int dim = 0; dim < 4; ++dim) {
        for (int i = 0; i < count[dim]; ++i) {
          auto row = r.row();
          const int tag = r.get<int>(row, "an entity tag");
          const int nbox = dim == 0 ? 3 : 6;
          for (int b = 0; b < nbox; ++b) r.get<double>(row, "a bounding-box coordinate");
          const int nphys = r.get<int>(row, "the number of physical tags");
          std::vector<int> phys(nphys);
          for (auto& p : phys) p = std::abs(r.get<int>(row, "a physical tag"));
          if (dim == 2) surface_phys[tag] = phys;
          if (dim == 3) volume_phys[tag] = phys;
        }
      }
      r.skip_to("$EndEntities");
    } else if (line == "$Nodes") {
      auto s = r.row();
      const auto blocks = r.get<std::size_t>(s, "the number of node blocks");
      for (std::size_t b = 0; b < blocks; ++b) {
        auto head = r.row();
        r.get<int>(head, "an entity dimension");
        r.get<int>(head, "an entity tag");
        const int parametric = r.get<int>(head, "the parametric flag");
        const auto n = r.get<std::size_t>(head, "the number of nodes in the block");
        if (parametric != 0) r.fail("parametric node coordinates are not supported");
        std::vector<std::size_t> tags(n);
        for (auto& t : tags) {
          auto row = r.row();
          t = r.get<std::size_t>(row, "a node tag");
        }
        for (std::size_t i = 0; i < n; ++i) {
          auto row = r.row();
          Eigen::Vector3d x;
          for (int d = 0; d < 3; ++d) x[d] = r.get<double>(row, "a coordinate");
          node_index[tags[i]] = static_cast<Index>(m.nodes.size());
          m.nodes.push_back(x);
        }
      }
      r.skip_to("$EndNodes");
    } else if (line == "$Elements") {
      auto s = r.row();
      const auto blocks = r.get<std::size_t>(s, "the number of element blocks");
      for (std::size_t b = 0; b < blocks; ++b) {
        auto head = r.row();
        const int dim = r.get<int>(head, "an entity dimension");
        const int entity = r.get<int>(head, "an entity tag");
        const int type = r.get<int>(head, "an element type");
        const auto n = r.get<std::size_t>(head, "the number of elements in the block");
        for (std::size_t i = 0; i < n; ++i) {
          auto row = r.row();
          r.get<std::size_t>(row, "an element tag");
          if (type == 4 && dim == 3) {
            std::array<std::size_t, 4> t{};
            for (auto& v : t) v = r.get<std::size_t>(row, "a node tag");
            tet_tags.push_back(t);
            tet_entity.push_back(entity);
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
  auto node = [&](std::size_t tag) {
    auto it = node_index.find(tag);
    if (it == node_index.end())
      throw InputError(path.string() + ": element refers to node " + std::to_string(tag) + ", which is not defined");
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
  orient_positively(m);
  // Physical surface names by sorted face.
  std::map<std::array<Index, 3>, std::string> face_name;
  std::vector<std::string> order;
  for (const auto& [tags, entity] : tagged_tris) {
    auto it = surface_phys.find(entity);
    if (it == surface_phys.end() || it->second.empty()) continue;
    const int p = it->second.front();
    const std::string name = surface_names.count(p) ? surface_names[p] : "physical_" + std::to_string(p);
    if (std::find(order.begin(), order.end(), name) == order.end()) order.push_back(name);
    std::array<Index, 3> key{node(tags[0]), node(tags[1]), node(tags[2])};
    std::sort(key.begin(), key.end());
    face_name[key] = name;
  }
  tag_boundary(m, [&](const std::array<Index, 3>& f) -> std::string {
    auto key = f;
    std::sort(key.begin(), key.end());
    auto it = face_name.find(key);
    return it == face_name.end() ? std::string("untagged") : it->second;
  }, order);
  // Gmsh may store nodes that no tetrahedron uses (geometry points): keep them; they are harmless
  // for the FE solver only if referenced by nothing, which validate() does not forbid.
  m.validate(path.string());
  return m;
}

}  // namespace solidus::meshing
