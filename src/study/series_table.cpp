#include "study/series_table.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace capsph {

SeriesTable::SeriesTable(std::string file, std::vector<std::string> names,
                         std::vector<std::vector<double>> columns)
    : file_(std::move(file)), names_(std::move(names)), columns_(std::move(columns)) {}

bool SeriesTable::has(const std::string& name) const {
  for (const auto& n : names_)
    if (n == name) return true;
  return false;
}

const std::vector<double>& SeriesTable::column(const std::string& name) const {
  for (std::size_t k = 0; k < names_.size(); ++k)
    if (names_[k] == name) return columns_[k];
  std::string known;
  for (const auto& n : names_) known += (known.empty() ? "" : ", ") + n;
  throw SeriesError(file_ + ": no column '" + name + "' (columns: " + known + ")");
}

namespace {

std::vector<std::string> split_commas(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = line.find(',', begin);
    fields.push_back(line.substr(begin, end == std::string::npos ? end : end - begin));
    if (end == std::string::npos) return fields;
    begin = end + 1;
  }
}

[[noreturn]] void fail(const std::string& file, long line, const std::string& what) {
  throw SeriesError(file + ":" + std::to_string(line) + ": " + what);
}

}  // namespace

SeriesTable parse_series(const std::string& text, const std::string& file) {
  std::istringstream in(text);
  std::string line;
  long number = 0;
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> fields = split_commas(line);
    if (names.empty()) {
      for (const auto& f : fields)
        if (f.empty()) fail(file, number, "empty column name in the header line");
      names = fields;
      columns.assign(names.size(), {});
      continue;
    }
    if (fields.size() != names.size())
      fail(file, number,
           "expected " + std::to_string(names.size()) + " comma-separated values, got " +
               std::to_string(fields.size()));
    for (std::size_t k = 0; k < fields.size(); ++k) {
      // strtod reads %.17g text back exactly, and "nan" / "inf" too.
      const char* begin = fields[k].c_str();
      char* end = nullptr;
      const double v = std::strtod(begin, &end);
      if (fields[k].empty() || *end != '\0')
        fail(file, number, "column '" + names[k] + "': expected a number, got '" + fields[k] + "'");
      columns[k].push_back(v);
    }
  }
  if (names.empty()) fail(file, number, "no header line (every line is a comment or empty)");
  return SeriesTable(file, std::move(names), std::move(columns));
}

SeriesTable read_series(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SeriesError(path + ": cannot open the time series");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_series(text.str(), path);
}

}  // namespace capsph
