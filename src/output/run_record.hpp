#pragma once
// The run record: output_dir/run.toml, with the full run metadata and the final summary of the
// run, written atomically when the run ends (or stops on an error).
#include "core/toml_text.hpp"
#include "output/run_info.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace capsph {

struct RunSummary {
  std::string status = "completed";  // e.g. "completed", "failed: <reason>"
  long steps = 0;                    // time steps taken
  double final_time = 0;             // simulated time reached (s)
  long particles = 0;                // particle count
  double wall_time = 0;              // s, from start to the end of the last step
  double particle_steps_per_second = 0;
  long neighbour_builds = 0;          // in this session (docs/solver.md, the skin)
  std::vector<std::string> warnings;  // in the order they were raised
  std::string end_time = iso8601_utc_now();
};

// How the status of a run a signal stopped begins (its checkpoint written): the study continues
// such runs (study/run_cache.hpp).
inline constexpr const char* interrupted_status = "interrupted";
inline bool is_interrupted_status(const std::string& status) {
  return status.rfind(interrupted_status, 0) == 0;
}

// The TOML text of the record: a [run] table (visit_run_info's entries) and a [summary] table.
std::string run_record_toml(const RunInfo& info, const RunSummary& summary);

// Writes output_dir/run.toml atomically (creating output_dir if missing); returns its path.
// Throws std::runtime_error naming the path on failure.
std::filesystem::path write_run_record(const std::filesystem::path& output_dir, const RunInfo& info,
                                       const RunSummary& summary);

}  // namespace capsph
