#include "study/run_cache.hpp"

#include "core/version.hpp"
#include "output/run_record.hpp"

#include <toml.hpp>

namespace capsph {

CachedRun find_cached_run(const std::filesystem::path& run_dir, const std::string& scene_text,
                          const std::string& parameters) {
  CachedRun c;
  const std::filesystem::path record = run_dir / "run.toml";
  std::error_code ec;
  if (!std::filesystem::exists(record, ec)) {
    c.reason = "no run.toml";
    return c;
  }
  if (!std::filesystem::exists(run_dir / "series.csv", ec)) {
    c.reason = "no series.csv";
    return c;
  }
  try {
    const toml::value v = toml::parse(record.string());
    const std::string status = toml::find<std::string>(v, "summary", "status");
    const bool interrupted = is_interrupted_status(status);
    if (status != "completed" && !interrupted) {
      c.reason = "status: " + status;
      return c;
    }
    if (toml::find<std::string>(v, "run", "scene_text") != scene_text) {
      c.reason = "the scene file changed";
      return c;
    }
    if (toml::find<std::string>(v, "run", "parameters") != parameters) {
      c.reason = "other parameters or overrides";
      return c;
    }
    // Results of another build are not this build's results.
    if (toml::find<std::string>(v, "run", "code_version") != version_string() ||
        toml::find<std::string>(v, "run", "git_description") != git_description()) {
      c.reason = "written by another capsph build";
      return c;
    }
    if (interrupted) {
      c.resumable = std::filesystem::exists(run_dir / "checkpoint.h5", ec);
      c.reason = c.resumable ? "interrupted, with its checkpoint" : "interrupted, no checkpoint";
      return c;
    }
    c.wall_time = toml::find<double>(v, "summary", "wall_time");
  } catch (const std::exception& e) {
    c.reason = std::string("unreadable run.toml: ") + e.what();
    return c;
  }
  c.reusable = true;
  return c;
}

}  // namespace capsph
