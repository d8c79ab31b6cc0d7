#pragma once
// Interpretation of the pair force table of a scene, [pair_force] (docs/scene_reference.md; the
// wall force and the interfacial force are self-owned terms: scene/repulsive_wall_term.cpp,
// scene/interfacial_term.cpp).
#include "scene/scene_toml.hpp"

namespace capsph::detail {

// Fills scene.pair_force; needs scene.materials.
void read_capillary(const Table& top, Scene& scene);

}  // namespace capsph::detail
