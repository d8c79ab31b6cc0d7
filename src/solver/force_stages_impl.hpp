#pragma once
// make_force_stages_in (force_stages.hpp), included by the two files that instantiate it.
#include "core/execution_spaces.hpp"
#include "solver/force_stages.hpp"
#include "solver/stages/density_stage.hpp"
#include "solver/stages/eos_stage.hpp"
#include "solver/stages/momentum_stage.hpp"
#include "solver/stages/wall_pressure_stage.hpp"

namespace capsph {

namespace detail {

// The momentum stage with the fluid's viscosity policy and the wall's: artificial viscosity as
// the fluid has it, the Morris wall extrapolation for no-slip walls with laminar viscosity.
template <class ExecSpace, class S, class Kernel>
std::unique_ptr<ForceStage<ExecSpace>> make_momentum_stage(const ForceParameters& prm,
                                                           const Kernel& kernel) {
  const bool artificial = prm.alpha > 0 || prm.beta > 0;
  const bool no_slip = prm.solid_viscous_coupling > 0;
  const ArtificialViscosity av{prm.alpha, prm.beta, prm.h};
  const LaminarViscosity lv{prm.h};
  using Morris = MorrisWallViscosity<typename ExecSpace::memory_space>;
  const Morris morris{prm.h, {}, {}, {}};  // the wall data bound at each evaluation
  auto make = [&](auto fluid, auto wall) -> std::unique_ptr<ForceStage<ExecSpace>> {
    return std::make_unique<MomentumStage<ExecSpace, Kernel, decltype(fluid), decltype(wall), S>>(
        kernel, fluid, wall, prm.gravity_x, prm.gravity_y, prm.solids_in_sums);
  };
  if (artificial && prm.laminar) {
    if (no_slip)
      return make(ArtificialAnd<LaminarViscosity>{av, lv}, ArtificialAnd<Morris>{av, morris});
    return make(ArtificialAnd<LaminarViscosity>{av, lv}, av);
  }
  if (artificial) return make(av, av);
  if (prm.laminar) {
    if (no_slip) return make(lv, morris);
    return make(lv, NoViscosity{});
  }
  return make(NoViscosity{}, NoViscosity{});
}

}  // namespace detail

template <class ExecSpace, class S>
ForceStages<ExecSpace> make_force_stages_in(const ForceParameters& prm) {
  ForceStages<ExecSpace> stages;
  with_smoothing_kernel(prm.kernel, prm.h, [&](auto kernel) {
    using Kernel = decltype(kernel);
    DensityStageOptions density;
    density.solids_contribute = prm.solids_in_sums && !prm.fluid_only_density;
    density.solid_density = prm.solids_in_sums && !prm.extrapolated_walls;
    stages.push_back(std::make_unique<DensityStage<ExecSpace, Kernel, S>>(kernel, density));
    stages.push_back(std::make_unique<EosStage<ExecSpace>>(prm.clamp_negative_pressure));
    if (prm.extrapolated_walls)
      stages.push_back(std::make_unique<WallPressureStage<ExecSpace, Kernel>>(
          kernel, prm.gravity_x, prm.gravity_y, prm.clamp_negative_pressure));
    stages.push_back(detail::make_momentum_stage<ExecSpace, S>(prm, kernel));
  });
  return stages;
}

// The instantiations for pair arithmetic S (double or float) on every backend of the build
// (core/execution_spaces.hpp).
#define CAPSPH_INSTANTIATE_FORCE_STAGES_ON(Space, S) \
  template ForceStages<Space> make_force_stages_in<Space, S>(const ForceParameters&);
#define CAPSPH_INSTANTIATE_FORCE_STAGES_double(Space) \
  CAPSPH_INSTANTIATE_FORCE_STAGES_ON(Space, double)
#define CAPSPH_INSTANTIATE_FORCE_STAGES_float(Space) \
  CAPSPH_INSTANTIATE_FORCE_STAGES_ON(Space, float)
#define CAPSPH_INSTANTIATE_FORCE_STAGES(S) \
  CAPSPH_FOR_EACH_EXECUTION_SPACE(CAPSPH_INSTANTIATE_FORCE_STAGES_##S)

}  // namespace capsph
