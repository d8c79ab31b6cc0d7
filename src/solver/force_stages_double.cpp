// The fluid stages with pair sums in double, on every enabled backend (force_stages.hpp).
#include "solver/force_stages_impl.hpp"

namespace capsph {
CAPSPH_INSTANTIATE_FLUID_STAGES(double)
}  // namespace capsph
