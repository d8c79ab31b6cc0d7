#include "output/snapshot_writer.hpp"

#include "output/atomic_file.hpp"
#include "output/hdf5_support.hpp"
#include "output/profiling_region.hpp"

#include <cstdio>
#include <limits>
#include <map>
#include <stdexcept>

namespace capsph {

namespace fs = std::filesystem;
using impl::check_status;
using impl::Hdf5Handle;

namespace {

void write_run_group(hid_t file, const RunInfo& info) {
  Hdf5Handle group(H5Gcreate2(file, "run", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                   "creating group /run");
  visit_run_info(info, [&group](const char* key, const auto& value) {
    using T = std::decay_t<decltype(value)>;
    if constexpr (std::is_same_v<T, std::string>)
      impl::write_string_dataset(group, key, value);
    else
      impl::write_scalar_dataset(group, key, H5T_STD_I32LE, H5T_NATIVE_INT, &value);
  });
  group.close("closing group /run");
}

// A state field by name, as the layout refers to it.
struct FieldRef {
  const Real* real = nullptr;
  const int* integer = nullptr;
};

// The values of one dataset of the layout, as float64 (int datasets are written directly).
std::vector<double> dataset_values(const SnapshotDataset& d,
                                   const std::map<std::string, FieldRef>& by_name, const int* kind,
                                   std::size_t n) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (d.values == SnapshotValues::vector) {
    const Real* x = by_name.at(d.sources[0]).real;
    const Real* y = by_name.at(d.sources[1]).real;
    std::vector<double> xyz(3 * n, 0.0);  // 2-D: z = 0
    for (std::size_t i = 0; i < n; ++i) {
      xyz[3 * i] = x[i];
      xyz[3 * i + 1] = y[i];
    }
    return xyz;
  }
  const Real* v = by_name.at(d.sources[0]).real;
  std::vector<double> out(v, v + n);
  const int wanted = d.values == SnapshotValues::fluid_only ? static_cast<int>(ParticleKind::fluid)
                                                            : static_cast<int>(ParticleKind::solid);
  if (d.values != SnapshotValues::scalar)
    for (std::size_t i = 0; i < n; ++i)
      if (kind[i] != wanted) out[i] = nan;
  return out;
}

void write_legend_group(hid_t file, const SnapshotLegend& legend) {
  Hdf5Handle group(H5Gcreate2(file, "legend", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                   "creating group /legend");
  for (const auto& [field, names] : legend_entries(legend))
    impl::write_string_array_dataset(group, field, names);
  group.close("closing group /legend");
}

// The snapshot as an HDF5 file image built in memory (core driver, no backing store). HDF5
// never touches the disk: a disk error during HDF5's own writes leaves the library with a file
// it can neither flush nor close (HDF5 1.10 then crashes at exit), so the finished image is
// written by write_bytes_atomically instead, where every error is an ordinary exception.
std::vector<char> snapshot_image(const fs::path& path,
                                 const ParticleState<Kokkos::HostSpace>& state, double time,
                                 long step, const RunInfo& info, const SnapshotLegend& legend) {
  impl::Hdf5ErrorScope quiet;
  const std::size_t n = state.size();
  std::map<std::string, FieldRef> by_name;
  state.for_each_field([&](const char* name, const auto& view) {
    using T = typename std::decay_t<decltype(view)>::non_const_value_type;
    // A field of another length would be written as a dataset that disagrees with the
    // particle count: refuse the snapshot instead.
    if (view.extent(0) != n || (n > 0 && !view.span_is_contiguous()))
      throw std::runtime_error("field '" + std::string(name) + "' has " +
                               std::to_string(view.extent(0)) + " entries, expected " +
                               std::to_string(n) + " (as x)");
    if constexpr (std::is_integral_v<T>)
      by_name[name].integer = view.data();
    else
      by_name[name].real = view.data();
  });
  const std::vector<SnapshotDataset>& layout = particle_snapshot_layout();
  // Size the in-memory file so it needs one allocation: datasets, vertices, text.
  std::size_t estimate = std::size_t(1) << 16;
  for (const SnapshotDataset& d : layout)
    estimate += n * static_cast<std::size_t>(d.components()) * (d.integer ? 4 : 8);
  estimate += n * 4;
  visit_run_info(info, [&estimate](const char*, const auto& value) {
    if constexpr (std::is_same_v<std::decay_t<decltype(value)>, std::string>)
      estimate += value.size() + 1024;
  });

  impl::InMemoryHdf5File file(path.string(), estimate);

  impl::write_string_attribute(file, "format", "capsph-snapshot");
  const long long count = static_cast<long long>(n), step_ll = step;
  impl::write_scalar_attribute(file, "format_version", H5T_STD_I32LE, H5T_NATIVE_INT,
                               &snapshot_format_version);
  impl::write_scalar_attribute(file, "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &time);
  impl::write_scalar_attribute(file, "step", H5T_STD_I64LE, H5T_NATIVE_LLONG, &step_ll);
  impl::write_scalar_attribute(file, "particle_count", H5T_STD_I64LE, H5T_NATIVE_LLONG, &count);
  write_run_group(file, info);
  write_legend_group(file, legend);

  Hdf5Handle fields(H5Gcreate2(file, "fields", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                    "creating group /fields");
  const int* kind = by_name.at("kind").integer;
  for (const SnapshotDataset& d : layout) {
    const std::vector<hsize_t> shape =
        d.components() == 1 ? std::vector<hsize_t>{n} : std::vector<hsize_t>{n, 3};
    if (d.integer) {
      impl::write_array_dataset(file, d.path, shape, H5T_STD_I32LE, H5T_NATIVE_INT,
                                by_name.at(d.sources[0]).integer);
      continue;
    }
    const std::vector<double> values = dataset_values(d, by_name, kind, n);
    impl::write_array_dataset(file, d.path, shape, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                              values.data());
  }
  fields.close("closing group /fields");

  // Vertex cell i is particle i. The XDMF 2 reader can generate this, the XDMF 3 readers need
  // it stored (without it they make points but no cells, and ParaView draws nothing).
  {
    if (n > static_cast<std::size_t>(std::numeric_limits<int>::max()))
      throw std::runtime_error("more particles than int32 vertex indices can number");
    std::vector<int> vertices(n);
    for (std::size_t i = 0; i < n; ++i) vertices[i] = static_cast<int>(i);
    impl::write_array_dataset(file, "vertices", {static_cast<hsize_t>(n)}, H5T_STD_I32LE,
                              H5T_NATIVE_INT, vertices.data());
  }

  return file.finish();
}

}  // namespace

XdmfSnapshot snapshot_record(const std::string& file, double time, long step,
                             std::size_t particles) {
  XdmfSnapshot record;
  record.file = file;
  record.time = time;
  record.step = step;
  record.particles = particles;
  record.vertices = "/vertices";
  for (const SnapshotDataset& d : particle_snapshot_layout()) {
    if (d.name == snapshot_geometry_name)
      record.coordinates = d.path;
    else
      record.fields.push_back({d.name, d.path, d.integer, d.components()});
  }
  return record;
}

XdmfSnapshot write_snapshot_file(const fs::path& path,
                                 const ParticleState<Kokkos::HostSpace>& state, double time,
                                 long step, const RunInfo& info, const SnapshotLegend& legend) {
  impl::ProfilingRegion region("capsph::output::write_snapshot");
  std::vector<char> image;
  try {
    image = snapshot_image(path, state, time, step, info, legend);
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot write '" + path.string() + "': " + e.what());
  }
  write_bytes_atomically(path, image.data(), image.size());
  return snapshot_record(path.filename().string(), time, step, state.size());
}

SnapshotWriter::SnapshotWriter(fs::path output_dir, RunInfo info, SnapshotLegend legend)
    : output_dir_(std::move(output_dir)), info_(std::move(info)), legend_(std::move(legend)) {
  ensure_directory(output_dir_ / "snapshots");
}

std::string SnapshotWriter::next_file() const {
  char name[48];
  std::snprintf(name, sizeof name, "snapshots/snap_%06zu.h5", snapshots_.size());
  return name;
}

fs::path SnapshotWriter::write(const ParticleState<Kokkos::HostSpace>& state, double time,
                               long step) {
  impl::ProfilingRegion region("capsph::output::snapshot");
  const std::string file = next_file();
  const fs::path path = output_dir_ / file;
  XdmfSnapshot record = write_snapshot_file(path, state, time, step, info_, legend_);
  record.file = file;
  snapshots_.push_back(std::move(record));
  write_index();
  return path;
}

void SnapshotWriter::add_written(double time, long step, std::size_t particles) {
  snapshots_.push_back(snapshot_record(next_file(), time, step, particles));
}

void SnapshotWriter::write_index() const {
  write_text_atomically(xdmf_path(), xdmf_text(snapshots_, info_, legend_));
}

}  // namespace capsph
