#include "solver/start_from.hpp"

#include "scene/particle_builder.hpp"

#include <string>
#include <vector>

namespace capsph {

StartingPoint read_starting_point(const std::filesystem::path& path, const Scene& scene) {
  const std::filesystem::path file =
      std::filesystem::is_directory(path) ? checkpoint_path(path) : path;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw CheckpointError("cannot start from '" + path.string() + "': no checkpoint file '" +
                          file.string() +
                          "' (--start-from names a checkpoint.h5 or the output "
                          "directory of a run that wrote one)");
  Checkpoint from = read_checkpoint(file);
  const auto built = build_particles(scene);
  const std::string where = "cannot start from '" + file.string() + "': ";
  if (from.state.size() != built.size())
    throw CheckpointError(where + "it holds " + std::to_string(from.state.size()) +
                          " particles, scene '" + scene.file + "' builds " +
                          std::to_string(built.size()));
  // Built particles are numbered 0..n-1 in creation order; the checkpoint is in cell order.
  std::vector<char> seen(built.size(), 0);
  for (std::size_t i = 0; i < from.state.size(); ++i) {
    const int id = from.state.id(i);
    if (id < 0 || static_cast<std::size_t>(id) >= built.size() || seen[id])
      throw CheckpointError(where + "particle ids are not those the scene builds (id " +
                            std::to_string(id) + ")");
    seen[id] = 1;
    const char* differs = from.state.kind(i) != built.kind(id)           ? "kind"
                          : from.state.material(i) != built.material(id) ? "material"
                          : from.state.group(i) != built.group(id)       ? "motion group"
                          : from.state.mass(i) != built.mass(id)         ? "mass"
                                                                         : nullptr;
    if (differs)
      throw CheckpointError(where + "particle " + std::to_string(id) + " has another " + differs +
                            " than scene '" + scene.file + "' gives it");
  }
  RestartPoint clock;
  clock.time = from.solver.time;
  clock.steps = from.solver.steps;
  clock.dt = from.solver.dt;
  // The positions of the other run's last neighbour build: the branch keeps its list and
  // rebuilds when the other run would have (a list holds for any cut-off up to its reach).
  clock.binned_x = from.solver.binned_x;
  clock.binned_y = from.solver.binned_y;
  return {from.state, clock};
}

}  // namespace capsph
