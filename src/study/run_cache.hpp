#pragma once
// Reuse of finished runs: a run directory whose run.toml records a completed run of the same
// scene text and the same resolved parameters (which include the --set overrides and the scene
// path, scene/scene_description.hpp), written by this very build (code version and git
// description), holds the result the study would compute again, so the run is skipped; one
// that such a run left when a signal stopped it, with its checkpoint, is continued. A build
// from a modified tree records "<commit>-dirty" whatever the modification: after changing the
// solver without committing, rerun with --force.
#include <filesystem>
#include <string>

namespace capsph {

struct CachedRun {
  bool reusable = false;
  // Not reusable, but interrupted by a signal with its checkpoint left (run_driver.cpp): a run of
  // the same scene, parameters and build that `capsph run --restart` continues bit for bit.
  bool resumable = false;
  std::string reason;    // why not (for the log): "no run.toml", "status ...", "other overrides"
  double wall_time = 0;  // s, from the record's summary
};

// `scene_text` and `parameters` as the child would record them (Scene::text, describe_scene).
CachedRun find_cached_run(const std::filesystem::path& run_dir, const std::string& scene_text,
                          const std::string& parameters);

}  // namespace capsph
