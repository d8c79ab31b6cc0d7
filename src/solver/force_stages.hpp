#pragma once
// The stages of a scene's force evaluation (force_stage.hpp), in order: the fluid stages
// (density, EOS, wall pressure, momentum), then the self-owned terms' (scene/physics_term.hpp) in
// the registry's order. Each fluid stage takes its parameters from the scene itself
// (solver/stages/); make_fluid_stages() is the one place where the scene's smoothing kernel and
// pair arithmetic pick their compiled forms, and force_stages_double.cpp and
// force_stages_float.cpp instantiate the two arithmetics, so they compile in parallel.
#include "forces/force_stage.hpp"
#include "scene/physics_term.hpp"
#include "scene/scene.hpp"
#include "smoothing/smoothing_kernel.hpp"

#include <cmath>
#include <memory>
#include <vector>

namespace capsph {

// The terms append to the same list (scene/physics_term.hpp).
template <class ExecSpace>
using ForceStages = TermStages<ExecSpace>;

// The fluid stages with pair sums in arithmetic S.
template <class ExecSpace, class S>
ForceStages<ExecSpace> make_fluid_stages_in(const Scene& scene);

// The fluid stages with the scene's precision (core/precision.hpp).
template <class ExecSpace>
ForceStages<ExecSpace> make_fluid_stages(const Scene& scene) {
  return pair_sums_in_float(scene.precision) ? make_fluid_stages_in<ExecSpace, float>(scene)
                                             : make_fluid_stages_in<ExecSpace, double>(scene);
}

// Every stage of the scene: the fluid's, then its terms'.
template <class ExecSpace>
ForceStages<ExecSpace> make_force_stages(const Scene& scene) {
  ForceStages<ExecSpace> stages = make_fluid_stages<ExecSpace>(scene);
  for (const auto& term : scene.terms) term->append_stages(stages, scene);
  return stages;
}

// The largest of the terms' cut-offs (0 without terms).
inline Real terms_cutoff(const Scene& scene) {
  Real c = 0;
  for (const auto& term : scene.terms) c = std::fmax(c, term->cutoff(scene));
  return c;
}

// The largest interaction distance of any stage: the smoothing kernel's support or a term's
// cut-off (the neighbour grid holds it, plus the skin).
inline Real interaction_cutoff(const Scene& scene) {
  return std::fmax(smoothing_support_factor(scene.kernel) * scene.smoothing_length(),
                   terms_cutoff(scene));
}

}  // namespace capsph
