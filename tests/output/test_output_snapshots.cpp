// Particle snapshots and their XDMF index (docs/output_format.md): every field round-trips bit
// for bit, the run metadata is in /run, particles.xmf points at datasets that exist with the
// stated shapes and types, and a failed write never leaves a file under the final name.
// Over 400 lines: one fixture writes the files that every check reads.
#include "support/h5_reading.hpp"
#include "support/temp_dir.hpp"
#include "output/hdf5_support.hpp"
#include "output/snapshot_writer.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace capsph;
namespace fs = std::filesystem;
using HostState = ParticleState<Kokkos::HostSpace>;

using capsph::testing::TempDir;

using capsph::testing::read_text;
constexpr auto entries = capsph::testing::directory_entries;

RunInfo sample_info() {
  RunInfo info;
  info.scene_name = "dam break \"tall\" <&>";
  info.scene_file = "cases/dam break.toml";
  info.scene_text = "[scene]\nname = \"dam\"\t# café\n\n[[block]]\nmax = [1, 2]\n";
  info.parameters = "spacing = 0.01\nkernel = 'wendland_c2'\n";
  info.backend = "openmp";
  info.threads = 2;
  info.start_time = "2024-05-01T12:34:56Z";
  info.command_line = "capsph run 'cases/dam break.toml' --set spacing=0.01";
  return info;
}

// Every field gets distinct values, including the awkward doubles (signed zero, subnormal,
// infinities, NaN payloads, extremes) a lossy path would alter.
HostState sample_state(std::size_t n, int seed) {
  HostState state(n);
  int field = 0;
  state.for_each_field([&](const char*, auto& view) {
    using T = typename std::decay_t<decltype(view)>::value_type;
    for (std::size_t i = 0; i < n; ++i) {
      if constexpr (std::is_floating_point_v<T>) {
        const T special[] = {T(-0.0), std::numeric_limits<T>::denorm_min(),
                             std::numeric_limits<T>::infinity(), std::numeric_limits<T>::max(),
                             -std::numeric_limits<T>::lowest() / 3};
        view(i) = i < 5 ? special[i] : T(seed + field + 1) / T(3 + i) - T(0.1) * field;
        if (i == 5) {
          std::uint64_t bits = 0x7ff8dead0000beefULL + field;  // a NaN with a payload
          std::memcpy(&view(i), &bits, sizeof bits);
        }
      } else {
        view(i) = static_cast<T>((i % 2 ? -1 : 1) * (1000 * field + static_cast<int>(i) + seed));
        if (i == 0) view(i) = std::numeric_limits<T>::min();
      }
    }
    ++field;
  });
  return state;
}

using capsph::testing::dims_of;
using capsph::testing::H5;
using capsph::testing::read_attribute;
using capsph::testing::read_string;
using capsph::testing::same_bits;

void expect_run_group(hid_t file, const RunInfo& info) {
  H5 run(H5Gopen2(file, "run", H5P_DEFAULT));
  visit_run_info(info, [&](const char* key, const auto& value) {
    if constexpr (std::is_same_v<std::decay_t<decltype(value)>, std::string>) {
      EXPECT_EQ(read_string(run, key), value) << key;
    } else {
      H5 set(H5Dopen2(run, key, H5P_DEFAULT));
      int stored = -1;
      EXPECT_GE(H5Dread(set, H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, &stored), 0);
      EXPECT_EQ(stored, value) << key;
    }
  });
}

// The dataset at `path`, expected to have the shape `expected`.
template <class T>
std::vector<T> read_dataset(hid_t file, const std::string& path, hid_t memory_type,
                            const std::vector<hsize_t>& expected) {
  std::vector<hsize_t> dims;
  std::vector<T> values = capsph::testing::read_dataset<T>(file, path, memory_type, dims);
  EXPECT_EQ(dims, expected) << path;
  return values;
}

// Every dataset of the layout holds the state's values bit for bit: scalars as they are, the
// components of each vector in columns 0 and 1 with z = 0, split fields on their own kind and
// NaN on the other.
TEST(SnapshotFile, EveryDatasetHoldsTheStateBitwise) {
  TempDir dir;
  HostState state = sample_state(11, 3);
  for (std::size_t i = 0; i < 11; ++i) state.kind(i) = static_cast<int>(i % 3 == 0);  // 0/1 kinds
  const RunInfo info = sample_info();
  const fs::path path = dir.path() / "one.h5";
  const XdmfSnapshot record = write_snapshot_file(path, state, 0.125, 42, info, {});
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"one.h5"});

  H5 file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  EXPECT_EQ(read_attribute<double>(file, "time", H5T_NATIVE_DOUBLE), 0.125);
  EXPECT_EQ(read_attribute<long long>(file, "step", H5T_NATIVE_LLONG), 42);
  EXPECT_EQ(read_attribute<long long>(file, "particle_count", H5T_NATIVE_LLONG), 11);
  EXPECT_EQ(read_attribute<int>(file, "format_version", H5T_NATIVE_INT), 2);

  std::map<std::string, const double*> real;
  std::map<std::string, const int*> integer;
  state.for_each_field([&](const char* name, const auto& view) {
    using T = typename std::decay_t<decltype(view)>::value_type;
    if constexpr (std::is_integral_v<T>)
      integer[name] = view.data();
    else
      real[name] = view.data();
  });
  std::set<std::string> covered;  // state fields some dataset holds
  const auto& layout = particle_snapshot_layout();
  for (const SnapshotDataset& d : layout) {
    SCOPED_TRACE(d.path);
    covered.insert(d.sources.begin(), d.sources.end());
    if (d.integer) {
      const auto back = read_dataset<int>(file, d.path, H5T_NATIVE_INT, {11});
      EXPECT_EQ(std::memcmp(back.data(), integer.at(d.sources[0]), 11 * sizeof(int)), 0);
      continue;
    }
    if (d.values == SnapshotValues::vector) {
      const auto back = read_dataset<double>(file, d.path, H5T_NATIVE_DOUBLE, {11, 3});
      for (std::size_t i = 0; i < 11; ++i) {
        EXPECT_TRUE(same_bits(back[3 * i], real.at(d.sources[0])[i])) << i;
        EXPECT_TRUE(same_bits(back[3 * i + 1], real.at(d.sources[1])[i])) << i;
        EXPECT_TRUE(same_bits(back[3 * i + 2], 0.0)) << i;
      }
      continue;
    }
    const auto back = read_dataset<double>(file, d.path, H5T_NATIVE_DOUBLE, {11});
    for (std::size_t i = 0; i < 11; ++i) {
      const bool fluid = state.kind(i) == 0;
      const bool shown =
          d.values == SnapshotValues::scalar || (d.values == SnapshotValues::fluid_only) == fluid;
      if (shown)
        EXPECT_TRUE(same_bits(back[i], real.at(d.sources[0])[i])) << i;
      else
        EXPECT_TRUE(std::isnan(back[i])) << i;
    }
  }
  // Every field of the state is in the file, and the index lists every attribute dataset.
  std::size_t fields = 0;
  state.for_each_field([&](const char* name, const auto&) {
    EXPECT_EQ(covered.count(name), 1u) << name;
    ++fields;
  });
  EXPECT_EQ(covered.size(), fields);
  EXPECT_EQ(record.coordinates, "/coordinates");
  ASSERT_EQ(record.fields.size() + 1, layout.size());
  for (std::size_t k = 0; k < record.fields.size(); ++k) {
    EXPECT_EQ(record.fields[k].dataset, layout[k + 1].path);
    EXPECT_EQ(record.fields[k].components, layout[k + 1].components());
  }

  H5 vertices(H5Dopen2(file, "/vertices", H5P_DEFAULT));
  EXPECT_EQ(dims_of(vertices), std::vector<hsize_t>{11});
  std::vector<int> cells(11, -1);
  EXPECT_GE(H5Dread(vertices, H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, cells.data()), 0);
  for (int i = 0; i < 11; ++i) EXPECT_EQ(cells[i], i);
  expect_run_group(file, info);
}

TEST(SnapshotFile, EmptyStateIsAValidSnapshot) {
  TempDir dir;
  const fs::path path = dir.path() / "empty.h5";
  write_snapshot_file(path, HostState(0), 1.0, 7, sample_info(), {});
  H5 file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  H5 set(H5Dopen2(file, "/fields/rho", H5P_DEFAULT));
  EXPECT_EQ(dims_of(set), std::vector<hsize_t>{0});
}

// A minimal XML reading, enough for the checks: the value of attribute `name` in an element's
// text, and every substring of `text` from an occurrence of `open` to the next `close`.
std::string attribute(const std::string& element, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const std::size_t begin = element.find(key);
  if (begin == std::string::npos) return "";
  const std::size_t start = begin + key.size();
  return element.substr(start, element.find('"', start) - start);
}

std::vector<std::string> blocks(const std::string& text, const std::string& open,
                                const std::string& close) {
  std::vector<std::string> found;
  for (std::size_t at = text.find(open); at != std::string::npos; at = text.find(open, at + 1))
    found.push_back(text.substr(at, text.find(close, at) - at));
  return found;
}

TEST(SnapshotWriter, XdmfListsThreeSnapshotsWithExistingDatasets) {
  TempDir dir;
  const RunInfo info = sample_info();
  SnapshotWriter writer(dir.path() / "out", info);
  const std::size_t sizes[] = {5, 8, 3};  // the particle count may change between snapshots
  const double times[] = {0.0, 0.25, 0.5};
  for (int k = 0; k < 3; ++k) {
    const fs::path path = writer.write(sample_state(sizes[k], k), times[k], 10 * k);
    EXPECT_EQ(path, dir.path() / "out" / "snapshots" / ("snap_00000" + std::to_string(k) + ".h5"));
  }
  EXPECT_EQ(writer.count(), 3u);
  EXPECT_EQ(entries(dir.path() / "out"), (std::vector<std::string>{"particles.xmf", "snapshots"}));
  EXPECT_EQ(entries(dir.path() / "out" / "snapshots"),
            (std::vector<std::string>{"snap_000000.h5", "snap_000001.h5", "snap_000002.h5"}));

  const std::string xmf = read_text(writer.xdmf_path());
  EXPECT_NE(xmf.find("CollectionType=\"Temporal\""), std::string::npos);
  const auto grids = blocks(xmf, "<Grid Name=\"snap_", "</Grid>");
  ASSERT_EQ(grids.size(), 3u);

  const std::size_t field_count = particle_snapshot_layout().size() - 1;  // the geometry is not one
  for (int k = 0; k < 3; ++k) {
    SCOPED_TRACE("snapshot " + std::to_string(k));
    // Each grid's time, in order, and its own particle count.
    const auto time = blocks(grids[k], "<Time ", ">");
    ASSERT_EQ(time.size(), 1u);
    EXPECT_EQ(std::strtod(attribute(time[0], "Value").c_str(), nullptr), times[k]);
    const auto topology = blocks(grids[k], "<Topology ", ">");
    ASSERT_EQ(topology.size(), 1u);
    EXPECT_EQ(attribute(topology[0], "TopologyType"), "Polyvertex");
    EXPECT_EQ(attribute(topology[0], "NumberOfElements"), std::to_string(sizes[k]));
    EXPECT_EQ(attribute(topology[0], "NodesPerElement"), "1");
    EXPECT_NE(grids[k].find(":/vertices</DataItem>\n        </Topology>"), std::string::npos);
    EXPECT_NE(grids[k].find(":/coordinates</DataItem>\n        </Geometry>"), std::string::npos);

    std::vector<std::string> items;  // the datasets; inline items are field data (test below)
    for (const std::string& item : blocks(grids[k], "<DataItem ", "</DataItem>"))
      if (attribute(item, "Format") == "HDF") items.push_back(item);
    EXPECT_EQ(items.size(), 2 + field_count);  // topology, geometry, one attribute per dataset
    EXPECT_EQ(blocks(grids[k], "Center=\"Node\">", "</Attribute>").size(), field_count);
    for (const std::string& item : items) {
      const std::string reference = item.substr(item.find('>') + 1);
      const std::size_t colon = reference.find(':');
      ASSERT_NE(colon, std::string::npos) << reference;
      const fs::path file_path = dir.path() / "out" / reference.substr(0, colon);
      const std::string dataset = reference.substr(colon + 1);
      SCOPED_TRACE(reference);
      ASSERT_TRUE(fs::is_regular_file(file_path));
      H5 file(H5Fopen(file_path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
      ASSERT_GT(H5Lexists(file, dataset.c_str(), H5P_DEFAULT), 0);
      H5 set(H5Dopen2(file, dataset.c_str(), H5P_DEFAULT));
      std::string dims;
      for (hsize_t d : dims_of(set)) dims += (dims.empty() ? "" : " ") + std::to_string(d);
      EXPECT_EQ(attribute(item, "Dimensions"), dims);
      EXPECT_EQ(dims.substr(0, dims.find(' ')), std::to_string(sizes[k]));
      H5 type(H5Dget_type(set));
      const bool is_float = H5Tget_class(type) == H5T_FLOAT;
      EXPECT_EQ(attribute(item, "NumberType"), is_float ? "Float" : "Int");
      EXPECT_EQ(attribute(item, "Precision"), std::to_string(H5Tget_size(type)));
      EXPECT_EQ(read_attribute<double>(file, "time", H5T_NATIVE_DOUBLE), times[k]);
    }
  }
  // The metadata is in the index too, XML-escaped.
  EXPECT_NE(
      xmf.find("Name=\"capsph.scene_name\" Value=\"dam break &quot;tall&quot; &lt;&amp;&gt;\""),
      std::string::npos);
  EXPECT_NE(xmf.find("Name=\"capsph.code_version\" Value=\"" + info.code_version + "\""),
            std::string::npos);
}

TEST(SnapshotWriter, EverySnapshotRecordsTheRunMetadata) {
  TempDir dir;
  RunInfo info = sample_info();
  SnapshotWriter writer(dir.path(), info);
  for (int k = 0; k < 2; ++k) {
    const fs::path path = writer.write(sample_state(4, k), k, k);
    H5 file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
    expect_run_group(file, info);
  }
  EXPECT_EQ(info.code_version, version_string());
  EXPECT_EQ(info.kokkos_version, compat::kokkos_version_string());
}

// --- failures: the message names the file, and nothing is left under the final name ---

TEST(SnapshotWriter, UncreatableDirectoryThrowsWithPath) {
  TempDir dir;
  std::ofstream(dir.path() / "plain_file") << "x";
  const fs::path bad = dir.path() / "plain_file" / "out";
  try {
    SnapshotWriter writer(bad, sample_info());
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(bad.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"plain_file"});
}

TEST(SnapshotFile, MissingDirectoryThrowsWithPathAndReason) {
  TempDir dir;
  const fs::path path = dir.path() / "gone" / "snap.h5";
  try {
    write_snapshot_file(path, sample_state(3, 0), 0, 0, sample_info(), {});
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path.string()), std::string::npos) << what;
    EXPECT_NE(what.find("No such file or directory"), std::string::npos) << what;
  }
  EXPECT_TRUE(entries(dir.path()).empty());
}

TEST(SnapshotWriter, FailureMidwayLeavesNoFile) {
  TempDir dir;
  SnapshotWriter writer(dir.path(), sample_info());
  writer.write(sample_state(4, 0), 0, 0);
  const std::string xmf_before = read_text(writer.xdmf_path());
  // A state whose last field is shorter: refused, naming the field and the file.
  HostState broken = sample_state(6, 1);
  Kokkos::resize(broken.id, 5);
  try {
    writer.write(broken, 1, 1);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("snap_000001.h5"), std::string::npos) << what;
    EXPECT_NE(what.find("'id'"), std::string::npos) << what;
  }
  EXPECT_EQ(entries(dir.path() / "snapshots"), std::vector<std::string>{"snap_000000.h5"});
  EXPECT_EQ(writer.count(), 1u);
  EXPECT_EQ(read_text(writer.xdmf_path()), xmf_before);
}

TEST(SnapshotWriter, RenameOntoDirectoryFailsAndLeavesNoTemporary) {
  TempDir dir;
  SnapshotWriter writer(dir.path(), sample_info());
  fs::create_directory(dir.path() / "snapshots" / "snap_000000.h5");  // blocks the final name
  try {
    writer.write(sample_state(4, 0), 0, 0);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find((dir.path() / "snapshots" / "snap_000000.h5").string()), std::string::npos)
        << what;
  }
  EXPECT_EQ(entries(dir.path() / "snapshots"), std::vector<std::string>{"snap_000000.h5"});
  EXPECT_TRUE(fs::is_directory(dir.path() / "snapshots" / "snap_000000.h5"));
  EXPECT_FALSE(fs::exists(writer.xdmf_path()));
}

// A full disk, simulated with a file-size limit (which binds root too): writes past it fail
// with EFBIG instead of killing the process, since SIGXFSZ is ignored for the duration.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    old_handler_ = std::signal(SIGXFSZ, SIG_IGN);
    getrlimit(RLIMIT_FSIZE, &old_);
    rlimit limit = old_;
    limit.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &limit);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &old_);
    std::signal(SIGXFSZ, old_handler_);
  }

 private:
  rlimit old_{};
  void (*old_handler_)(int) = nullptr;
};

TEST(SnapshotFile, DiskFullLeavesPreviousVersionIntact) {
  TempDir dir;
  const fs::path path = dir.path() / "snap.h5";
  write_snapshot_file(path, sample_state(3, 0), 0.5, 1, sample_info(), {});
  const std::string before = read_text(path);
  {
    FileSizeLimit limit(64 * 1024);
    try {
      write_snapshot_file(path, sample_state(20000, 1), 1.5, 2, sample_info(), {});  // ~2 MB
      FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"snap.h5"});
  EXPECT_EQ(read_text(path), before);
}

// HDF5 errors become exceptions carrying HDF5's own stack, and nothing is printed on stderr.
TEST(Hdf5Support, ErrorsThrowWithHdf5MessageAndPrintNothing) {
  impl::Hdf5ErrorScope quiet;
  H5 access(H5Pcreate(H5P_FILE_ACCESS));
  ASSERT_GE(H5Pset_fapl_core(access, 1 << 16, 0), 0);
  H5 file(H5Fcreate("capsph_in_memory.h5", H5F_ACC_TRUNC, H5P_DEFAULT, access));
  impl::write_string_dataset(file, "twice", "first");
  ::testing::internal::CaptureStderr();
  try {
    impl::write_string_dataset(file, "twice", "second");
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'twice'"), std::string::npos) << what;
    EXPECT_NE(what.find("H5Dcreate2 failed: "), std::string::npos) << what;
    EXPECT_NE(what.find("already exists"), std::string::npos) << what;
  }
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  EXPECT_EQ(read_string(file, "twice"), "first");
}

}  // namespace
