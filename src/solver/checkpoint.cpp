// Checkpoint files: the writer builds an HDF5 file image in memory and writes it atomically,
// as the snapshot writer does (a disk error then never reaches HDF5); the reader checks the
// format and every dataset's shape before reading it into the native type it was written from,
// so every value comes back bit for bit.
//
// Over 400 lines: one writer and one reader of the same file layout, kept side by side so that
// every dataset's name, type and shape is written and checked in one place.
#include "solver/checkpoint.hpp"

#include "output/atomic_file.hpp"
#include "output/hdf5_support.hpp"
#include "output/profiling_region.hpp"
#include "scene/scene_description.hpp"

#include <cstdio>
#include <cstring>
#include <sstream>
#include <type_traits>

namespace capsph {

namespace fs = std::filesystem;
using impl::check_status;
using impl::Hdf5Handle;

namespace {

constexpr const char* format_name = "capsph-checkpoint";
constexpr int format_version = 2;  // 2: the neighbour list's binned positions in /solver

// Stored and native types of the values a checkpoint holds: every one is written in the type it
// has in memory (doubles as float64, ints as int32, counters as int64), so nothing is rounded.
template <class T>
hid_t native_type() {
  if constexpr (std::is_same_v<T, double>)
    return H5T_NATIVE_DOUBLE;
  else if constexpr (std::is_same_v<T, int>)
    return H5T_NATIVE_INT;
  else if constexpr (std::is_same_v<T, long long>)
    return H5T_NATIVE_LLONG;
  else
    static_assert(sizeof(T) == 0, "no checkpoint type for this value type");
}
template <class T>
hid_t stored_type() {
  if constexpr (std::is_same_v<T, double>)
    return H5T_IEEE_F64LE;
  else if constexpr (std::is_same_v<T, int>)
    return H5T_STD_I32LE;
  else
    return H5T_STD_I64LE;
}

// ---------------------------------------------------------------------------------- writing

template <class T>
void write_scalar(hid_t loc, const char* name, T value) {
  impl::write_scalar_dataset(loc, name, stored_type<T>(), native_type<T>(), &value);
}

template <class T>
void write_vector(hid_t loc, const char* name, const std::vector<T>& values) {
  impl::write_array_dataset(loc, name, {static_cast<hsize_t>(values.size())}, stored_type<T>(),
                            native_type<T>(), values.data());
}

Hdf5Handle create_group(hid_t loc, const char* name) {
  return Hdf5Handle(H5Gcreate2(loc, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                    std::string("creating group '") + name + "'");
}

// A list of strings as a group of scalar string datasets named 000000, 000001, ...
void write_string_list(hid_t loc, const char* name, const std::vector<std::string>& values) {
  Hdf5Handle group = create_group(loc, name);
  for (std::size_t k = 0; k < values.size(); ++k) {
    char key[24];
    std::snprintf(key, sizeof key, "%06zu", k);
    impl::write_string_dataset(group, key, values[k]);
  }
  group.close(std::string("closing group '") + name + "'");
}

void write_run_group(hid_t file, const RunInfo& info) {
  Hdf5Handle group = create_group(file, "run");
  visit_run_info(info, [&group](const char* key, const auto& value) {
    using T = std::decay_t<decltype(value)>;
    if constexpr (std::is_same_v<T, std::string>)
      impl::write_string_dataset(group, key, value);
    else
      write_scalar<int>(group, key, value);
  });
  group.close("closing group /run");
}

void write_fields(hid_t file, const ParticleState<Kokkos::HostSpace>& state) {
  const std::size_t n = state.size();
  Hdf5Handle fields = create_group(file, "fields");
  state.for_each_field([&](const char* name, const auto& view) {
    using T = typename std::decay_t<decltype(view)>::non_const_value_type;
    if (view.extent(0) != n || (n > 0 && !view.span_is_contiguous()))
      throw std::runtime_error("field '" + std::string(name) + "' has " +
                               std::to_string(view.extent(0)) + " entries, expected " +
                               std::to_string(n));
    impl::write_array_dataset(fields, name, {static_cast<hsize_t>(n)}, stored_type<T>(),
                              native_type<T>(), view.data());
  });
  fields.close("closing group /fields");
}

std::vector<char> checkpoint_image(const fs::path& path, const Checkpoint& c, const RunInfo& info) {
  impl::Hdf5ErrorScope quiet;
  const std::size_t n = c.state.size();
  std::size_t estimate = std::size_t(1) << 16;
  estimate += n * ParticleState<Kokkos::HostSpace>::bytes_per_particle();
  estimate += 8 * c.output.series_rows.size() + 24 * c.output.snapshots.size();
  estimate += 2 * (c.scene.text.size() + c.scene.parameters.size()) + info.scene_text.size();

  impl::InMemoryHdf5File file(path.string(), estimate);

  // The root looks like a snapshot's, so scripts reading snapshots read checkpoints too.
  impl::write_string_attribute(file, "format", format_name);
  impl::write_scalar_attribute(file, "format_version", H5T_STD_I32LE, H5T_NATIVE_INT,
                               &format_version);
  const long long step = c.solver.steps, count = static_cast<long long>(n);
  impl::write_scalar_attribute(file, "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &c.solver.time);
  impl::write_scalar_attribute(file, "step", H5T_STD_I64LE, H5T_NATIVE_LLONG, &step);
  impl::write_scalar_attribute(file, "particle_count", H5T_STD_I64LE, H5T_NATIVE_LLONG, &count);
  write_run_group(file, info);
  write_fields(file, c.state);

  {
    Hdf5Handle solver = create_group(file, "solver");
    write_scalar<double>(solver, "time", c.solver.time);
    write_scalar<long long>(solver, "steps", c.solver.steps);
    write_scalar<double>(solver, "dt", c.solver.dt);
    write_scalar<int>(solver, "warned_fixed_dt", c.solver.warned_fixed_dt ? 1 : 0);
    write_string_list(solver, "warnings", c.solver.warnings);
    write_vector(solver, "binned_x", c.solver.binned_x);
    write_vector(solver, "binned_y", c.solver.binned_y);
    solver.close("closing group /solver");
  }
  {
    Hdf5Handle scene = create_group(file, "scene");
    impl::write_string_dataset(scene, "file", c.scene.file);
    impl::write_string_dataset(scene, "text", c.scene.text);
    write_string_list(scene, "overrides", c.scene.overrides);
    impl::write_string_dataset(scene, "parameters", c.scene.parameters);
    impl::write_string_dataset(scene, "resolved", c.scene.resolved);
    scene.close("closing group /scene");
  }
  {
    const OutputProgress& o = c.output;
    Hdf5Handle output = create_group(file, "output");
    write_scalar<double>(output, "next_snapshot", o.next_snapshot);
    write_scalar<double>(output, "next_row", o.next_row);
    write_scalar<double>(output, "next_checkpoint", o.next_checkpoint);
    write_scalar<long long>(output, "last_snapshot_step", o.last_snapshot_step);
    write_scalar<long long>(output, "last_row_step", o.last_row_step);
    write_scalar<double>(output, "wall_time", o.wall_time);
    std::vector<double> times;
    std::vector<long long> steps, particles;
    for (const SnapshotMark& m : o.snapshots) {
      times.push_back(m.time);
      steps.push_back(m.step);
      particles.push_back(m.particles);
    }
    write_vector(output, "snapshot_time", times);
    write_vector(output, "snapshot_step", steps);
    write_vector(output, "snapshot_particles", particles);
    write_string_list(output, "series_columns", o.series_columns);
    const std::size_t columns = o.series_columns.size();
    if (columns == 0 ? !o.series_rows.empty() : o.series_rows.size() % columns != 0)
      throw std::runtime_error(std::to_string(o.series_rows.size()) +
                               " series values do not fill rows of " + std::to_string(columns));
    const hsize_t rows = columns ? o.series_rows.size() / columns : 0;
    impl::write_array_dataset(output, "series", {rows, static_cast<hsize_t>(columns)},
                              H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, o.series_rows.data());
    output.close("closing group /output");
  }

  return file.finish();
}

// ---------------------------------------------------------------------------------- reading

bool has_link(hid_t loc, const std::string& name) {
  return H5Lexists(loc, name.c_str(), H5P_DEFAULT) > 0;
}

Hdf5Handle open_group(hid_t loc, const std::string& name) {
  if (!has_link(loc, name)) throw std::runtime_error("no group '" + name + "'");
  return Hdf5Handle(H5Gopen2(loc, name.c_str(), H5P_DEFAULT), "opening group '" + name + "'");
}

Hdf5Handle open_dataset(hid_t loc, const std::string& name) {
  if (!has_link(loc, name)) throw std::runtime_error("no dataset '" + name + "'");
  return Hdf5Handle(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), "opening dataset '" + name + "'");
}

std::vector<hsize_t> shape_of(hid_t set, const std::string& name) {
  Hdf5Handle space(H5Dget_space(set), "H5Dget_space of '" + name + "'");
  const int rank = H5Sget_simple_extent_ndims(space);
  if (rank < 0) impl::throw_hdf5_error("H5Sget_simple_extent_ndims of '" + name + "'");
  std::vector<hsize_t> shape(static_cast<std::size_t>(rank));
  if (rank > 0 && H5Sget_simple_extent_dims(space, shape.data(), nullptr) < 0)
    impl::throw_hdf5_error("H5Sget_simple_extent_dims of '" + name + "'");
  return shape;
}

std::string shape_text(const std::vector<hsize_t>& shape) {
  std::string s = "(";
  for (std::size_t k = 0; k < shape.size(); ++k) s += (k ? ", " : "") + std::to_string(shape[k]);
  return s + ")";
}

// Reads a dataset of the given rank (0: scalar) into `data`; the shape is returned, and checked
// against `expected` where that is given.
template <class T>
std::vector<hsize_t> read_into(hid_t loc, const std::string& name, std::size_t rank, T* data,
                               const std::vector<hsize_t>* expected = nullptr) {
  Hdf5Handle set = open_dataset(loc, name);
  const std::vector<hsize_t> shape = shape_of(set, name);
  if (shape.size() != rank || (expected && shape != *expected))
    throw std::runtime_error("dataset '" + name + "' has shape " + shape_text(shape) +
                             (expected ? ", expected " + shape_text(*expected)
                                       : ", expected rank " + std::to_string(rank)));
  hsize_t count = 1;
  for (hsize_t extent : shape) count *= extent;
  if (count > 0)
    check_status(H5Dread(set, native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
                 "reading dataset '" + name + "'");
  set.close("closing dataset '" + name + "'");
  return shape;
}

template <class T>
T read_scalar(hid_t loc, const std::string& name) {
  T value{};
  read_into(loc, name, 0, &value);
  return value;
}

// The shape first (to size the buffer), then the values.
template <class T>
std::vector<T> read_array(hid_t loc, const std::string& name, std::size_t rank,
                          std::vector<hsize_t>& shape) {
  {
    Hdf5Handle set = open_dataset(loc, name);
    shape = shape_of(set, name);
  }
  hsize_t count = 1;
  for (hsize_t extent : shape) count *= extent;
  std::vector<T> values(static_cast<std::size_t>(count));
  read_into(loc, name, rank, values.data(), &shape);
  return values;
}

template <class T>
std::vector<T> read_vector(hid_t loc, const std::string& name) {
  std::vector<hsize_t> shape;
  return read_array<T>(loc, name, 1, shape);
}

// A fixed-length string, read in its own size (the writer NUL-terminates it).
std::string read_string_from(hid_t object, bool attribute, const std::string& name) {
  Hdf5Handle type(attribute ? H5Aget_type(object) : H5Dget_type(object), "type of '" + name + "'");
  if (H5Tget_class(type) != H5T_STRING || H5Tis_variable_str(type) > 0)
    throw std::runtime_error("'" + name + "' is not a fixed-length string");
  const std::size_t size = H5Tget_size(type);
  // In memory as in the file (same size, padding and character set: no conversion), with one
  // more zero byte after it in case the stored string is not terminated.
  Hdf5Handle memory(H5Tcopy(type), "H5Tcopy");
  std::vector<char> buffer(size + 1, '\0');
  check_status(attribute ? H5Aread(object, memory, buffer.data())
                         : H5Dread(object, memory, H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data()),
               "reading '" + name + "'");
  return std::string(buffer.data(), strnlen(buffer.data(), size));
}

std::string read_string(hid_t loc, const std::string& name) {
  Hdf5Handle set = open_dataset(loc, name);
  return read_string_from(set, false, name);
}

std::string read_string_attribute(hid_t loc, const std::string& name) {
  if (H5Aexists(loc, name.c_str()) <= 0) throw std::runtime_error("no attribute '" + name + "'");
  Hdf5Handle attribute(H5Aopen(loc, name.c_str(), H5P_DEFAULT), "opening attribute " + name);
  return read_string_from(attribute, true, name);
}

std::vector<std::string> read_string_list(hid_t loc, const std::string& name) {
  Hdf5Handle group = open_group(loc, name);
  H5G_info_t info;
  check_status(H5Gget_info(group, &info), "H5Gget_info of '" + name + "'");
  std::vector<std::string> values;
  for (hsize_t k = 0; k < info.nlinks; ++k) {
    char key[24];
    std::snprintf(key, sizeof key, "%06llu", static_cast<unsigned long long>(k));
    values.push_back(read_string(group, key));
  }
  return values;
}

void read_fields(hid_t file, std::size_t n, ParticleState<Kokkos::HostSpace>& state) {
  Hdf5Handle fields = open_group(file, "fields");
  state = ParticleState<Kokkos::HostSpace>(n);
  const std::vector<hsize_t> shape{static_cast<hsize_t>(n)};
  state.for_each_field(
      [&](const char* name, auto& view) { read_into(fields, name, 1, view.data(), &shape); });
}

Checkpoint read_file(const fs::path& path) {
  impl::Hdf5ErrorScope quiet;
  Hdf5Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "opening the file");
  const std::string format = read_string_attribute(file, "format");
  if (format != format_name)
    throw std::runtime_error("it is a '" + format + "' file, not a " + format_name);
  int version = 0;
  {
    Hdf5Handle attribute(H5Aopen(file, "format_version", H5P_DEFAULT), "format_version");
    check_status(H5Aread(attribute, H5T_NATIVE_INT, &version), "reading format_version");
  }
  if (version != format_version)
    throw std::runtime_error("format_version " + std::to_string(version) + ", this capsph reads " +
                             std::to_string(format_version));

  Checkpoint c;
  {
    Hdf5Handle solver = open_group(file, "solver");
    c.solver.time = read_scalar<double>(solver, "time");
    c.solver.steps = static_cast<long>(read_scalar<long long>(solver, "steps"));
    c.solver.dt = read_scalar<double>(solver, "dt");
    c.solver.warned_fixed_dt = read_scalar<int>(solver, "warned_fixed_dt") != 0;
    c.solver.warnings = read_string_list(solver, "warnings");
    c.solver.binned_x = read_vector<double>(solver, "binned_x");
    c.solver.binned_y = read_vector<double>(solver, "binned_y");
  }
  long long count = 0;
  {
    Hdf5Handle attribute(H5Aopen(file, "particle_count", H5P_DEFAULT), "particle_count");
    check_status(H5Aread(attribute, H5T_NATIVE_LLONG, &count), "reading particle_count");
  }
  if (count < 0) throw std::runtime_error("particle_count " + std::to_string(count));
  read_fields(file, static_cast<std::size_t>(count), c.state);
  {
    Hdf5Handle scene = open_group(file, "scene");
    c.scene.file = read_string(scene, "file");
    c.scene.text = read_string(scene, "text");
    c.scene.overrides = read_string_list(scene, "overrides");
    c.scene.parameters = read_string(scene, "parameters");
    c.scene.resolved = read_string(scene, "resolved");
  }
  {
    OutputProgress& o = c.output;
    Hdf5Handle output = open_group(file, "output");
    o.next_snapshot = read_scalar<double>(output, "next_snapshot");
    o.next_row = read_scalar<double>(output, "next_row");
    o.next_checkpoint = read_scalar<double>(output, "next_checkpoint");
    o.last_snapshot_step = static_cast<long>(read_scalar<long long>(output, "last_snapshot_step"));
    o.last_row_step = static_cast<long>(read_scalar<long long>(output, "last_row_step"));
    o.wall_time = read_scalar<double>(output, "wall_time");
    const auto times = read_vector<double>(output, "snapshot_time");
    const auto steps = read_vector<long long>(output, "snapshot_step");
    const auto particles = read_vector<long long>(output, "snapshot_particles");
    if (steps.size() != times.size() || particles.size() != times.size())
      throw std::runtime_error("the snapshot lists differ in length");
    for (std::size_t k = 0; k < times.size(); ++k)
      o.snapshots.push_back(
          {times[k], static_cast<long>(steps[k]), static_cast<long>(particles[k])});
    o.series_columns = read_string_list(output, "series_columns");
    std::vector<hsize_t> shape;
    o.series_rows = read_array<double>(output, "series", 2, shape);
    if (shape[1] != o.series_columns.size())
      throw std::runtime_error("dataset 'series' has " + std::to_string(shape[1]) +
                               " columns for " + std::to_string(o.series_columns.size()) +
                               " names");
  }
  file.close("closing the file");
  return c;
}

}  // namespace

fs::path checkpoint_path(const fs::path& output_dir) { return output_dir / "checkpoint.h5"; }

CheckpointScene checkpoint_scene(const Scene& scene) {
  CheckpointScene s;
  s.file = scene.file;
  s.text = scene.text;
  s.overrides = scene.overrides;
  s.parameters = describe_scene(scene);
  Scene anonymous = scene;
  anonymous.file.clear();
  anonymous.overrides.clear();
  s.resolved = describe_scene(anonymous);
  return s;
}

void require_same_scene(const CheckpointScene& stored, const Scene& scene, const fs::path& path) {
  const CheckpointScene here = checkpoint_scene(scene);
  if (here.resolved == stored.resolved) return;
  const auto a = parameter_lines(here.resolved), b = parameter_lines(stored.resolved);
  std::size_t k = 0;
  while (k < a.size() && k < b.size() && a[k] == b[k]) ++k;
  const std::string mine = k < a.size() ? "'" + a[k] + "'" : "nothing";
  const std::string theirs = k < b.size() ? "'" + b[k] + "'" : "nothing";
  std::string overrides;
  for (const auto& o : stored.overrides) overrides += " --set " + o;
  throw CheckpointError("cannot restart from '" + path.string() + "': it was written for scene '" +
                        stored.file + "'" + (overrides.empty() ? "" : " with" + overrides) +
                        ", and '" + scene.file + "' differs: here " + mine +
                        ", in the checkpoint " + theirs +
                        ". A restart must use the same scene and --set overrides.");
}

void write_checkpoint(const fs::path& path, const Checkpoint& checkpoint, const RunInfo& info) {
  impl::ProfilingRegion region("capsph::output::checkpoint");
  std::vector<char> image;
  try {
    image = checkpoint_image(path, checkpoint, info);
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot write '" + path.string() + "': " + e.what());
  }
  write_bytes_atomically(path, image.data(), image.size());
}

Checkpoint read_checkpoint(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw CheckpointError("cannot restart: no checkpoint '" + path.string() +
                          "' (--restart names the output directory of the run to continue)");
  try {
    return read_file(path);
  } catch (const std::exception& e) {
    throw CheckpointError("cannot read checkpoint '" + path.string() + "': " + e.what());
  }
}

}  // namespace capsph
