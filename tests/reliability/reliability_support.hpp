#pragma once
// Shared pieces of the reliability tests: the small dam break, a temporary directory and a
// bitwise comparison of particle states.
#include "support/temp_dir.hpp"
#include "core/execution_spaces.hpp"
#include "scene/scene.hpp"
#include "scene/scene_reader.hpp"
#include "state/particle_state.hpp"
#include "support/case_files.hpp"

#include <Kokkos_Core.hpp>

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace capsph::testing {

// A coarse dam break (about 1400 particles): walls, adaptive dt, a reorder every 10 steps.
inline Scene small_dam_break(const std::vector<std::string>& extra = {}) {
  std::vector<std::string> overrides{"discretisation.spacing=0.05", "domain.min=[-0.2, -0.2]",
                                     "domain.max=[4.2, 5.0]"};
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  return read_scene(case_path("dam_break.toml"), overrides);
}

// Fields whose bits differ (same order: element i against element i), at most `report` named.
inline std::size_t count_bitwise_differences(const ParticleState<Kokkos::HostSpace>& a,
                                             const ParticleState<Kokkos::HostSpace>& b,
                                             std::size_t report = 5) {
  if (a.size() != b.size()) {
    ADD_FAILURE() << "sizes differ: " << a.size() << " vs " << b.size();
    return a.size() + b.size();
  }
  std::size_t mismatches = 0;
  visit_fields(
      [&](const char* name, const auto& x, const auto& y) {
        for (std::size_t i = 0; i < x.extent(0); ++i)
          if (std::memcmp(&x(i), &y(i), sizeof(x(i))) != 0 && mismatches++ < report)
            ADD_FAILURE() << name << "[" << i << "] differs: " << x(i) << " vs " << y(i);
      },
      a, b);
  return mismatches;
}

inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Files under `dir` (recursively) whose name is a temporary of atomic_file.hpp.
inline std::vector<std::string> temporary_files(const std::filesystem::path& dir) {
  std::vector<std::string> found;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.path().filename().string().find(".tmp.") != std::string::npos)
      found.push_back(e.path().string());
  return found;
}

}  // namespace capsph::testing
