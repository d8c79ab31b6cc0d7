#pragma once
// A list of circles in a CSV file (docs/scene_reference.md, [[block]] shape = "circles"):
// one circle per line as "x, y, r" in metres (centre and radius), fields separated by commas
// with optional spaces; blank lines and lines starting with '#' are skipped, and the first
// other line may be the header "x, y, r".
#include "scene/scene.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace capsph {

// A malformed file: what() is "FILE:LINE: what was expected" ("FILE: ..." without a line).
class CircleFileError : public std::runtime_error {
 public:
  CircleFileError(const std::string& message, int line)
      : std::runtime_error(message), line_(line) {}
  int line() const { return line_; }

 private:
  int line_;
};

// Reads the circles of `path` (each with its line number); `shown_name` names the file in
// messages. Throws CircleFileError for a file that cannot be read, a line that is not three
// finite numbers, a radius that is not positive, or a file without circles.
std::vector<CircleShape> read_circle_file(const std::string& path, const std::string& shown_name);

// Parses the text of such a file (the reader's work, without the file system).
std::vector<CircleShape> parse_circle_file(const std::string& text, const std::string& shown_name);

}  // namespace capsph
