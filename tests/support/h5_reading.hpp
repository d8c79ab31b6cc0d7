#pragma once
// Minimal HDF5 reading for the output tests, with the C API as a user without capsph would read
// the files: an owning handle, shapes, attributes, datasets and strings. Failures are test
// failures (EXPECT), never exceptions.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstring>
#include <string>
#include <vector>

namespace capsph::testing {

struct H5 {
  hid_t id;
  explicit H5(hid_t i) : id(i) { EXPECT_GE(i, 0); }
  ~H5() {
    if (id >= 0) H5Idec_ref(id);
  }
  H5(const H5&) = delete;
  H5& operator=(const H5&) = delete;
  operator hid_t() const { return id; }
};

inline std::vector<hsize_t> dims_of(hid_t set) {
  H5 space(H5Dget_space(set));
  std::vector<hsize_t> dims(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  return dims;
}

template <class T>
T read_attribute(hid_t loc, const char* name, hid_t memory_type) {
  H5 attribute(H5Aopen(loc, name, H5P_DEFAULT));
  T value{};
  EXPECT_GE(H5Aread(attribute, memory_type, &value), 0);
  return value;
}

// A whole dataset; `dims` receives its shape.
template <class T>
std::vector<T> read_dataset(hid_t loc, const std::string& path, hid_t memory_type,
                            std::vector<hsize_t>& dims) {
  H5 set(H5Dopen2(loc, path.c_str(), H5P_DEFAULT));
  dims = dims_of(set);
  std::size_t count = 1;
  for (hsize_t d : dims) count *= d;
  std::vector<T> values(count);
  if (count > 0) {
    EXPECT_GE(H5Dread(set, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), 0) << path;
  }
  return values;
}

// A scalar string dataset (UTF-8, NUL-terminated).
inline std::string read_string(hid_t loc, const char* name) {
  H5 set(H5Dopen2(loc, name, H5P_DEFAULT));
  H5 type(H5Dget_type(set));
  EXPECT_EQ(H5Tget_class(type), H5T_STRING);
  EXPECT_EQ(H5Tget_cset(type), H5T_CSET_UTF8);
  std::string value(H5Tget_size(type), '\0');
  EXPECT_GE(H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, value.data()), 0);
  return value.substr(0, value.find('\0'));
}

// A 1-D dataset of fixed-length strings.
inline std::vector<std::string> read_strings(hid_t loc, const char* path) {
  H5 set(H5Dopen2(loc, path, H5P_DEFAULT));
  H5 type(H5Dget_type(set));
  H5 space(H5Dget_space(set));
  const std::size_t n = static_cast<std::size_t>(H5Sget_simple_extent_npoints(space));
  const std::size_t size = H5Tget_size(type);
  std::vector<char> packed(n * size + 1, '\0');
  if (n > 0) {
    EXPECT_GE(H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, packed.data()), 0);
  }
  std::vector<std::string> names;
  for (std::size_t k = 0; k < n; ++k)
    names.emplace_back(packed.data() + k * size, strnlen(packed.data() + k * size, size));
  return names;
}

inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace capsph::testing
