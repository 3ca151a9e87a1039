#pragma once
// A thin RAII layer over the HDF5 C API: files, groups, datasets and attributes, with the
// checks our readers need (shape, finiteness) turned into InputError messages that name the
// file, the dataset and what was expected. Every object is created with timestamps off
// (H5Pset_obj_track_times) so equal runs give h5diff-equal files.
#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace solidus::h5 {

// Owns an hid_t and closes it with the right H5*close.
class Handle {
 public:
  Handle() = default;
  explicit Handle(hid_t id) : id_(id) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : id_(o.id_) { o.id_ = H5I_INVALID_HID; }
  Handle& operator=(Handle&& o) noexcept;
  ~Handle() { reset(); }
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  void reset();
  // Gives up ownership: the caller closes the id (and can check that the close succeeded).
  hid_t release() {
    const hid_t id = id_;
    id_ = H5I_INVALID_HID;
    return id;
  }

 private:
  hid_t id_ = H5I_INVALID_HID;
};

// Any dimension may be `any` in an expected shape.
inline constexpr std::int64_t any = -1;
using Shape = std::vector<std::int64_t>;
std::string shape_to_string(const Shape& s);

class File {
 public:
  // Creates (truncates) a file for writing. `file_locking` false: without libhdf5's flock on it
  // (io::CheckpointWriter locks its files itself, and a reader's shared lock must not stop it).
  static File create(const std::filesystem::path& path, bool file_locking = true);
  // Opens read-only; InputError if missing or not HDF5.
  static File open_read(const std::filesystem::path& path);
  // Opens read-write (append a snapshot to an unfinished output).
  static File open_rw(const std::filesystem::path& path, bool file_locking = true);

  const std::filesystem::path& path() const { return path_; }
  hid_t id() const { return handle_.get(); }
  // Both throw RunError when HDF5 cannot write what it holds (a full disk, a file-size limit):
  // a write that fails often shows only here, when the cached data reaches the file.
  void flush();
  void close();

  bool exists(const std::string& object_path) const;  // groups or datasets; intermediate groups allowed missing
  bool is_group(const std::string& object_path) const;
  // Creates the group and every missing parent.
  void ensure_group(const std::string& group_path);
  // Names of the direct children of a group (sorted by name as HDF5 stores them).
  std::vector<std::string> children(const std::string& group_path) const;
  void remove(const std::string& object_path);

  // ---- datasets: row-major data of the given shape; `unit` is stored as attribute "unit".
  void write(const std::string& path, const std::vector<double>& data, const Shape& shape,
             const std::string& unit);
  void write(const std::string& path, const std::vector<float>& data, const Shape& shape,
             const std::string& unit);
  void write(const std::string& path, const std::vector<std::int64_t>& data, const Shape& shape,
             const std::string& unit = "1");
  void write(const std::string& path, const std::vector<std::int32_t>& data, const Shape& shape,
             const std::string& unit = "1");
  void write(const std::string& path, const std::vector<std::int8_t>& data, const Shape& shape,
             const std::string& unit = "1");
  void write(const std::string& path, const std::vector<std::uint64_t>& data, const Shape& shape,
             const std::string& unit = "1");
  void write_strings(const std::string& path, const std::vector<std::string>& data);
  // A dataset of `shape` whose data come later, by rows, from every process of a run
  // (SharedFile::write_rows): its storage is allocated now, in one piece (T as for write()).
  template <class T>
  void reserve(const std::string& path, const Shape& shape, const std::string& unit = "1");
  // Writes `data` over an existing 1-D dataset of its length and type, in place; false (nothing
  // written) when there is none such.
  bool overwrite(const std::string& path, const std::vector<double>& data);
  // True where `path` is a 1-D dataset of `length` elements of T (what overwrite() would take).
  template <class T>
  bool holds_array(const std::string& path, std::int64_t length) const;
  bool overwrite(const std::string& path, const std::vector<std::int64_t>& data);
  // A 1-D column that grows (a series): chunked, extendible. When `path` is such a dataset of
  // exactly `kept` rows, those are taken to be data[0, kept) and only the rest is written;
  // otherwise the dataset is made anew from all of `data` (attribute unit).
  void write_growing(const std::string& path, const std::vector<double>& data, std::size_t kept,
                     const std::string& unit);

  // Reads a dataset, checking its shape against `expected` (any = free dimension) and, for
  // floating data, that every value is finite unless allow_nonfinite. The actual shape is
  // returned through `shape_out`. Errors name the file and dataset.
  std::vector<double> read_doubles(const std::string& path, const Shape& expected,
                                   Shape* shape_out = nullptr, bool allow_nonfinite = false) const;
  std::vector<std::int64_t> read_int64(const std::string& path, const Shape& expected,
                                       Shape* shape_out = nullptr) const;
  std::vector<std::int32_t> read_int32(const std::string& path, const Shape& expected,
                                       Shape* shape_out = nullptr) const;
  std::vector<std::int8_t> read_int8(const std::string& path, const Shape& expected,
                                     Shape* shape_out = nullptr) const;
  std::vector<std::uint64_t> read_uint64(const std::string& path, const Shape& expected,
                                         Shape* shape_out = nullptr) const;
  std::vector<std::string> read_strings(const std::string& path) const;
  Shape shape_of(const std::string& path) const;

  // ---- attributes on any object ("/" for the root).
  void set_attr(const std::string& object, const std::string& name, const std::string& value);
  void set_attr(const std::string& object, const std::string& name, double value);
  void set_attr(const std::string& object, const std::string& name, std::int64_t value);
  void set_attr(const std::string& object, const std::string& name, const std::vector<double>& value);
  void set_attr(const std::string& object, const std::string& name,
                const std::vector<std::string>& value);
  bool has_attr(const std::string& object, const std::string& name) const;
  std::string attr_string(const std::string& object, const std::string& name) const;
  double attr_double(const std::string& object, const std::string& name) const;
  std::int64_t attr_int(const std::string& object, const std::string& name) const;
  std::vector<double> attr_doubles(const std::string& object, const std::string& name) const;
  std::vector<std::string> attr_strings(const std::string& object, const std::string& name) const;

  // "file.h5: /mesh/nodes: " — the prefix of every error message about an object.
  std::string where(const std::string& object) const;

 private:
  File(Handle h, std::filesystem::path p) : handle_(std::move(h)), path_(std::move(p)) {}
  Handle handle_;
  std::filesystem::path path_;
};

// A file that every process of an MPI run has open at once (parallel HDF5 over MPI-IO, in the
// MPI build): each writes its own rows of datasets that exist at their full length, reserved
// by File::reserve while one process had the file open alone. Only raw data is written through
// it, never metadata (libhdf5 wants every change of metadata collective and identical). Every
// call is collective: each process of MPI_COMM_WORLD makes it, in the same order.
class SharedFile {
 public:
  // True where libhdf5 is the parallel one (the MPI build).
  static bool available();
  // Opens an existing file read-write on every process; RunError where it cannot.
  explicit SharedFile(const std::filesystem::path& path);
  SharedFile(const SharedFile&) = delete;
  SharedFile& operator=(const SharedFile&) = delete;
  ~SharedFile();
  // `rows` (row-major, whole rows of the dataset) are its rows [first_row, first_row + count)
  // (a process may hold none). T as for File::write.
  template <class T>
  void write_rows(const std::string& path, const std::vector<T>& rows, std::int64_t first_row);
  // RunError when what was written cannot reach the file.
  void close();

 private:
  Handle handle_;
  std::filesystem::path path_;
};

}  // namespace solidus::h5
