// Force evaluations with pair sums in float, on every enabled backend (force_selection.hpp).
#include "solver/force_evaluation.hpp"

namespace capsph {
CAPSPH_INSTANTIATE_FORCE_SELECTIONS(float)
}  // namespace capsph
