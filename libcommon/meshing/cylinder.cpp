// Cylinder mesh: a disk triangulated in concentric rings (ring i has 6i nodes, so triangles
// stay close to equilateral at every radius), extruded in layers along z; each prism is split
// into three tetrahedra with the diagonal of every quadrilateral face drawn from its
// lowest-numbered vertex, which makes neighbouring prisms agree on their shared faces.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "meshing/boundary.hpp"
#include "meshing/generators.hpp"

namespace solidus::meshing {

using mesh::Index;

namespace {

struct Disk {
  std::vector<Eigen::Vector2d> points;
  std::vector<std::array<Index, 3>> triangles;
};

// Triangulates the band between two rings by advancing along both in angle, always closing
// the triangle whose new vertex lies at the smaller angle.
Disk make_disk(double radius, int rings) {
  Disk d;
  d.points.push_back({0.0, 0.0});
  std::vector<std::vector<Index>> ring(rings + 1);
  std::vector<std::vector<double>> angle(rings + 1);
  ring[0] = {0};
  angle[0] = {0.0};
  for (int i = 1; i <= rings; ++i) {
    const int n = 6 * i;
    const double r = radius * i / rings;
    for (int j = 0; j < n; ++j) {
      const double a = 2.0 * std::numbers::pi * j / n;
      ring[i].push_back(static_cast<Index>(d.points.size()));
      angle[i].push_back(a);
      d.points.push_back({r * std::cos(a), r * std::sin(a)});
    }
  }
  for (int j = 0; j < 6; ++j) d.triangles.push_back({0, ring[1][j], ring[1][(j + 1) % 6]});
  for (int i = 1; i < rings; ++i) {
    const auto& in = ring[i];
    const auto& out = ring[i + 1];
    const int ni = static_cast<int>(in.size()), no = static_cast<int>(out.size());
    int a = 0, b = 0;  // steps taken on the inner / outer ring
    while (a < ni || b < no) {
      const double next_in = 2.0 * std::numbers::pi * (a + 1) / ni;
      const double next_out = 2.0 * std::numbers::pi * (b + 1) / no;
      const Index pi = in[a % ni], po = out[b % no];
      if (b < no && (a >= ni || next_out <= next_in)) {
        d.triangles.push_back({pi, po, out[(b + 1) % no]});
        ++b;
      } else {
        d.triangles.push_back({pi, po, in[(a + 1) % ni]});
        ++a;
      }
    }
  }
  return d;
}

}  // namespace

mesh::TetMesh make_cylinder(const CylinderSpec& spec) {
  require_meshable_length(spec.diameter, "cylinder: --diameter");
  require_meshable_length(spec.length, "cylinder: --length");
  require_meshable_length(spec.element_size, "cylinder: --element-size");
  const double radius = 0.5 * spec.diameter;
  // Rings and layers in double first: a tiny element size must not overflow the int. The
  // mesh has 6 rings^2 triangles per layer, 3 tetrahedra per prism.
  const double ring_count = std::max(1.0, std::round(radius / spec.element_size));
  const double layer_count = std::max(1.0, std::round(spec.length / spec.element_size));
  const double tets = 18.0 * ring_count * ring_count * layer_count;
  if (tets > 3.6e8)
    throw InputError("cylinder: --element-size " + format_number(spec.element_size) + " m gives " + format_number(tets) +
                     " tetrahedra, more than the 3.6e8 allowed");
  const int rings = static_cast<int>(ring_count);
  const int layers = static_cast<int>(layer_count);
  for (const auto& g : spec.grips) {
    if (g.name.empty() || !(g.length > 0) || g.start < 0 || g.start + g.length > spec.length * (1 + 1e-12))
      throw InputError("cylinder: grip contact '" + g.name + "' must have a name and lie within [0, length]");
  }
  const Disk disk = make_disk(radius, rings);
  const auto nd = static_cast<Index>(disk.points.size());

  mesh::TetMesh m;
  m.nodes.reserve(static_cast<std::size_t>(nd) * (layers + 1));
  for (int k = 0; k <= layers; ++k) {
    const double z = spec.length * k / layers;
    for (const auto& p : disk.points) m.nodes.emplace_back(p.x(), p.y(), z);
  }
  m.tets.reserve(disk.triangles.size() * 3 * layers);
  for (int k = 0; k < layers; ++k) {
    for (auto tri : disk.triangles) {
      std::sort(tri.begin(), tri.end());
      const Index a = tri[0] + k * nd, b = tri[1] + k * nd, c = tri[2] + k * nd;
      const Index a1 = a + nd, b1 = b + nd, c1 = c + nd;
      m.tets.push_back({a, b, c, c1});
      m.tets.push_back({a, b, b1, c1});
      m.tets.push_back({a, a1, b1, c1});
    }
  }
  orient_positively(m);
  m.region_names = {"specimen"};
  m.tet_regions.assign(m.tets.size(), 0);

  const double tol = 1e-9 * spec.length;
  std::vector<std::string> order{"lateral", "end_low", "end_high"};
  for (const auto& g : spec.grips) order.push_back(g.name);
  tag_boundary(m, [&](const std::array<Index, 3>& f) -> std::string {
    const Eigen::Vector3d c = (m.nodes[f[0]] + m.nodes[f[1]] + m.nodes[f[2]]) / 3.0;
    const bool flat = std::abs(m.nodes[f[0]].z() - m.nodes[f[1]].z()) < tol &&
                      std::abs(m.nodes[f[0]].z() - m.nodes[f[2]].z()) < tol;
    if (flat && c.z() < tol) return "end_low";
    if (flat && c.z() > spec.length - tol) return "end_high";
    for (const auto& g : spec.grips)
      if (c.z() >= g.start - tol && c.z() <= g.start + g.length + tol) return g.name;
    return "lateral";
  }, order);

  // Handy node sets: the axis and each grip's contact nodes.
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    const std::string& tag = m.tag_names[m.face_tags[f]];
    if (std::find_if(spec.grips.begin(), spec.grips.end(), [&](const GripContact& g) { return g.name == tag; }) !=
        spec.grips.end())
      for (Index n : m.faces[f]) m.node_sets[tag].push_back(n);
  }
  for (auto& [name, nodes] : m.node_sets) {
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  }
  for (int k = 0; k <= layers; ++k) m.node_sets["axis"].push_back(k * nd);
  return m;
}

}  // namespace solidus::meshing
