#pragma once
// Run metadata recorded in every output file, so any file on its own says which scene, which
// parameters, which code and which machine configuration produced it (docs/output_format.md).
#include "core/kokkos_compat.hpp"
#include "core/physics_revision.hpp"
#include "core/version.hpp"

#include <chrono>
#include <string>

namespace capsph {

// Current UTC time as ISO 8601 with second resolution, e.g. "2024-05-01T12:34:56Z".
std::string iso8601_utc(std::chrono::system_clock::time_point when);
inline std::string iso8601_utc_now() { return iso8601_utc(std::chrono::system_clock::now()); }

// The command line as one string a POSIX shell would split back into the same words
// (words with spaces or shell metacharacters are single-quoted).
std::string command_line_string(int argc, const char* const* argv);

struct RunInfo {
  std::string scene_name;
  std::string scene_file;  // path of the scene file as given
  std::string scene_text;  // its full text
  std::string parameters;  // the resolved parameters (defaults and overrides applied), TOML
  std::string code_version = version_string();
  std::string git_description = capsph::git_description();
  int physics_revision = capsph::physics_revision;  // core/physics_revision.hpp
  std::string kokkos_version = compat::kokkos_version_string();
  std::string build = build_description();  // compiler and flags (last bits depend on them)
  std::string backend;                      // "serial" or "openmp"
  int threads = 1;
  std::string start_time = iso8601_utc_now();
  std::string command_line;
};

// The metadata list, written once: calls f(key, value) for every entry in a fixed order, with
// value a const std::string& or an int. Every writer walks this, so a new entry is one line here.
template <class F>
void visit_run_info(const RunInfo& info, F&& f) {
  f("scene_name", info.scene_name);
  f("scene_file", info.scene_file);
  f("scene_text", info.scene_text);
  f("parameters", info.parameters);
  f("code_version", info.code_version);
  f("git_description", info.git_description);
  f("physics_revision", info.physics_revision);
  f("kokkos_version", info.kokkos_version);
  f("build", info.build);
  f("backend", info.backend);
  f("threads", info.threads);
  f("start_time", info.start_time);
  f("command_line", info.command_line);
}

// The metadata as '#' comment lines for text files (CSV). A single-line value is "# key: value";
// a value with newlines is "# key: |" followed by one "#   line" per line, so joining those lines
// with '\n' gives the value back exactly (a last "#   " line means it ended with a newline).
std::string run_info_comment_block(const RunInfo& info);

}  // namespace capsph
