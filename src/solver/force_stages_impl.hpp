#pragma once
// make_fluid_stages_in (force_stages.hpp), included by the two files that instantiate it.
#include "core/execution_spaces.hpp"
#include "solver/force_stages.hpp"
#include "solver/stages/density_stage.hpp"
#include "solver/stages/eos_stage.hpp"
#include "solver/stages/momentum_stage.hpp"
#include "solver/stages/wall_pressure_stage.hpp"

namespace capsph {

template <class ExecSpace, class S>
ForceStages<ExecSpace> make_fluid_stages_in(const Scene& scene) {
  ForceStages<ExecSpace> stages;
  with_smoothing_kernel(scene.kernel, scene.smoothing_length(), [&](auto kernel) {
    using Kernel = decltype(kernel);
    stages.push_back(
        std::make_unique<DensityStage<ExecSpace, Kernel, S>>(kernel, density_stage_options(scene)));
    stages.push_back(std::make_unique<EosStage<ExecSpace>>(scene.clamp_negative_pressure));
    if (scene.boundary.model == WallModel::extrapolated)
      stages.push_back(std::make_unique<WallPressureStage<ExecSpace, Kernel>>(
          kernel, scene.gravity[0], scene.gravity[1], scene.clamp_negative_pressure));
    stages.push_back(make_momentum_stage<ExecSpace, S>(scene, kernel));
  });
  return stages;
}

// The instantiations for pair arithmetic S (double or float) on every backend of the build
// (core/execution_spaces.hpp).
#define CAPSPH_INSTANTIATE_FLUID_STAGES_ON(Space, S) \
  template ForceStages<Space> make_fluid_stages_in<Space, S>(const Scene&);
#define CAPSPH_INSTANTIATE_FLUID_STAGES_double(Space) \
  CAPSPH_INSTANTIATE_FLUID_STAGES_ON(Space, double)
#define CAPSPH_INSTANTIATE_FLUID_STAGES_float(Space) \
  CAPSPH_INSTANTIATE_FLUID_STAGES_ON(Space, float)
#define CAPSPH_INSTANTIATE_FLUID_STAGES(S) \
  CAPSPH_FOR_EACH_EXECUTION_SPACE(CAPSPH_INSTANTIATE_FLUID_STAGES_##S)

}  // namespace capsph
