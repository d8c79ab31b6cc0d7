#pragma once
// A run's time series read back from <run>/series.csv (docs/output_format.md): '#' comment lines,
// one header line of column names, then rows of numbers printed with %.17g (read back bit for
// bit, nan and inf included).
#include <stdexcept>
#include <string>
#include <vector>

namespace capsph {

// A malformed series file; the message starts with "file:line: ".
class SeriesError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class SeriesTable {
 public:
  SeriesTable() = default;
  SeriesTable(std::string file, std::vector<std::string> names,
              std::vector<std::vector<double>> columns);

  const std::string& file() const { return file_; }
  const std::vector<std::string>& names() const { return names_; }
  std::size_t rows() const { return columns_.empty() ? 0 : columns_.front().size(); }
  bool has(const std::string& name) const;
  // The column's values; throws SeriesError naming the file and the column when it is absent.
  const std::vector<double>& column(const std::string& name) const;

 private:
  std::string file_;
  std::vector<std::string> names_;
  std::vector<std::vector<double>> columns_;
};

// Parses series text; `file` names it in messages. Throws SeriesError.
SeriesTable parse_series(const std::string& text, const std::string& file);
// Reads a series file. Throws SeriesError (also when it cannot be opened).
SeriesTable read_series(const std::string& path);

}  // namespace capsph
