#pragma once
// Fluid blocks laid around solids (docs/scene_reference.md, [[block]] around_solids): a liquid
// block given over plates or grains loses its lattice sites closer than L0 to a solid site of
// another block or wall (minimum image in periodic directions), so it starts one spacing from
// their particles, as it does next to a lattice wall, instead of overlapping them.
#include "scene/particle_builder.hpp"

#include <vector>

namespace capsph {

// Removes those sites from `sites` (the laid-out blocks and walls of `scene`).
void leave_out_sites_at_solids(const Scene& scene, std::vector<LatticeSite>& sites);

}  // namespace capsph
