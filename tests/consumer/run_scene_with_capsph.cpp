// Runs a scene through the installed capsph library, as another project would use it:
//   run_scene_with_capsph SCENE OUTPUT_DIR [key=value ...]
// reads the scene with the overrides and calibrates it (docs/architecture.md), runs it to its
// end on the default backend with the library's run driver (snapshots, series, run record,
// checkpoint in OUTPUT_DIR) and exits 0 only if the run completed.
#include "calibration/scene_calibration.hpp"
#include "core/backend.hpp"
#include "core/kokkos_compat.hpp"
#include "solver/run_driver.hpp"

#include <exception>
#include <iostream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: run_scene_with_capsph SCENE OUTPUT_DIR [key=value ...]\n";
    return 2;
  }
  capsph::compat::initialize_kokkos(1);
  int rc = 1;
  try {
    const std::vector<std::string> overrides(argv + 3, argv + argc);
    const capsph::Scene scene = capsph::read_calibrated_scene(argv[1], overrides);
    capsph::RunOptions options;
    options.output_dir = argv[2];
    options.backend = capsph::available_backends().front();
    options.progress = false;
    const capsph::RunResult result = capsph::run_scene(scene, options, std::cerr);
    capsph::print_summary(result.summary, options.output_dir, std::cout);
    rc = result.end == capsph::RunEnd::completed ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "run_scene_with_capsph: " << e.what() << "\n";
  }
  Kokkos::finalize();
  return rc;
}
