#include "io/h5.hpp"

#include <cmath>
#include <cstring>
#include <mutex>
#include <sstream>

#include "core/error.hpp"
#include "core/input_file.hpp"

namespace solidus::h5 {
namespace fs = std::filesystem;

namespace {

// HDF5 prints its own error stack by default; our messages replace it.
void silence_hdf5_errors() {
  static std::once_flag once;
  std::call_once(once, [] { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); });
}

void close_any(hid_t id) {
  if (id < 0) return;
  switch (H5Iget_type(id)) {
    case H5I_FILE: H5Fclose(id); break;
    case H5I_GROUP: H5Gclose(id); break;
    case H5I_DATASET: H5Dclose(id); break;
    case H5I_DATASPACE: H5Sclose(id); break;
    case H5I_DATATYPE: H5Tclose(id); break;
    case H5I_ATTR: H5Aclose(id); break;
    case H5I_GENPROP_LST: H5Pclose(id); break;
    default: H5Oclose(id); break;
  }
}

// Object-creation properties with timestamps off: two equal runs give h5diff-equal files
// (and byte-equal ones, as far as HDF5 allows).
Handle group_creation_plist() {
  Handle p(H5Pcreate(H5P_GROUP_CREATE));
  H5Pset_obj_track_times(p.get(), 0);
  return p;
}
Handle dataset_creation_plist() {
  Handle p(H5Pcreate(H5P_DATASET_CREATE));
  H5Pset_obj_track_times(p.get(), 0);
  return p;
}

Handle vlen_string_type() {
  Handle t(H5Tcopy(H5T_C_S1));
  H5Tset_size(t.get(), H5T_VARIABLE);
  H5Tset_cset(t.get(), H5T_CSET_UTF8);
  return t;
}

std::vector<std::string> split_path(const std::string& p) {
  std::vector<std::string> parts;
  std::string cur;
  for (char c : p) {
    if (c == '/') {
      if (!cur.empty()) parts.push_back(cur);
      cur.clear();
    } else {
      cur.push_back(c);
    }
  }
  if (!cur.empty()) parts.push_back(cur);
  return parts;
}

std::string parent_of(const std::string& p) {
  const auto pos = p.find_last_of('/');
  if (pos == std::string::npos || pos == 0) return "/";
  return p.substr(0, pos);
}

Handle dataspace_for(const Shape& shape) {
  if (shape.empty()) return Handle(H5Screate(H5S_SCALAR));
  std::vector<hsize_t> dims(shape.begin(), shape.end());
  return Handle(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr));
}

std::size_t element_count(const Shape& shape) {
  std::size_t n = 1;
  for (auto d : shape) n *= static_cast<std::size_t>(d);
  return n;
}

// The elements an extent read from a file claims, refused where the file could not hold them:
// a corrupted extent would otherwise be allocated as it stands (fuzz_checkpoint found a list of
// 2.7e14 strings, 2 PiB of pointers) or its product would overflow. The bound: the file's size
// times zlib's largest ratio (about 1032:1; deflate is the only filter the checkpoints use), at
// `file_bytes` per element (8 for a double; 16 for a variable-length string's heap reference).
std::size_t storable_count(hid_t file, const std::string& where, const Shape& shape, std::size_t file_bytes) {
  hsize_t file_size = 0;
  H5Fget_filesize(file, &file_size);
  const double bound = 1032.0 * double(file_size) + double(1 << 20);
  double bytes = double(file_bytes);
  for (auto d : shape) bytes *= double(d);
  if (bytes > bound)
    throw InputError(where + "extent " + shape_to_string(shape) + " is more than the file (" +
                     std::to_string(file_size) + " bytes) can hold");
  return element_count(shape);
}

template <class T>
hid_t native_type();
template <> hid_t native_type<double>() { return H5T_NATIVE_DOUBLE; }
template <> hid_t native_type<float>() { return H5T_NATIVE_FLOAT; }
template <> hid_t native_type<std::int64_t>() { return H5T_NATIVE_INT64; }
template <> hid_t native_type<std::int32_t>() { return H5T_NATIVE_INT32; }
template <> hid_t native_type<std::int8_t>() { return H5T_NATIVE_INT8; }
template <> hid_t native_type<std::uint64_t>() { return H5T_NATIVE_UINT64; }

}  // namespace

Handle& Handle::operator=(Handle&& o) noexcept {
  if (this != &o) {
    reset();
    id_ = o.id_;
    o.id_ = H5I_INVALID_HID;
  }
  return *this;
}

void Handle::reset() {
  if (id_ >= 0) close_any(id_);
  id_ = H5I_INVALID_HID;
}

std::string shape_to_string(const Shape& s) {
  std::ostringstream o;
  o << '(';
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (i) o << ", ";
    if (s[i] == any) o << "any"; else o << s[i];
  }
  if (s.size() == 1) o << ',';
  o << ')';
  return o.str();
}

namespace {
Handle access_list(bool file_locking) {
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS));
  if (!file_locking) H5Pset_file_locking(fapl.get(), 0, 1);
  return fapl;
}
}  // namespace

File File::create(const fs::path& path, bool file_locking) {
  silence_hdf5_errors();
  Handle fcpl(H5Pcreate(H5P_FILE_CREATE));
  H5Pset_obj_track_times(fcpl.get(), 0);  // the root group's timestamps
  const Handle fapl = access_list(file_locking);
  hid_t id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get());
  if (id < 0) throw RunError(path.string() + ": cannot create HDF5 file");
  return File(Handle(id), path);
}

File File::open_read(const fs::path& path) {
  silence_hdf5_errors();
  require_regular_file(path, "an HDF5 checkpoint");
  if (H5Fis_hdf5(path.c_str()) <= 0)
    throw InputError(path.string() + ": not an HDF5 file (expected a Solidus checkpoint)");
  hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (id < 0) throw InputError(path.string() + ": cannot open HDF5 file");
  return File(Handle(id), path);
}

File File::open_rw(const fs::path& path, bool file_locking) {
  silence_hdf5_errors();
  require_regular_file(path, "an HDF5 checkpoint");
  if (H5Fis_hdf5(path.c_str()) <= 0)
    throw InputError(path.string() + ": not an HDF5 file (expected a Solidus checkpoint)");
  const Handle fapl = access_list(file_locking);
  hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDWR, fapl.get());
  if (id < 0) throw InputError(path.string() + ": cannot open HDF5 file for writing");
  return File(Handle(id), path);
}

void File::flush() {
  if (H5Fflush(id(), H5F_SCOPE_GLOBAL) < 0)
    throw RunError(path_.string() + ": cannot write HDF5 file (disk full or file-size limit?)");
}

void File::close() {
  if (!handle_.valid()) return;
  if (H5Fclose(handle_.release()) < 0)
    throw RunError(path_.string() + ": cannot write HDF5 file (disk full or file-size limit?)");
}

std::string File::where(const std::string& object) const {
  return path_.string() + ": " + object + ": ";
}

bool File::exists(const std::string& object_path) const {
  if (object_path == "/" || object_path.empty()) return true;
  std::string cur;
  for (const auto& part : split_path(object_path)) {
    cur += "/" + part;
    if (H5Lexists(id(), cur.c_str(), H5P_DEFAULT) <= 0) return false;
  }
  return true;
}

bool File::is_group(const std::string& object_path) const {
  if (!exists(object_path)) return false;
  H5O_info_t info;
  if (H5Oget_info_by_name2(id(), object_path.c_str(), &info, H5O_INFO_BASIC, H5P_DEFAULT) < 0)
    return false;
  return info.type == H5O_TYPE_GROUP;
}

void File::ensure_group(const std::string& group_path) {
  std::string cur;
  for (const auto& part : split_path(group_path)) {
    cur += "/" + part;
    if (H5Lexists(id(), cur.c_str(), H5P_DEFAULT) > 0) continue;
    Handle gcpl = group_creation_plist();
    Handle g(H5Gcreate2(id(), cur.c_str(), H5P_DEFAULT, gcpl.get(), H5P_DEFAULT));
    if (!g.valid()) throw RunError(where(cur) + "cannot create group");
  }
}

std::vector<std::string> File::children(const std::string& group_path) const {
  std::vector<std::string> names;
  if (!is_group(group_path)) return names;
  Handle g(H5Gopen2(id(), group_path.c_str(), H5P_DEFAULT));
  H5G_info_t info;
  // A corrupted group (fuzz_checkpoint found one: corpus/checkpoint/link-name-unreadable) gives
  // an error here, not a name length.
  if (!g.valid() || H5Gget_info(g.get(), &info) < 0)
    throw InputError(where(group_path) + "cannot read the group (a corrupted file?)");
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t len = H5Lget_name_by_idx(g.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    if (len < 0) throw InputError(where(group_path) + "cannot read the name of member " + std::to_string(i) + " (a corrupted file?)");
    std::string name(static_cast<std::size_t>(len), '\0');
    if (H5Lget_name_by_idx(g.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(), name.size() + 1, H5P_DEFAULT) < 0)
      throw InputError(where(group_path) + "cannot read the name of member " + std::to_string(i) + " (a corrupted file?)");
    names.push_back(name);
  }
  return names;
}

void File::remove(const std::string& object_path) {
  if (exists(object_path)) H5Ldelete(id(), object_path.c_str(), H5P_DEFAULT);
}

namespace {
template <class T>
void write_impl(File& f, const std::string& path, const std::vector<T>& data, const Shape& shape,
                const std::string& unit) {
  if (element_count(shape) != data.size())
    throw RunError(f.where(path) + "internal error: data length " + std::to_string(data.size()) +
                   " does not match shape " + shape_to_string(shape));
  f.ensure_group(parent_of(path));
  f.remove(path);
  Handle space = dataspace_for(shape);
  Handle dcpl = dataset_creation_plist();
  Handle ds(H5Dcreate2(f.id(), path.c_str(), native_type<T>(), space.get(), H5P_DEFAULT,
                       dcpl.get(), H5P_DEFAULT));
  if (!ds.valid()) throw RunError(f.where(path) + "cannot create dataset");
  if (!data.empty() &&
      H5Dwrite(ds.get(), native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) < 0)
    throw RunError(f.where(path) + "cannot write dataset");
  ds.reset();
  f.set_attr(path, "unit", unit);
}
}  // namespace

void File::write(const std::string& p, const std::vector<double>& d, const Shape& s, const std::string& u) { write_impl(*this, p, d, s, u); }
void File::write(const std::string& p, const std::vector<float>& d, const Shape& s, const std::string& u) { write_impl(*this, p, d, s, u); }
void File::write(const std::string& p, const std::vector<std::int64_t>& d, const Shape& s, const std::string& u) { write_impl(*this, p, d, s, u); }
void File::write(const std::string& p, const std::vector<std::int32_t>& d, const Shape& s, const std::string& u) { write_impl(*this, p, d, s, u); }
void File::write(const std::string& p, const std::vector<std::int8_t>& d, const Shape& s, const std::string& u) { write_impl(*this, p, d, s, u); }
void File::write(const std::string& p, const std::vector<std::uint64_t>& d, const Shape& s, const std::string& u) { write_impl(*this, p, d, s, u); }

template <class T>
void File::reserve(const std::string& path, const Shape& shape, const std::string& unit) {
  ensure_group(parent_of(path));
  remove(path);
  Handle space = dataspace_for(shape);
  Handle dcpl = dataset_creation_plist();
  // Allocated at creation (contiguous, unfilled): the processes then write into it without
  // a change of metadata. Its values are all written before the file is read.
  H5Pset_alloc_time(dcpl.get(), H5D_ALLOC_TIME_EARLY);
  H5Pset_fill_time(dcpl.get(), H5D_FILL_TIME_NEVER);
  Handle ds(H5Dcreate2(id(), path.c_str(), native_type<T>(), space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT));
  if (!ds.valid()) throw RunError(where(path) + "cannot create dataset");
  ds.reset();
  set_attr(path, "unit", unit);
}
template void File::reserve<double>(const std::string&, const Shape&, const std::string&);
template void File::reserve<std::int64_t>(const std::string&, const Shape&, const std::string&);
template void File::reserve<std::int8_t>(const std::string&, const Shape&, const std::string&);
template void File::reserve<std::uint64_t>(const std::string&, const Shape&, const std::string&);

namespace {
// The 1-D dataset `path` of `length` elements of T, or an invalid handle.
template <class T>
Handle array_of(const File& f, const std::string& path, std::size_t length) {
  if (!f.exists(path) || f.is_group(path)) return Handle();
  Handle ds(H5Dopen2(f.id(), path.c_str(), H5P_DEFAULT));
  if (!ds.valid()) return Handle();
  Handle space(H5Dget_space(ds.get()));
  Handle type(H5Dget_type(ds.get()));
  hsize_t dims[1] = {0};
  if (H5Sget_simple_extent_ndims(space.get()) != 1 || H5Sget_simple_extent_dims(space.get(), dims, nullptr) != 1 ||
      dims[0] != length || H5Tequal(type.get(), native_type<T>()) <= 0)
    return Handle();
  return ds;
}

template <class T>
bool overwrite_impl(File& f, const std::string& path, const std::vector<T>& data) {
  const Handle ds = array_of<T>(f, path, data.size());
  if (!ds.valid()) return false;
  if (!data.empty() && H5Dwrite(ds.get(), native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) < 0)
    throw RunError(f.where(path) + "cannot write dataset");
  return true;
}
}  // namespace

bool File::overwrite(const std::string& p, const std::vector<double>& d) { return overwrite_impl(*this, p, d); }
template <class T>
bool File::holds_array(const std::string& path, std::int64_t length) const {
  return length >= 0 && array_of<T>(*this, path, std::size_t(length)).valid();
}
template bool File::holds_array<double>(const std::string&, std::int64_t) const;
template bool File::holds_array<std::int64_t>(const std::string&, std::int64_t) const;
bool File::overwrite(const std::string& p, const std::vector<std::int64_t>& d) { return overwrite_impl(*this, p, d); }

void File::write_growing(const std::string& path, const std::vector<double>& data, std::size_t kept,
                         const std::string& unit) {
  if (kept > 0 && kept <= data.size() && exists(path) && !is_group(path)) {
    Handle ds(H5Dopen2(id(), path.c_str(), H5P_DEFAULT));
    Handle space(H5Dget_space(ds.get()));
    hsize_t dims[1] = {0}, max[1] = {0};
    if (ds.valid() && H5Sget_simple_extent_ndims(space.get()) == 1 &&
        H5Sget_simple_extent_dims(space.get(), dims, max) == 1 && dims[0] == kept && max[0] == H5S_UNLIMITED) {
      if (kept == data.size()) return;
      const hsize_t rows[1] = {data.size()}, start[1] = {kept}, count[1] = {data.size() - kept};
      if (H5Dset_extent(ds.get(), rows) < 0) throw RunError(where(path) + "cannot extend dataset");
      Handle file_space(H5Dget_space(ds.get()));
      Handle memory(H5Screate_simple(1, count, nullptr));
      if (H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr) < 0 ||
          H5Dwrite(ds.get(), H5T_NATIVE_DOUBLE, memory.get(), file_space.get(), H5P_DEFAULT, data.data() + kept) < 0)
        throw RunError(where(path) + "cannot write dataset");
      return;
    }
  }
  ensure_group(parent_of(path));
  remove(path);
  const hsize_t rows[1] = {data.size()}, max[1] = {H5S_UNLIMITED}, chunk[1] = {256};
  Handle space(H5Screate_simple(1, rows, max));
  Handle dcpl = dataset_creation_plist();
  H5Pset_chunk(dcpl.get(), 1, chunk);
  Handle ds(H5Dcreate2(id(), path.c_str(), H5T_NATIVE_DOUBLE, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT));
  if (!ds.valid()) throw RunError(where(path) + "cannot create dataset");
  if (!data.empty() && H5Dwrite(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) < 0)
    throw RunError(where(path) + "cannot write dataset");
  ds.reset();
  set_attr(path, "unit", unit);
}

void File::write_strings(const std::string& path, const std::vector<std::string>& data) {
  ensure_group(parent_of(path));
  remove(path);
  Handle type = vlen_string_type();
  Handle space = dataspace_for({static_cast<std::int64_t>(data.size())});
  Handle dcpl = dataset_creation_plist();
  Handle ds(H5Dcreate2(id(), path.c_str(), type.get(), space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT));
  if (!ds.valid()) throw RunError(where(path) + "cannot create dataset");
  std::vector<const char*> ptrs;
  for (const auto& s : data) ptrs.push_back(s.c_str());
  if (!ptrs.empty() && H5Dwrite(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data()) < 0)
    throw RunError(where(path) + "cannot write dataset");
}

Shape File::shape_of(const std::string& path) const {
  if (!exists(path)) throw InputError(where(path) + "missing dataset");
  Handle ds(H5Dopen2(id(), path.c_str(), H5P_DEFAULT));
  if (!ds.valid()) throw InputError(where(path) + "expected a dataset");
  Handle space(H5Dget_space(ds.get()));
  const int rank = H5Sget_simple_extent_ndims(space.get());
  std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 0)));
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  return Shape(dims.begin(), dims.end());
}

namespace {
bool shape_matches(const Shape& actual, const Shape& expected) {
  if (actual.size() != expected.size()) return false;
  for (std::size_t i = 0; i < actual.size(); ++i)
    if (expected[i] != any && expected[i] != actual[i]) return false;
  return true;
}

template <class T>
std::vector<T> read_impl(const File& f, const std::string& path, const Shape& expected,
                         Shape* shape_out, H5T_class_t expected_class, const char* class_name) {
  const Shape shape = f.shape_of(path);
  if (!shape_matches(shape, expected))
    throw InputError(f.where(path) + "expected shape " + shape_to_string(expected) + ", found " +
                     shape_to_string(shape));
  Handle ds(H5Dopen2(f.id(), path.c_str(), H5P_DEFAULT));
  Handle type(H5Dget_type(ds.get()));
  if (H5Tget_class(type.get()) != expected_class)
    throw InputError(f.where(path) + "expected " + class_name + " data");
  std::vector<T> data(storable_count(f.id(), f.where(path), shape, sizeof(T)));
  if (!data.empty() &&
      H5Dread(ds.get(), native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) < 0)
    throw InputError(f.where(path) + "cannot read dataset (values out of range for " + class_name + "?)");
  if (shape_out) *shape_out = shape;
  return data;
}
}  // namespace

std::vector<double> File::read_doubles(const std::string& path, const Shape& expected,
                                       Shape* shape_out, bool allow_nonfinite) const {
  auto d = read_impl<double>(*this, path, expected, shape_out, H5T_FLOAT, "floating-point");
  if (!allow_nonfinite) {
    for (std::size_t i = 0; i < d.size(); ++i)
      if (!std::isfinite(d[i]))
        throw InputError(where(path) + "value " + std::to_string(i) + " is " +
                         (std::isnan(d[i]) ? "NaN" : "Inf") + ", expected finite values");
  }
  return d;
}
std::vector<std::int64_t> File::read_int64(const std::string& p, const Shape& e, Shape* s) const {
  return read_impl<std::int64_t>(*this, p, e, s, H5T_INTEGER, "integer");
}
std::vector<std::int32_t> File::read_int32(const std::string& p, const Shape& e, Shape* s) const {
  return read_impl<std::int32_t>(*this, p, e, s, H5T_INTEGER, "integer");
}
std::vector<std::int8_t> File::read_int8(const std::string& p, const Shape& e, Shape* s) const {
  return read_impl<std::int8_t>(*this, p, e, s, H5T_INTEGER, "integer");
}
std::vector<std::uint64_t> File::read_uint64(const std::string& p, const Shape& e, Shape* s) const {
  return read_impl<std::uint64_t>(*this, p, e, s, H5T_INTEGER, "integer");
}

std::vector<std::string> File::read_strings(const std::string& path) const {
  const Shape shape = shape_of(path);
  if (shape.size() != 1) throw InputError(where(path) + "expected a 1-D list of strings");
  Handle ds(H5Dopen2(id(), path.c_str(), H5P_DEFAULT));
  Handle ftype(H5Dget_type(ds.get()));
  if (H5Tget_class(ftype.get()) != H5T_STRING) throw InputError(where(path) + "expected string data");
  Handle type = vlen_string_type();
  std::vector<char*> ptrs(storable_count(id(), where(path), shape, 16), nullptr);
  if (!ptrs.empty() && H5Dread(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data()) < 0)
    throw InputError(where(path) + "cannot read strings (expected variable-length UTF-8)");
  std::vector<std::string> out;
  for (char* p : ptrs) out.emplace_back(p ? p : "");
  if (!ptrs.empty()) {
    Handle space(H5Dget_space(ds.get()));
    H5Dvlen_reclaim(type.get(), space.get(), H5P_DEFAULT, ptrs.data());
  }
  return out;
}

// ---- attributes

namespace {
Handle open_object(const File& f, const std::string& object) {
  if (!f.exists(object)) throw InputError(f.where(object) + "missing object");
  Handle o(H5Oopen(f.id(), object.c_str(), H5P_DEFAULT));
  if (!o.valid()) throw InputError(f.where(object) + "cannot open object");
  return o;
}

void write_attr(File& f, const std::string& object, const std::string& name, hid_t type,
                const Shape& shape, const void* data) {
  Handle o = open_object(f, object);
  if (H5Aexists(o.get(), name.c_str()) > 0) H5Adelete(o.get(), name.c_str());
  // HDF5 attributes cannot have a zero-sized simple dataspace: an empty list is a null one.
  Handle space = (shape.size() == 1 && shape[0] == 0) ? Handle(H5Screate(H5S_NULL)) : dataspace_for(shape);
  Handle a(H5Acreate2(o.get(), name.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT));
  const bool empty = shape.size() == 1 && shape[0] == 0;
  if (!a.valid() || (!empty && H5Awrite(a.get(), type, data) < 0))
    throw RunError(f.where(object) + "cannot write attribute '" + name + "'");
}

Handle open_attr(const File& f, const std::string& object, const std::string& name) {
  Handle o = open_object(f, object);
  if (H5Aexists(o.get(), name.c_str()) <= 0)
    throw InputError(f.where(object) + "missing attribute '" + name + "'");
  return Handle(H5Aopen(o.get(), name.c_str(), H5P_DEFAULT));
}

Shape attr_shape(const Handle& a) {
  Handle space(H5Aget_space(a.get()));
  if (H5Sget_simple_extent_type(space.get()) == H5S_NULL) return Shape{0};
  const int rank = H5Sget_simple_extent_ndims(space.get());
  std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 0)));
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  return Shape(dims.begin(), dims.end());
}
}  // namespace

void File::set_attr(const std::string& object, const std::string& name, const std::string& value) {
  Handle type = vlen_string_type();
  const char* p = value.c_str();
  write_attr(*this, object, name, type.get(), {}, &p);
}
void File::set_attr(const std::string& object, const std::string& name, double value) {
  write_attr(*this, object, name, H5T_NATIVE_DOUBLE, {}, &value);
}
void File::set_attr(const std::string& object, const std::string& name, std::int64_t value) {
  write_attr(*this, object, name, H5T_NATIVE_INT64, {}, &value);
}
void File::set_attr(const std::string& object, const std::string& name, const std::vector<double>& value) {
  write_attr(*this, object, name, H5T_NATIVE_DOUBLE, {static_cast<std::int64_t>(value.size())}, value.data());
}
void File::set_attr(const std::string& object, const std::string& name,
                    const std::vector<std::string>& value) {
  Handle type = vlen_string_type();
  std::vector<const char*> ptrs;
  for (const auto& s : value) ptrs.push_back(s.c_str());
  write_attr(*this, object, name, type.get(), {static_cast<std::int64_t>(value.size())}, ptrs.data());
}

bool File::has_attr(const std::string& object, const std::string& name) const {
  if (!exists(object)) return false;
  Handle o(H5Oopen(id(), object.c_str(), H5P_DEFAULT));
  return o.valid() && H5Aexists(o.get(), name.c_str()) > 0;
}

std::string File::attr_string(const std::string& object, const std::string& name) const {
  Handle a = open_attr(*this, object, name);
  Handle ftype(H5Aget_type(a.get()));
  if (H5Tget_class(ftype.get()) != H5T_STRING || !attr_shape(a).empty())
    throw InputError(where(object) + "attribute '" + name + "': expected a string");
  if (H5Tis_variable_str(ftype.get()) > 0) {
    Handle type = vlen_string_type();
    char* p = nullptr;
    H5Aread(a.get(), type.get(), &p);
    std::string s = p ? p : "";
    H5free_memory(p);
    return s;
  }
  const std::size_t n = H5Tget_size(ftype.get());  // fixed-length strings (h5py's np.bytes_)
  std::string s(n, '\0');
  H5Aread(a.get(), ftype.get(), s.data());
  s.resize(std::strlen(s.c_str()));
  return s;
}

double File::attr_double(const std::string& object, const std::string& name) const {
  Handle a = open_attr(*this, object, name);
  Handle ftype(H5Aget_type(a.get()));
  const auto cls = H5Tget_class(ftype.get());
  if ((cls != H5T_FLOAT && cls != H5T_INTEGER) || !attr_shape(a).empty())
    throw InputError(where(object) + "attribute '" + name + "': expected a number");
  double v = 0;
  H5Aread(a.get(), H5T_NATIVE_DOUBLE, &v);
  return v;
}

std::int64_t File::attr_int(const std::string& object, const std::string& name) const {
  Handle a = open_attr(*this, object, name);
  Handle ftype(H5Aget_type(a.get()));
  if (H5Tget_class(ftype.get()) != H5T_INTEGER || !attr_shape(a).empty())
    throw InputError(where(object) + "attribute '" + name + "': expected an integer");
  std::int64_t v = 0;
  H5Aread(a.get(), H5T_NATIVE_INT64, &v);
  return v;
}

std::vector<double> File::attr_doubles(const std::string& object, const std::string& name) const {
  Handle a = open_attr(*this, object, name);
  const Shape s = attr_shape(a);
  std::vector<double> v(s.empty() ? 1 : storable_count(id(), where(object) + "attribute '" + name + "': ", s, 8));
  if (!v.empty()) H5Aread(a.get(), H5T_NATIVE_DOUBLE, v.data());
  return v;
}

std::vector<std::string> File::attr_strings(const std::string& object, const std::string& name) const {
  Handle a = open_attr(*this, object, name);
  Handle ftype(H5Aget_type(a.get()));
  const Shape s = attr_shape(a);
  if (H5Tget_class(ftype.get()) != H5T_STRING || s.size() != 1)
    throw InputError(where(object) + "attribute '" + name + "': expected a list of strings");
  Handle type = vlen_string_type();
  std::vector<char*> ptrs(storable_count(id(), where(object) + "attribute '" + name + "': ", s, 16), nullptr);
  if (!ptrs.empty()) H5Aread(a.get(), type.get(), ptrs.data());
  std::vector<std::string> out;
  for (char* p : ptrs) {
    out.emplace_back(p ? p : "");
    H5free_memory(p);
  }
  return out;
}



// ---------------------------------------------------------------- SharedFile

#ifdef H5_HAVE_PARALLEL
bool SharedFile::available() { return true; }

SharedFile::SharedFile(const fs::path& path) : path_(path) {
  silence_hdf5_errors();
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS));
  H5Pset_fapl_mpio(fapl.get(), MPI_COMM_WORLD, MPI_INFO_NULL);
  H5Pset_file_locking(fapl.get(), 0, 1);  // as File::open_rw(path, false): the writer locks its files itself
  const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDWR, fapl.get());
  if (id < 0) throw RunError(path.string() + ": cannot open HDF5 file on every process (MPI-IO)");
  handle_ = Handle(id);
}

template <class T>
void SharedFile::write_rows(const std::string& path, const std::vector<T>& rows, std::int64_t first_row) {
  const std::string where = path_.string() + ": " + path + ": ";
  Handle ds(H5Dopen2(handle_.get(), path.c_str(), H5P_DEFAULT));
  if (!ds.valid()) throw RunError(where + "no such dataset to write rows into");
  Handle file_space(H5Dget_space(ds.get()));
  const int rank = H5Sget_simple_extent_ndims(file_space.get());
  std::vector<hsize_t> dims(std::size_t(rank > 0 ? rank : 0));
  if (rank < 1 || H5Sget_simple_extent_dims(file_space.get(), dims.data(), nullptr) != rank)
    throw RunError(where + "not an array of rows");
  hsize_t width = 1;
  for (int d = 1; d < rank; ++d) width *= dims[std::size_t(d)];
  const hsize_t count = width ? rows.size() / width : 0;
  if (count * width != rows.size() || first_row < 0 || hsize_t(first_row) + count > dims[0])
    throw RunError(where + "internal error: " + std::to_string(rows.size()) + " values at row " +
                   std::to_string(first_row) + " do not fit " + std::to_string(dims[0]) + " rows of " +
                   std::to_string(width));
  std::vector<hsize_t> start(dims.size(), 0), extent = dims;
  start[0] = hsize_t(first_row);
  extent[0] = count;
  Handle memory(H5Screate_simple(rank, extent.data(), nullptr));
  if (count == 0) {  // a process without rows still takes part in the collective write
    H5Sselect_none(file_space.get());
    H5Sselect_none(memory.get());
  } else {
    H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start.data(), nullptr, extent.data(), nullptr);
  }
  Handle transfer(H5Pcreate(H5P_DATASET_XFER));
  H5Pset_dxpl_mpio(transfer.get(), H5FD_MPIO_COLLECTIVE);
  if (H5Dwrite(ds.get(), native_type<T>(), memory.get(), file_space.get(), transfer.get(), rows.data()) < 0)
    throw RunError(where + "cannot write this process's rows (disk full or file-size limit?)");
}

void SharedFile::close() {
  if (!handle_.valid()) return;
  if (H5Fclose(handle_.release()) < 0)
    throw RunError(path_.string() + ": cannot write HDF5 file (disk full or file-size limit?)");
}
#else
bool SharedFile::available() { return false; }

SharedFile::SharedFile(const fs::path& path) : path_(path) {
  throw RunError(path.string() + ": writing from several processes needs the MPI build (parallel HDF5)");
}

template <class T>
void SharedFile::write_rows(const std::string&, const std::vector<T>&, std::int64_t) {}

void SharedFile::close() {}
#endif

SharedFile::~SharedFile() {
  try {
    close();
  } catch (const std::exception&) {
  }
}

template void SharedFile::write_rows<double>(const std::string&, const std::vector<double>&, std::int64_t);
template void SharedFile::write_rows<std::int64_t>(const std::string&, const std::vector<std::int64_t>&, std::int64_t);
template void SharedFile::write_rows<std::int8_t>(const std::string&, const std::vector<std::int8_t>&, std::int64_t);
template void SharedFile::write_rows<std::uint64_t>(const std::string&, const std::vector<std::uint64_t>&, std::int64_t);

}  // namespace solidus::h5
