#pragma once
// Whether a scene's precision can represent what the scene asks for (core/precision.hpp).
#include "scene/scene.hpp"

namespace capsph::detail {

// In float precision the state is rounded to float at every step, so a prescribed motion whose
// displacement per step is not many float spacings of the coordinates moves at the wrong speed,
// or not at all (0.0002 mm/s at dt = 4.15e-7 s is 8e-14 m a step; a float spacing near 2 mm is
// 2.3e-10 m). Throws a SceneError at the motion when the rounding of one step can exceed
// float_motion_tolerance of the step. The step used is an upper bound of every step the run
// takes: the fixed time.dt, or the acoustic limit 0.25 h/c x time.safety (the adaptive step never
// exceeds it), so a refused scene is refused whatever its later steps.
void check_precision_resolves_motions(const Scene& scene);

// Largest rounding of a step's displacement, as a fraction of it, that float precision accepts:
// 1e-3 keeps the substrate's speed, and the capillary number with it, within 0.1 %.
constexpr Real float_motion_tolerance = 1e-3;

}  // namespace capsph::detail
