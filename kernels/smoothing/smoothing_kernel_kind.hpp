#pragma once
// The smoothing kernels a scene can choose, by name (smoothing_kernel.hpp maps a choice onto the
// kernel types). Apart from them, so that the scene's description (scene/scene.hpp) compiles
// without Kokkos.

namespace capsph {

enum class SmoothingKernelKind { gaussian, cubic_spline, wendland_c2 };

}  // namespace capsph
