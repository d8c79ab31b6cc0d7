// The snapshots of a real run read back with the HDF5 C API and the XDMF index as ParaView reads
// them (docs/output_format.md, "ParaView"): velocity and acceleration as (N, 3) vectors with
// z = 0, the material, kind and group names, density and pressure split so that solids carry
// NaN in the fluid's arrays, step and time as field data, and snapshots at the requested times.
#include "support/case_files.hpp"
#include "support/h5_reading.hpp"
#include "support/temp_dir.hpp"
#include "core/backend.hpp"
#include "scene/scene_reader.hpp"
#include "solver/checkpoint.hpp"
#include "solver/run_driver.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace capsph;
namespace fs = std::filesystem;

using capsph::testing::H5;
using capsph::testing::read_strings;
using capsph::testing::same_bits;

std::vector<double> read_doubles(hid_t file, const char* path, std::vector<hsize_t>& dims) {
  return capsph::testing::read_dataset<double>(file, path, H5T_NATIVE_DOUBLE, dims);
}

template <class T>
T root_attribute(hid_t file, const char* name, hid_t type) {
  return capsph::testing::read_attribute<T>(file, name, type);
}

// The inline value of the field-data attribute `name` in one <Grid> of the index ("" if none).
std::string field_data(const std::string& grid, const std::string& name) {
  const std::string open =
      "<Attribute Name=\"" + name + "\" AttributeType=\"Scalar\" Center=\"Grid\">";
  const std::size_t at = grid.find(open);
  if (at == std::string::npos) return "";
  const std::size_t start = grid.find('>', grid.find("<DataItem", at)) + 1;
  return grid.substr(start, grid.find("</DataItem>", start) - start);
}

class ParaviewFields : public ::testing::Test {
 protected:
  static constexpr double interval = 1e-4;  // s, about 60 steps of the quick tube
  static void SetUpTestSuite() {
    // The quick tube: a liquid and a wall material, fluid and solid particles, a motion group.
    scene_ = new Scene(read_scene(capsph::testing::case_path("tube_quick.toml"),
                                  {"time.end=3e-4", "output.snapshot_interval=1e-4"}));
    dir_ = new capsph::testing::TempDir;
    RunOptions options;
    options.output_dir = dir_->path().string();
    options.backend = Backend::serial;
    options.progress = false;
    std::ostringstream log;
    ASSERT_EQ(run_scene(*scene_, options, log).end, RunEnd::completed) << log.str();
  }
  static void TearDownTestSuite() {
    delete dir_;
    delete scene_;
  }
  static fs::path snapshot(int k) {
    return dir_->path() / "snapshots" / ("snap_00000" + std::to_string(k) + ".h5");
  }
  static Scene* scene_;
  static capsph::testing::TempDir* dir_;
};
Scene* ParaviewFields::scene_ = nullptr;
capsph::testing::TempDir* ParaviewFields::dir_ = nullptr;

// Each snapshot lands on its requested time: the step before it is shortened to end on
// interval * k, or on the end time where that comes first (3e-4 < 3 * 1e-4 in doubles). The
// landing step adds next - t to t; with t > next / 2 (every snapshot here but the first, dt is
// 1.6e-6 s) the difference is exact (Sterbenz), so the sum is next itself, bit for bit.
TEST_F(ParaviewFields, SnapshotsAreAtTheRequestedTimes) {
  for (int k = 0; k <= 3; ++k) {
    SCOPED_TRACE(k);
    ASSERT_TRUE(fs::is_regular_file(snapshot(k)));
    H5 file(H5Fopen(snapshot(k).c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
    EXPECT_EQ(root_attribute<double>(file, "time", H5T_NATIVE_DOUBLE),
              std::min(interval * k, scene_->end_time));
  }
  EXPECT_FALSE(fs::exists(snapshot(4)));
}

// The last snapshot against the checkpoint written at the same step: the state bit for bit.
TEST_F(ParaviewFields, VectorsAndSplitFieldsHoldTheState) {
  const Checkpoint end = read_checkpoint(dir_->path() / "checkpoint.h5");
  const auto& s = end.state;
  const std::size_t n = s.size();
  H5 file(H5Fopen(snapshot(3).c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  EXPECT_EQ(root_attribute<long long>(file, "step", H5T_NATIVE_LLONG), end.solver.steps);
  std::vector<hsize_t> dims;
  const auto position = read_doubles(file, "/coordinates", dims);
  EXPECT_EQ(dims, (std::vector<hsize_t>{n, 3}));
  const auto velocity = read_doubles(file, "/fields/velocity", dims);
  EXPECT_EQ(dims, (std::vector<hsize_t>{n, 3}));
  const auto acceleration = read_doubles(file, "/fields/acceleration", dims);
  EXPECT_EQ(dims, (std::vector<hsize_t>{n, 3}));
  const auto rho = read_doubles(file, "/fields/rho", dims);
  EXPECT_EQ(dims, std::vector<hsize_t>{n});
  const auto solid_rho = read_doubles(file, "/fields/solid_rho", dims);
  const auto p = read_doubles(file, "/fields/p", dims);
  const auto solid_p = read_doubles(file, "/fields/solid_p", dims);
  std::size_t fluid = 0, solid = 0, moving = 0;
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_TRUE(same_bits(position[3 * i], s.x(i)) && same_bits(position[3 * i + 1], s.y(i)));
    EXPECT_TRUE(same_bits(velocity[3 * i], s.vx(i)) && same_bits(velocity[3 * i + 1], s.vy(i)));
    EXPECT_TRUE(same_bits(acceleration[3 * i], s.ax(i)) &&
                same_bits(acceleration[3 * i + 1], s.ay(i)));
    EXPECT_EQ(position[3 * i + 2], 0.0);
    EXPECT_EQ(velocity[3 * i + 2], 0.0);
    EXPECT_EQ(acceleration[3 * i + 2], 0.0);
    moving += s.vx(i) != 0 || s.vy(i) != 0;
    if (s.kind(i) == static_cast<int>(ParticleKind::fluid)) {
      ++fluid;
      EXPECT_TRUE(same_bits(rho[i], s.rho(i)) && same_bits(p[i], s.p(i))) << i;
      EXPECT_TRUE(std::isnan(solid_rho[i]) && std::isnan(solid_p[i])) << i;
    } else {
      ++solid;
      EXPECT_TRUE(std::isnan(rho[i]) && std::isnan(p[i])) << i;
      EXPECT_TRUE(same_bits(solid_rho[i], s.rho(i)) && same_bits(solid_p[i], s.p(i))) << i;
    }
  }
  // Both kinds are present and the fluid moves, so every branch above was taken.
  EXPECT_GT(fluid, 0u);
  EXPECT_GT(solid, 0u);
  EXPECT_GT(moving, 0u);
  EXPECT_EQ(H5Lexists(file, "/fields/x", H5P_DEFAULT), 0);  // positions only as the geometry
  EXPECT_EQ(H5Lexists(file, "/fields/vx", H5P_DEFAULT), 0);
}

TEST_F(ParaviewFields, IndexValuesHaveNamesInTheFileAndInParaview) {
  H5 file(H5Fopen(snapshot(1).c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  EXPECT_EQ(read_strings(file, "/legend/material"), (std::vector<std::string>{"liquid", "wall"}));
  EXPECT_EQ(read_strings(file, "/legend/kind"), (std::vector<std::string>{"fluid", "solid"}));
  EXPECT_EQ(read_strings(file, "/legend/group"), std::vector<std::string>{"substrate"});
  const std::string xmf = capsph::testing::read_text(dir_->path() / "particles.xmf");
  const std::string grid = xmf.substr(xmf.find("<Grid Name=\"snap_000001\""));
  EXPECT_EQ(field_data(grid, "material=liquid"), "0");
  EXPECT_EQ(field_data(grid, "material=wall"), "1");
  EXPECT_EQ(field_data(grid, "kind=fluid"), "0");
  EXPECT_EQ(field_data(grid, "kind=solid"), "1");
  EXPECT_EQ(field_data(grid, "group=substrate"), "0");
  EXPECT_EQ(field_data(grid, "scene_name=tube_quick"), "0");
  EXPECT_EQ(field_data(grid, "threads"), "1");
}

TEST_F(ParaviewFields, StepAndTimeAreFieldDataOfEveryGrid) {
  const std::string xmf = capsph::testing::read_text(dir_->path() / "particles.xmf");
  for (int k = 0; k <= 3; ++k) {
    SCOPED_TRACE(k);
    const std::string name = "<Grid Name=\"snap_00000" + std::to_string(k) + "\"";
    ASSERT_NE(xmf.find(name), std::string::npos);
    const std::string grid =
        xmf.substr(xmf.find(name), xmf.find("</Grid>", xmf.find(name)) - xmf.find(name));
    H5 file(H5Fopen(snapshot(k).c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
    EXPECT_EQ(std::stoll(field_data(grid, "step")),
              root_attribute<long long>(file, "step", H5T_NATIVE_LLONG));
    EXPECT_EQ(std::strtod(field_data(grid, "time").c_str(), nullptr),
              root_attribute<double>(file, "time", H5T_NATIVE_DOUBLE));
    // Vectors are declared as such, with three components per particle.
    EXPECT_NE(grid.find("<Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">"),
              std::string::npos);
    EXPECT_NE(
        grid.find("<Attribute Name=\"acceleration\" AttributeType=\"Vector\" Center=\"Node\">"),
        std::string::npos);
  }
}

}  // namespace
