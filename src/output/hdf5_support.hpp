#pragma once
// Internals of the HDF5 writers: owning handles, return-code checks that throw, and the few
// dataset and attribute shapes the snapshot files use. Every failure becomes a
// std::runtime_error carrying HDF5's own error stack (which names the file and errno).
#include <hdf5.h>

#include <cstddef>
#include <string>
#include <vector>

namespace capsph::impl {

// Turns off HDF5's printing of its error stack to stderr while alive (the stack goes into the
// exception message instead) and restores the previous handler afterwards.
class Hdf5ErrorScope {
 public:
  Hdf5ErrorScope();
  ~Hdf5ErrorScope();
  Hdf5ErrorScope(const Hdf5ErrorScope&) = delete;
  Hdf5ErrorScope& operator=(const Hdf5ErrorScope&) = delete;

 private:
  H5E_auto2_t old_func_ = nullptr;
  void* old_data_ = nullptr;
  bool restore_ = false;
};

// Throws std::runtime_error("<what> failed: <HDF5 error stack>") and clears the stack.
[[noreturn]] void throw_hdf5_error(const std::string& what);

// An owned HDF5 identifier (file, group, dataset, dataspace, datatype, attribute, property list).
// close() reports failure; the destructor closes silently (it runs on error paths).
class Hdf5Handle {
 public:
  Hdf5Handle() = default;
  // Takes ownership of `id`; a negative id means the call failed: throws naming `what`.
  Hdf5Handle(hid_t id, const std::string& what);
  ~Hdf5Handle() { reset(); }
  Hdf5Handle(Hdf5Handle&& other) noexcept : id_(other.id_) { other.id_ = -1; }
  Hdf5Handle& operator=(Hdf5Handle&& other) noexcept;
  Hdf5Handle(const Hdf5Handle&) = delete;
  Hdf5Handle& operator=(const Hdf5Handle&) = delete;

  hid_t get() const { return id_; }
  operator hid_t() const { return id_; }
  void close(const std::string& what);  // closes now, throwing on failure
  void reset();                         // closes now, ignoring failure

 private:
  hid_t id_ = -1;
};

// An HDF5 file built in memory (the core driver without a backing store) and copied out as
// bytes when complete, so the caller writes the bytes atomically with its own error checks
// (HDF5 1.10 cannot always close a file whose disk write failed).
class InMemoryHdf5File {
 public:
  InMemoryHdf5File(const std::string& name, std::size_t initial_bytes);
  operator hid_t() const { return file_; }
  // Flushes, copies the file image out and closes the file.
  std::vector<char> finish();

 private:
  Hdf5Handle access_, file_;
};

// Throws (naming `what`) if an herr_t status is negative.
inline void check_status(herr_t status, const std::string& what) {
  if (status < 0) throw_hdf5_error(what);
}

// A scalar string as fixed-length, NUL-terminated UTF-8 (h5py reads it as bytes; .decode()).
void write_string_dataset(hid_t loc, const std::string& name, const std::string& value);
void write_string_attribute(hid_t loc, const std::string& name, const std::string& value);
// A 1-D array of strings, fixed-length (the longest + 1), NUL-terminated UTF-8.
void write_string_array_dataset(hid_t loc, const std::string& name,
                                const std::vector<std::string>& values);
// Scalars: `file_type` is e.g. H5T_IEEE_F64LE, H5T_STD_I64LE; `memory_type` matches *value.
void write_scalar_dataset(hid_t loc, const std::string& name, hid_t file_type, hid_t memory_type,
                          const void* value);
void write_scalar_attribute(hid_t loc, const std::string& name, hid_t file_type, hid_t memory_type,
                            const void* value);
// A contiguous array of the given shape (rows-major, as C stores it).
void write_array_dataset(hid_t loc, const std::string& name, const std::vector<hsize_t>& shape,
                         hid_t file_type, hid_t memory_type, const void* data);

}  // namespace capsph::impl
