#pragma once
// An axis-aligned rectangle (m): a scene's domain, a shape's bounds. Plain data with no Kokkos,
// so that the scene's description (scene/scene.hpp) compiles without it.
#include "core/types.hpp"

namespace capsph {

struct Box {
  Real xmin = 0, ymin = 0, xmax = 0, ymax = 0;
};

}  // namespace capsph
