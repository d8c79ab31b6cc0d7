#include "output/run_record.hpp"

#include "output/atomic_file.hpp"

#include <cmath>
#include <cstdio>
#include <type_traits>

namespace capsph {

std::string run_record_toml(const RunInfo& info, const RunSummary& summary) {
  std::string out = "# capsph run record (docs/output_format.md)\n\n[run]\n";
  visit_run_info(info, [&out](const char* key, const auto& value) {
    if constexpr (std::is_same_v<std::decay_t<decltype(value)>, std::string>)
      out += std::string(key) + " = " + toml_string(value, value.find('\n') != std::string::npos) +
             "\n";
    else
      out += std::string(key) + " = " + std::to_string(value) + "\n";
  });
  out += "\n[summary]\n";
  out += "status = " + toml_string(summary.status) + "\n";
  out += "steps = " + std::to_string(summary.steps) + "\n";
  out += "final_time = " + toml_float(summary.final_time) + "\n";
  out += "particles = " + std::to_string(summary.particles) + "\n";
  out += "wall_time = " + toml_float(summary.wall_time) + "\n";
  out += "particle_steps_per_second = " + toml_float(summary.particle_steps_per_second) + "\n";
  out += "neighbour_builds = " + std::to_string(summary.neighbour_builds) + "\n";
  out += "end_time = " + toml_string(summary.end_time) + "\n";
  out += "warnings = [";
  for (std::size_t i = 0; i < summary.warnings.size(); ++i)
    out += std::string(i ? "," : "") + "\n  " + toml_string(summary.warnings[i]);
  out += summary.warnings.empty() ? "]\n" : ",\n]\n";
  return out;
}

std::filesystem::path write_run_record(const std::filesystem::path& output_dir, const RunInfo& info,
                                       const RunSummary& summary) {
  ensure_directory(output_dir);
  const std::filesystem::path path = output_dir / "run.toml";
  write_text_atomically(path, run_record_toml(info, summary));
  return path;
}

}  // namespace capsph
