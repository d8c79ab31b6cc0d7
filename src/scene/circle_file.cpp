#include "scene/circle_file.hpp"

#include "scene/scene_toml.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace capsph {

namespace {

std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return fields;
}

// The whole field as a number, or false (strtod alone would accept "1.5abc" and "nan").
bool parse_number(const std::string& field, Real& value) {
  if (field.empty()) return false;
  errno = 0;
  char* end = nullptr;
  value = std::strtod(field.c_str(), &end);
  return end == field.c_str() + field.size() && errno != ERANGE && std::isfinite(value);
}

bool is_header(const std::vector<std::string>& fields) {
  static const char* const names[] = {"x", "y", "r"};
  if (fields.size() != 3) return false;
  for (int k = 0; k < 3; ++k)
    if (fields[static_cast<std::size_t>(k)].size() != 1 ||
        std::tolower(static_cast<unsigned char>(fields[static_cast<std::size_t>(k)][0])) !=
            names[k][0])
      return false;
  return true;
}

// A field as shown in a message: printable ASCII, at most 40 characters.
std::string shown(const std::string& field) {
  std::string out;
  for (const char c : field.substr(0, 40))
    out += std::isprint(static_cast<unsigned char>(c)) ? c : '?';
  return field.size() > 40 ? out + "..." : out;
}

[[noreturn]] void fail(const std::string& file, int line, const std::string& what) {
  throw CircleFileError(file + (line > 0 ? ":" + std::to_string(line) : "") + ": " + what, line);
}

}  // namespace

std::vector<CircleShape> parse_circle_file(const std::string& text, const std::string& shown_name) {
  std::vector<CircleShape> circles;
  std::istringstream in(text);
  std::string raw;
  int line = 0;
  bool header_allowed = true;
  static const char* const names[] = {"x", "y", "r"};
  while (std::getline(in, raw)) {
    ++line;
    if (line == 1 && raw.compare(0, 3, "\xEF\xBB\xBF") == 0) raw = raw.substr(3);  // UTF-8 BOM
    const std::string content = trim(raw);
    if (content.empty() || content[0] == '#') continue;
    const std::vector<std::string> fields = split_fields(content);
    if (header_allowed && is_header(fields)) {
      header_allowed = false;
      continue;
    }
    header_allowed = false;
    if (fields.size() != 3)
      fail(shown_name, line,
           "expected three comma-separated numbers \"x, y, r\" (m), got " +
               std::to_string(fields.size()) + (fields.size() == 1 ? " field" : " fields"));
    Real v[3];
    for (int k = 0; k < 3; ++k)
      if (!parse_number(fields[static_cast<std::size_t>(k)], v[k]))
        fail(shown_name, line,
             std::string("field ") + names[k] + ": expected a finite number (m), got '" +
                 shown(fields[static_cast<std::size_t>(k)]) + "'");
    if (!(v[2] > 0))
      fail(shown_name, line,
           "field r: expected a positive radius (m), got " + detail::format_real(v[2]));
    circles.push_back(CircleShape{{v[0], v[1]}, v[2], line});
  }
  if (circles.empty())
    fail(shown_name, 0, "holds no circles (expected lines \"x, y, r\" in metres)");
  return circles;
}

std::vector<CircleShape> read_circle_file(const std::string& path, const std::string& shown_name) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    fail(shown_name, 0, "cannot read the circle file: it is a directory");
  // A device or a pipe (/dev/zero) could be read forever.
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    fail(shown_name, 0, "cannot read the circle file: it is not a regular file");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    fail(shown_name, 0,
         std::string("cannot open the circle file") +
             (err ? std::string(": ") + std::strerror(err) : ""));
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) fail(shown_name, 0, "cannot read the circle file");
  return parse_circle_file(text.str(), shown_name);
}

}  // namespace capsph
