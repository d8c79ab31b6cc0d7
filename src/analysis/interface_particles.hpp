#pragma once
// Interface (free-surface) particles: fluid particles whose kernel-weighted number density of
// fluid neighbours is below a fraction of the bulk value (docs/method.md section 7). The bulk value
// is that of a full square lattice of the scene's spacing, so the flag does not depend on the
// state's current compression.
#include "neighbours/cell_list.hpp"
#include "smoothing/smoothing_kernel.hpp"

#include <vector>

namespace capsph {

// Returns, for every particle of the host state, 1 if it is an interface fluid particle.
// `fraction` in (0, 1): 0.75-0.97 typical. Builds its own cell list over the state.
std::vector<char> find_interface_particles(const ParticleState<Kokkos::HostSpace>& state,
                                           const CellGrid& grid, SmoothingKernelKind kernel, Real h,
                                           Real spacing, Real fraction);

}  // namespace capsph
