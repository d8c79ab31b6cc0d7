#pragma once
// `capsph run SCENE --start-from CHECKPOINT`: a run that begins from another run's particle
// state and clock instead of the scene's initial lattice. The capillary-tube study relaxes the
// tube once and branches every substrate speed off that rest state, with the scene changed only
// in what acts after it (the motion, the interfacial viscosity).
#include "scene/scene.hpp"
#include "solver/checkpoint.hpp"

#include <filesystem>

namespace capsph {

// The other run's state in its stored order with its last accelerations, and its clock (time,
// steps, next dt, where the particles were binned; its warnings are not carried over):
// Simulation's restart constructor takes both, so a branch under an unchanged scene is the
// uninterrupted run bit for bit.
struct StartingPoint {
  ParticleState<Kokkos::HostSpace> state;
  RestartPoint clock;
};

// Reads `path` (a checkpoint file, or a run directory holding checkpoint.h5) and checks that
// its particles are the ones `scene` builds: the same ids, each with the same kind, material,
// motion group and mass. Throws CheckpointError naming the file and the first difference.
StartingPoint read_starting_point(const std::filesystem::path& path, const Scene& scene);

}  // namespace capsph
