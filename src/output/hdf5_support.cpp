#include "output/hdf5_support.hpp"

#include <algorithm>
#include <stdexcept>

namespace capsph::impl {

Hdf5ErrorScope::Hdf5ErrorScope() {
  if (H5Eget_auto2(H5E_DEFAULT, &old_func_, &old_data_) >= 0)
    restore_ = H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr) >= 0;
}

Hdf5ErrorScope::~Hdf5ErrorScope() {
  if (restore_) H5Eset_auto2(H5E_DEFAULT, old_func_, old_data_);
}

namespace {

// Collects the stack innermost first: the innermost entry is the cause (e.g. "unable to open
// file: name = '...', errno = 13, error message = 'Permission denied'").
herr_t collect_error(unsigned, const H5E_error2_t* error, void* data) {
  auto& text = *static_cast<std::string*>(data);
  if (!text.empty()) text += " <- ";
  text += std::string(error->func_name ? error->func_name : "?") + ": " +
          (error->desc ? error->desc : "?");
  char minor[160] = "";
  if (H5Eget_msg(error->min_num, nullptr, minor, sizeof minor) > 0)
    text += std::string(" (") + minor + ")";
  return 0;
}

}  // namespace

void throw_hdf5_error(const std::string& what) {
  std::string stack;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, collect_error, &stack);
  H5Eclear2(H5E_DEFAULT);
  throw std::runtime_error(what + " failed" + (stack.empty() ? "" : ": " + stack));
}

Hdf5Handle::Hdf5Handle(hid_t id, const std::string& what) : id_(id) {
  if (id < 0) throw_hdf5_error(what);
}

Hdf5Handle& Hdf5Handle::operator=(Hdf5Handle&& other) noexcept {
  if (this != &other) {
    reset();
    id_ = other.id_;
    other.id_ = -1;
  }
  return *this;
}

namespace {

// The close function of the id's kind: H5Fclose reports a failed final flush, so a file that
// did not reach the disk completely is an error, not a silent truncation.
herr_t close_id(hid_t id) {
  switch (H5Iget_type(id)) {
    case H5I_FILE:
      return H5Fclose(id);
    case H5I_GROUP:
      return H5Gclose(id);
    case H5I_DATASET:
      return H5Dclose(id);
    case H5I_DATASPACE:
      return H5Sclose(id);
    case H5I_DATATYPE:
      return H5Tclose(id);
    case H5I_ATTR:
      return H5Aclose(id);
    case H5I_GENPROP_LST:
      return H5Pclose(id);
    default:
      return H5Idec_ref(id) < 0 ? -1 : 0;
  }
}

}  // namespace

void Hdf5Handle::close(const std::string& what) {
  if (id_ < 0) return;
  const hid_t id = id_;
  id_ = -1;
  check_status(close_id(id), what);
}

void Hdf5Handle::reset() {
  if (id_ < 0) return;
  close_id(id_);
  id_ = -1;
  H5Eclear2(H5E_DEFAULT);
}

namespace {

Hdf5Handle string_type(std::size_t length, const std::string& what) {
  Hdf5Handle type(H5Tcopy(H5T_C_S1), what + ": H5Tcopy");
  // One extra byte for the terminating NUL (and so a non-empty type for an empty string).
  check_status(H5Tset_size(type, length + 1), what + ": H5Tset_size");
  check_status(H5Tset_strpad(type, H5T_STR_NULLTERM), what + ": H5Tset_strpad");
  check_status(H5Tset_cset(type, H5T_CSET_UTF8), what + ": H5Tset_cset");
  return type;
}

}  // namespace

void write_string_dataset(hid_t loc, const std::string& name, const std::string& value) {
  const std::string what = "writing string dataset '" + name + "'";
  Hdf5Handle type = string_type(value.size(), what);
  Hdf5Handle space(H5Screate(H5S_SCALAR), what + ": H5Screate");
  Hdf5Handle set(H5Dcreate2(loc, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                 what + ": H5Dcreate2");
  check_status(H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, value.c_str()),
               what + ": H5Dwrite");
  set.close(what + ": H5Dclose");
  space.close(what + ": H5Sclose");
  type.close(what + ": H5Tclose");
}

void write_string_attribute(hid_t loc, const std::string& name, const std::string& value) {
  const std::string what = "writing string attribute '" + name + "'";
  Hdf5Handle type = string_type(value.size(), what);
  Hdf5Handle space(H5Screate(H5S_SCALAR), what + ": H5Screate");
  Hdf5Handle attribute(H5Acreate2(loc, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT),
                       what + ": H5Acreate2");
  check_status(H5Awrite(attribute, type, value.c_str()), what + ": H5Awrite");
  attribute.close(what + ": H5Aclose");
  space.close(what + ": H5Sclose");
  type.close(what + ": H5Tclose");
}

void write_string_array_dataset(hid_t loc, const std::string& name,
                                const std::vector<std::string>& values) {
  const std::string what = "writing string dataset '" + name + "'";
  std::size_t longest = 0;
  for (const std::string& v : values) longest = std::max(longest, v.size());
  std::vector<char> packed(values.size() * (longest + 1), '\0');
  for (std::size_t k = 0; k < values.size(); ++k)
    values[k].copy(packed.data() + k * (longest + 1), values[k].size());
  Hdf5Handle type = string_type(longest, what);
  write_array_dataset(loc, name, {static_cast<hsize_t>(values.size())}, type, type, packed.data());
  type.close(what + ": H5Tclose");
}

void write_scalar_dataset(hid_t loc, const std::string& name, hid_t file_type, hid_t memory_type,
                          const void* value) {
  write_array_dataset(loc, name, {}, file_type, memory_type, value);
}

void write_scalar_attribute(hid_t loc, const std::string& name, hid_t file_type, hid_t memory_type,
                            const void* value) {
  const std::string what = "writing attribute '" + name + "'";
  Hdf5Handle space(H5Screate(H5S_SCALAR), what + ": H5Screate");
  Hdf5Handle attribute(H5Acreate2(loc, name.c_str(), file_type, space, H5P_DEFAULT, H5P_DEFAULT),
                       what + ": H5Acreate2");
  check_status(H5Awrite(attribute, memory_type, value), what + ": H5Awrite");
  attribute.close(what + ": H5Aclose");
  space.close(what + ": H5Sclose");
}

void write_array_dataset(hid_t loc, const std::string& name, const std::vector<hsize_t>& shape,
                         hid_t file_type, hid_t memory_type, const void* data) {
  const std::string what = "writing dataset '" + name + "'";
  Hdf5Handle space(shape.empty()
                       ? H5Screate(H5S_SCALAR)
                       : H5Screate_simple(static_cast<int>(shape.size()), shape.data(), nullptr),
                   what + ": H5Screate");
  Hdf5Handle set(
      H5Dcreate2(loc, name.c_str(), file_type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
      what + ": H5Dcreate2");
  hsize_t count = 1;
  for (hsize_t extent : shape) count *= extent;
  if (count > 0)
    check_status(H5Dwrite(set, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
                 what + ": H5Dwrite");
  set.close(what + ": H5Dclose");
  space.close(what + ": H5Sclose");
}

InMemoryHdf5File::InMemoryHdf5File(const std::string& name, std::size_t initial_bytes)
    : access_(H5Pcreate(H5P_FILE_ACCESS), "H5Pcreate") {
  check_status(H5Pset_fapl_core(access_, initial_bytes, /*backing_store=*/0), "H5Pset_fapl_core");
  file_ = Hdf5Handle(H5Fcreate(name.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access_),
                     "creating the in-memory HDF5 file");
}

std::vector<char> InMemoryHdf5File::finish() {
  // The metadata cache must be written into the image before it is copied out.
  check_status(H5Fflush(file_, H5F_SCOPE_GLOBAL), "H5Fflush");
  const ssize_t size = H5Fget_file_image(file_, nullptr, 0);
  if (size <= 0) throw_hdf5_error("H5Fget_file_image (size)");
  std::vector<char> image(static_cast<std::size_t>(size));
  if (H5Fget_file_image(file_, image.data(), image.size()) != size)
    throw_hdf5_error("H5Fget_file_image");
  file_.close("closing the in-memory HDF5 file");
  access_.close("closing the file access property list");
  return image;
}

}  // namespace capsph::impl
