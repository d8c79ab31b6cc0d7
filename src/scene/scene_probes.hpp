#pragma once
// Interpretation of the probes of a scene, [[contact_angle]] and [[velocity_profile]]
// (docs/scene_reference.md).
#include "scene/scene_toml.hpp"

namespace capsph::detail {

// Fills scene.contact_angle_probes; needs the discretisation (for the default fit window).
void read_contact_angle_probes(const Table& top, Scene& scene);

// Fills scene.velocity_profile_probes (names unique among all probes' series columns).
void read_velocity_profile_probes(const Table& top, Scene& scene);

}  // namespace capsph::detail
