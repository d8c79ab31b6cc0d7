#pragma once
// Interpretation of [boundary]: how solid particles take part in the SPH sums (the wall model and
// its viscous coupling, docs/walls.md), checked against [physics].density_summation and
// [repulsive_wall] so that what the scene asks for is what runs.
#include "scene/scene_toml.hpp"

namespace capsph::detail {

// Fills scene.boundary and the effective scene.density_from_fluid_only; needs read_physics and
// read_capillary to have run.
void read_boundary(const Table& top, Scene& scene);

const char* wall_model_name(WallModel model);
const char* wall_viscous_name(WallViscous viscous);

}  // namespace capsph::detail
