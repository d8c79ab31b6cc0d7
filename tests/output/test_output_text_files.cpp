// The text outputs: series.csv (metadata header, column names, rows that read back bit for bit)
// and run.toml (valid TOML carrying the metadata and the summary exactly), plus the run-info
// helpers they share.
#include "support/temp_dir.hpp"
#include "output/run_record.hpp"
#include "output/time_series_writer.hpp"

#include <gtest/gtest.h>
#include <toml.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace capsph;
namespace fs = std::filesystem;

using capsph::testing::TempDir;

using capsph::testing::read_text;
constexpr auto entries = capsph::testing::directory_entries;

std::vector<std::string> lines_of(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

RunInfo sample_info() {
  RunInfo info;
  info.scene_name = "dam \"break\"";
  info.scene_file = "cases/dam break.toml";
  info.scene_text =
      "# dam\n[scene]\nname = \"dam\"\t# café \\ \"\"\" '''\n\n[[block]]\r\nmax = [1, 2]\n";
  info.parameters = "spacing = 0.01\nkernel = \"wendland_c2\"";  // no final newline
  info.backend = "serial";
  info.threads = 3;
  info.start_time = "2024-05-01T12:34:56Z";
  info.command_line = "capsph run 'cases/dam break.toml'";
  return info;
}

// Reads back the "# key: value" / "# key: |" + "#   line" comment block of a CSV header.
std::map<std::string, std::string> parse_comment_block(const std::vector<std::string>& lines) {
  std::map<std::string, std::string> values;
  std::string block_key;
  std::vector<std::string> block;
  const auto end_block = [&] {
    if (block_key.empty()) return;
    std::string value;
    for (std::size_t i = 0; i < block.size(); ++i) value += (i ? "\n" : "") + block[i];
    values[block_key] = value;
    block_key.clear();
    block.clear();
  };
  for (const std::string& line : lines) {
    if (line.rfind("#", 0) != 0) break;
    if (line.rfind("#   ", 0) == 0 && !block_key.empty()) {
      block.push_back(line.substr(4));
      continue;
    }
    end_block();
    const std::size_t colon = line.find(": ");
    if (colon == std::string::npos) continue;  // the title line
    const std::string key = line.substr(2, colon - 2), value = line.substr(colon + 2);
    if (value == "|")
      block_key = key;
    else
      values[key] = value;
  }
  end_block();
  return values;
}

void expect_metadata(const std::map<std::string, std::string>& found, const RunInfo& info) {
  std::size_t entries_count = 0;
  visit_run_info(info, [&](const char* key, const auto& value) {
    ++entries_count;
    std::string expected;
    if constexpr (std::is_same_v<std::decay_t<decltype(value)>, std::string>)
      expected = value;
    else
      expected = std::to_string(value);
    ASSERT_EQ(found.count(key), 1u) << key;
    EXPECT_EQ(found.at(key), expected) << key;
  });
  EXPECT_EQ(found.size(), entries_count);
}

// Doubles from random bit patterns (every exponent and payload), plus the edge cases.
std::vector<double> awkward_doubles(std::size_t count) {
  std::vector<double> values = {0.0,
                                -0.0,
                                0.1,
                                1.0 / 3,
                                std::numeric_limits<double>::denorm_min(),
                                std::numeric_limits<double>::max(),
                                std::numeric_limits<double>::lowest(),
                                std::numeric_limits<double>::infinity(),
                                123456789.0};
  std::mt19937_64 bits(12345);
  while (values.size() < count) {
    const std::uint64_t b = bits();
    double v;
    std::memcpy(&v, &b, sizeof v);
    if (std::isfinite(v)) values.push_back(v);
  }
  return values;
}

TEST(TimeSeriesWriter, HeaderAndRowsReadBackExactly) {
  TempDir dir;
  const RunInfo info = sample_info();
  std::vector<std::string> columns = TimeSeriesWriter::standard_columns();
  EXPECT_EQ(columns, (std::vector<std::string>{"time", "step", "dt", "kinetic_energy", "momentum_x",
                                               "momentum_y", "max_density_deviation"}));
  columns.push_back("surface_energy");
  const std::vector<double> values = awkward_doubles(8 * 40);
  {
    TimeSeriesWriter series(dir.path() / "out", info, columns);
    for (std::size_t r = 0; r < 40; ++r)
      series.add_row(std::vector<double>(values.begin() + 8 * r, values.begin() + 8 * (r + 1)));
    EXPECT_EQ(series.rows(), 40u);
    series.flush();
    EXPECT_EQ(series.pending_rows(), 0u);
  }
  EXPECT_EQ(entries(dir.path() / "out"), std::vector<std::string>{"series.csv"});

  const auto lines = lines_of(dir.path() / "out" / "series.csv");
  std::size_t first_data = 0;
  while (first_data < lines.size() && lines[first_data].rfind("#", 0) == 0) ++first_data;
  EXPECT_NE(lines[0].find("capsph time series"), std::string::npos);
  expect_metadata(parse_comment_block(lines), info);
  ASSERT_EQ(lines.size(), first_data + 1 + 40);
  EXPECT_EQ(
      lines[first_data],
      "time,step,dt,kinetic_energy,momentum_x,momentum_y,max_density_deviation,surface_energy");
  for (std::size_t r = 0; r < 40; ++r) {
    std::istringstream row(lines[first_data + 1 + r]);
    std::size_t c = 0;
    for (std::string cell; std::getline(row, cell, ','); ++c) {
      ASSERT_LT(c, 8u);
      const double back = std::strtod(cell.c_str(), nullptr);
      EXPECT_EQ(std::memcmp(&back, &values[8 * r + c], sizeof back), 0)
          << cell << " row " << r << " column " << c;
    }
    EXPECT_EQ(c, 8u);
  }
}

TEST(TimeSeriesWriter, RowsReachTheFileOnFlushOrDestruction) {
  TempDir dir;
  const fs::path path = dir.path() / "series.csv";
  const auto data_lines = [&] {
    std::size_t n = 0;
    for (const std::string& line : lines_of(path)) n += line.rfind("#", 0) != 0;
    return n - 1;  // minus the column-name line
  };
  {
    TimeSeriesWriter series(dir.path(), sample_info(), {"time", "energy"});
    EXPECT_EQ(data_lines(), 0u);  // the header is written at once
    series.add_row({0.0, 1.0});
    series.add_row({0.5, 2.0});
    EXPECT_EQ(data_lines(), 0u);  // buffered
    EXPECT_FALSE(series.flush_if_due(3, 1e9));
    series.add_row({1.0, 3.0});
    EXPECT_TRUE(series.flush_if_due(3, 1e9));
    EXPECT_EQ(data_lines(), 3u);
    series.add_row({1.5, 4.0});
    EXPECT_TRUE(series.flush_if_due(1000, 0.0));  // time-based
    EXPECT_EQ(data_lines(), 4u);
    EXPECT_FALSE(series.flush_if_due(0, 0.0));  // nothing pending
    series.add_row({2.0, 5.0});
    EXPECT_THROW(series.add_row({1.0}), std::invalid_argument);
  }
  EXPECT_EQ(data_lines(), 5u);  // the destructor flushed
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"series.csv"});
}

TEST(TimeSeriesWriter, RejectsBadColumnNames) {
  TempDir dir;
  for (const std::vector<std::string>& columns :
       std::vector<std::vector<std::string>>{{}, {"a", "a"}, {"a,b"}, {""}, {"two words"}})
    EXPECT_THROW(TimeSeriesWriter(dir.path(), sample_info(), columns), std::invalid_argument);
  EXPECT_TRUE(entries(dir.path()).empty());
}

TEST(TimeSeriesWriter, UncreatableDirectoryThrowsWithPath) {
  TempDir dir;
  std::ofstream(dir.path() / "plain_file") << "x";
  const fs::path bad = dir.path() / "plain_file" / "out";
  try {
    TimeSeriesWriter series(bad, sample_info(), {"time"});
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(bad.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"plain_file"});
}

TEST(TimeSeriesWriter, FailedFlushLeavesTheLastCompleteFile) {
  TempDir dir;
  TimeSeriesWriter series(dir.path(), sample_info(), {"time"});
  series.add_row({1.0});
  series.flush();
  const auto before = lines_of(series.path());
  // Replace the file by a directory: the rename of the next flush fails.
  fs::remove(series.path());
  fs::create_directory(series.path());
  series.add_row({2.0});
  try {
    series.flush();
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(series.path().string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(series.pending_rows(), 1u);
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"series.csv"});
  fs::remove(series.path());
  series.flush();  // once writable again, nothing is lost
  auto after = lines_of(series.path());
  ASSERT_EQ(after.size(), before.size() + 1);
  EXPECT_EQ(after.back(), "2");
}

TEST(RunRecord, IsValidTomlWithExactMetadataAndSummary) {
  TempDir dir;
  const RunInfo info = sample_info();
  RunSummary summary;
  summary.steps = 1234;
  summary.final_time = 0.5;
  summary.particles = 4096;
  summary.wall_time = 12.25;
  summary.particle_steps_per_second = 1.0 / 3;
  summary.warnings = {"dt fell below 1e-9 at step 17", "line\nbreak \"quoted\" \\ tab\t"};
  const fs::path path = write_run_record(dir.path() / "out", info, summary);
  EXPECT_EQ(path, dir.path() / "out" / "run.toml");
  EXPECT_EQ(entries(dir.path() / "out"), std::vector<std::string>{"run.toml"});

  const toml::value record = toml::parse(path.string());
  visit_run_info(info, [&](const char* key, const auto& value) {
    using T = std::decay_t<decltype(value)>;
    // Braces: nvcc's front end does not take a gtest assertion as the bare body of an
    // if constexpr inside a generic lambda.
    if constexpr (std::is_same_v<T, std::string>) {
      EXPECT_EQ(toml::find<std::string>(record, "run", key), value) << key;
    } else {
      EXPECT_EQ(toml::find<int>(record, "run", key), value) << key;
    }
  });
  const toml::value& s = toml::find(record, "summary");
  EXPECT_EQ(toml::find<std::string>(s, "status"), "completed");
  EXPECT_EQ(toml::find<long>(s, "steps"), 1234);
  EXPECT_EQ(toml::find<double>(s, "final_time"), 0.5);
  EXPECT_EQ(toml::find<long>(s, "particles"), 4096);
  EXPECT_EQ(toml::find<double>(s, "wall_time"), 12.25);
  EXPECT_EQ(toml::find<double>(s, "particle_steps_per_second"), 1.0 / 3);
  EXPECT_EQ(toml::find<std::vector<std::string>>(s, "warnings"), summary.warnings);
  EXPECT_EQ(toml::find<std::string>(s, "end_time").size(), 20u);

  summary.warnings.clear();
  summary.status = "failed: density blew up";
  write_run_record(dir.path() / "out", info, summary);  // replaces the record
  const toml::value again = toml::parse(path.string());
  EXPECT_TRUE(toml::find<std::vector<std::string>>(again, "summary", "warnings").empty());
  EXPECT_EQ(toml::find<std::string>(again, "summary", "status"), "failed: density blew up");
  EXPECT_EQ(entries(dir.path() / "out"), std::vector<std::string>{"run.toml"});
}

TEST(RunRecord, UncreatableDirectoryThrowsWithPath) {
  TempDir dir;
  std::ofstream(dir.path() / "plain_file") << "x";
  const fs::path bad = dir.path() / "plain_file" / "out";
  try {
    write_run_record(bad, sample_info(), RunSummary{});
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(bad.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"plain_file"});
}

toml::value parse_toml(const std::string& text) {
  std::istringstream in(text);
  return toml::parse(in, "text");
}

TEST(RunRecord, TomlFloatsAndStringsReadBackExactly) {
  for (double v : awkward_doubles(200)) {
    const toml::value doc = parse_toml("x = " + toml_float(v));
    const double back = toml::find<double>(doc, "x");
    EXPECT_EQ(std::memcmp(&back, &v, sizeof v), 0) << toml_float(v);
  }
  EXPECT_EQ(toml_float(3.0), "3.0");
  EXPECT_EQ(toml_float(-std::numeric_limits<double>::infinity()), "-inf");
  std::string every_byte;
  for (int c = 1; c < 128; ++c) every_byte += static_cast<char>(c);
  every_byte += "é\u00e9\u4e2d";
  for (const std::string& text :
       {every_byte, std::string("\""), std::string("a\"\"\"\"b\"\"\n\"\"\"")})
    for (bool multiline : {false, true}) {
      const toml::value doc = parse_toml("s = " + toml_string(text, multiline));
      EXPECT_EQ(toml::find<std::string>(doc, "s"), text) << toml_string(text, multiline);
    }
}

TEST(RunInfo, Helpers) {
  EXPECT_EQ(iso8601_utc(std::chrono::system_clock::from_time_t(1714566896)),
            "2024-05-01T12:34:56Z");
  EXPECT_EQ(iso8601_utc_now().size(), 20u);
  const char* argv[] = {"capsph", "run", "cases/dam break.toml", "--set", "name=it's", ""};
  EXPECT_EQ(command_line_string(6, argv),
            "capsph run 'cases/dam break.toml' --set 'name=it'\\''s' ''");
  const RunInfo info;
  EXPECT_EQ(info.code_version, version_string());
  EXPECT_EQ(info.git_description, git_description());
  EXPECT_EQ(info.kokkos_version, compat::kokkos_version_string());
  EXPECT_EQ(info.start_time.size(), 20u);
}

}  // namespace
