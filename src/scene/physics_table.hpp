#pragma once
// The [physics] table (docs/scene_reference.md), opened the same way by every reader that needs
// it (the physics switches, the pressure clamp, the wall model's check of density_summation,
// the viscosity check), so that each accepts the same keys and a message raised by any of them
// names a key the scene may really give.
#include "scene/scene_toml.hpp"

namespace capsph::detail {

inline Table physics_table(const Table& top) {
  return top.table("physics", "[physics]",
                   {"gravity", "artificial_viscosity", "laminar_viscosity", "density_summation",
                    "clamp_negative_pressure"});
}

}  // namespace capsph::detail
