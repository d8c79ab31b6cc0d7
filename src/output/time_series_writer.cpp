#include "output/time_series_writer.hpp"

#include "output/atomic_file.hpp"
#include "output/profiling_region.hpp"

#include <cstdio>
#include <iostream>
#include <set>
#include <stdexcept>

namespace capsph {

std::vector<std::string> TimeSeriesWriter::standard_columns() {
  return {
      "time", "step", "dt", "kinetic_energy", "momentum_x", "momentum_y", "max_density_deviation"};
}

TimeSeriesWriter::TimeSeriesWriter(std::filesystem::path output_dir, RunInfo info,
                                   std::vector<std::string> columns)
    : output_dir_(std::move(output_dir)), columns_(std::move(columns)) {
  if (columns_.empty()) throw std::invalid_argument("time series: no columns");
  std::set<std::string> seen;
  for (const std::string& c : columns_) {
    if (c.empty() || c.find_first_of(",\"# \t\r\n") != std::string::npos)
      throw std::invalid_argument("time series: invalid column name '" + c + "'");
    if (!seen.insert(c).second)
      throw std::invalid_argument("time series: duplicate column '" + c + "'");
  }
  header_ =
      "# capsph time series, format in docs/output_format.md\n" + run_info_comment_block(info);
  for (std::size_t i = 0; i < columns_.size(); ++i) header_ += (i ? "," : "") + columns_[i];
  header_ += '\n';
  ensure_directory(output_dir_);
  flush();
}

TimeSeriesWriter::~TimeSeriesWriter() {
  if (pending_rows() == 0) return;
  try {
    flush();
  } catch (const std::exception& e) {
    std::cerr << "capsph: " << e.what() << '\n';
  }
}

void TimeSeriesWriter::add_row(const std::vector<double>& values) {
  if (values.size() != columns_.size())
    throw std::invalid_argument("time series: row has " + std::to_string(values.size()) +
                                " values for " + std::to_string(columns_.size()) + " columns");
  char number[32];
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::snprintf(number, sizeof number, "%.17g", values[i]);
    if (i) body_ += ',';
    body_ += number;
  }
  body_ += '\n';
  ++rows_;
}

void TimeSeriesWriter::flush() {
  impl::ProfilingRegion region("capsph::output::time_series_flush");
  write_text_atomically(path(), header_ + body_);
  flushed_rows_ = rows_;
  last_flush_ = std::chrono::steady_clock::now();
}

bool TimeSeriesWriter::flush_if_due(std::size_t max_rows, double max_seconds) {
  if (pending_rows() == 0) return false;
  const double since =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - last_flush_).count();
  if (pending_rows() < max_rows && since < max_seconds) return false;
  flush();
  return true;
}

}  // namespace capsph
