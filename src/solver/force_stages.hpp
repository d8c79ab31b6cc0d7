#pragma once
// The stages of a scene's force evaluation (force_stage.hpp), in order: density, EOS, wall
// pressure, momentum, then the capillary terms. make_force_stages() is the one place where the
// scene's run-time choices (smoothing kernel, viscosity, wall model, pair-force shape, pair
// arithmetic) pick compiled stages; force_stages_double.cpp and force_stages_float.cpp
// instantiate the two arithmetics, so they compile in parallel.
#include "forces/force_stage.hpp"
#include "solver/simulation.hpp"

#include <memory>
#include <vector>

namespace capsph {

template <class ExecSpace>
using ForceStages = std::vector<std::unique_ptr<ForceStage<ExecSpace>>>;

// With pair sums in arithmetic S.
template <class ExecSpace, class S>
ForceStages<ExecSpace> make_force_stages_in(const ForceParameters& prm);

// With the scene's precision (core/precision.hpp).
template <class ExecSpace>
ForceStages<ExecSpace> make_force_stages(const ForceParameters& prm) {
  return pair_sums_in_float(prm.precision) ? make_force_stages_in<ExecSpace, float>(prm)
                                           : make_force_stages_in<ExecSpace, double>(prm);
}

}  // namespace capsph
