// XDMF 3 beside each checkpoint so ParaView opens mesh fields and particle snapshots as a
// time series. Every DataItem points into the HDF5 file; nothing is duplicated.
#include <algorithm>
#include <sstream>

#include "io/checkpoint.hpp"

namespace solidus::io {

namespace {

struct TypeInfo {
  const char* number_type;
  int precision;
};

TypeInfo type_of(const h5::File& f, const std::string& path) {
  h5::Handle ds(H5Dopen2(f.id(), path.c_str(), H5P_DEFAULT));
  h5::Handle t(H5Dget_type(ds.get()));
  const auto cls = H5Tget_class(t.get());
  const int size = static_cast<int>(H5Tget_size(t.get()));
  if (cls == H5T_FLOAT) return {"Float", size};
  if (cls == H5T_INTEGER) {
    const bool is_signed = H5Tget_sign(t.get()) == H5T_SGN_2;
    if (size == 1) return {is_signed ? "Char" : "UChar", 1};
    return {is_signed ? "Int" : "UInt", size};
  }
  return {"Float", 8};
}

std::string dims_of(const h5::File& f, const std::string& path) {
  std::string s;
  for (auto d : f.shape_of(path)) {
    if (!s.empty()) s += ' ';
    s += std::to_string(d);
  }
  return s;
}

void data_item(std::ostringstream& o, const h5::File& f, const std::string& h5name,
               const std::string& path, const std::string& indent) {
  const auto t = type_of(f, path);
  o << indent << "<DataItem Dimensions=\"" << dims_of(f, path) << "\" NumberType=\"" << t.number_type
    << "\" Precision=\"" << t.precision << "\" Format=\"HDF\">" << h5name << ":" << path
    << "</DataItem>\n";
}

void attribute(std::ostringstream& o, const h5::File& f, const std::string& h5name,
               const std::string& name, const std::string& path, const char* center) {
  const auto shape = f.shape_of(path);
  const char* type = shape.size() == 1 ? "Scalar" : (shape[1] == 3 ? "Vector" : "Matrix");
  o << "        <Attribute Name=\"" << name << "\" AttributeType=\"" << type << "\" Center=\""
    << center << "\">\n";
  data_item(o, f, h5name, path, "          ");
  o << "        </Attribute>\n";
}

void mesh_grid(std::ostringstream& o, const h5::File& f, const std::string& h5name,
               const std::string& step_base) {
  const auto tets = f.shape_of("/mesh/tetrahedra");
  o << "      <Grid Name=\"mesh\" GridType=\"Uniform\">\n";
  o << "        <Topology TopologyType=\"Tetrahedron\" NumberOfElements=\"" << tets[0] << "\">\n";
  data_item(o, f, h5name, "/mesh/tetrahedra", "          ");
  o << "        </Topology>\n        <Geometry GeometryType=\"XYZ\">\n";
  data_item(o, f, h5name, "/mesh/nodes", "          ");
  o << "        </Geometry>\n";
  if (!step_base.empty()) {
    for (const auto& n : f.children(step_base + "/mesh/nodal"))
      attribute(o, f, h5name, n, step_base + "/mesh/nodal/" + n, "Node");
    for (const auto& n : f.children(step_base + "/mesh/element"))
      attribute(o, f, h5name, n, step_base + "/mesh/element/" + n, "Cell");
  }
  o << "      </Grid>\n";
}

void particle_grid(std::ostringstream& o, const h5::File& f, const std::string& h5name,
                   const std::string& base, const std::string& species) {
  const auto n = f.shape_of(base + "/position/x")[0];
  o << "      <Grid Name=\"" << species << "\" GridType=\"Uniform\">\n";
  o << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\"/>\n";
  o << "        <Geometry GeometryType=\"X_Y_Z\">\n";
  for (const char* c : {"x", "y", "z"}) data_item(o, f, h5name, base + "/position/" + c, "          ");
  o << "        </Geometry>\n";
  // Velocity as one vector, joined from its components.
  o << "        <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">\n"
    << "          <DataItem ItemType=\"Function\" Function=\"JOIN($0,$1,$2)\" Dimensions=\"" << n
    << " 3\">\n";
  for (const char* c : {"x", "y", "z"}) data_item(o, f, h5name, base + "/velocity/" + c, "            ");
  o << "          </DataItem>\n        </Attribute>\n";
  for (const auto& rec : f.children(base)) {
    if (rec == "position" || rec == "positionOffset" || rec == "velocity") continue;
    if (f.is_group(base + "/" + rec)) continue;
    attribute(o, f, h5name, rec, base + "/" + rec, "Node");
  }
  o << "      </Grid>\n";
}

}  // namespace

std::string xdmf_for(const h5::File& f, const std::string& h5name) {
  std::ostringstream o;
  o.precision(17);
  o << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
    << "<Xdmf Version=\"3.0\">\n  <Domain>\n";
  const bool has_mesh = f.exists("/mesh/nodes");
  const auto steps = f.children("/data");
  if (steps.empty()) {
    if (has_mesh) {
      o << "    <Grid Name=\"static\" GridType=\"Collection\" CollectionType=\"Spatial\">\n";
      mesh_grid(o, f, h5name, "");
      o << "    </Grid>\n";
    }
  } else {
    // Numeric order of steps (HDF5 lists names lexically).
    std::vector<std::pair<long long, std::string>> order;
    for (const auto& s : steps) order.emplace_back(std::stoll(s), s);
    std::sort(order.begin(), order.end());
    o << "    <Grid Name=\"time series\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const auto& [num, name] : order) {
      const std::string base = "/data/" + name;
      o << "    <Grid Name=\"step " << name << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n";
      o << "      <Time Value=\"" << f.attr_double(base, "time") << "\"/>\n";
      if (has_mesh) mesh_grid(o, f, h5name, base);
      for (const auto& sp : f.children(base + "/particles"))
        particle_grid(o, f, h5name, base + "/particles/" + sp, sp);
      o << "    </Grid>\n";
    }
    o << "    </Grid>\n";
  }
  o << "  </Domain>\n</Xdmf>\n";
  return o.str();
}

}  // namespace solidus::io
