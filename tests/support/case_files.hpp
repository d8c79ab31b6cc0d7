#pragma once
// Paths of the repository's scene files, found from this header's location.
#include <filesystem>
#include <string>

namespace capsph::testing {

inline std::string repository_path(const std::string& relative) {
  const auto root = std::filesystem::path(__FILE__).parent_path().parent_path().parent_path();
  return (root / relative).string();
}

inline std::string case_path(const std::string& name) { return repository_path("cases/" + name); }

}  // namespace capsph::testing
