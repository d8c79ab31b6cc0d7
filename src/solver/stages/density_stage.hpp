#pragma once
// Summation density (kernels/density/density_pairs.hpp) by wall model (docs/walls.md):
// every particle starts from its self term, fluid particles then sum their fluid partners and,
// when solids contribute (the dynamic and extrapolated models), their solid ones. Solids of the
// dynamic model sum fluid and solid partners too (their EOS pressure pushes back); the
// extrapolated model's get their density from the wall-pressure stage instead, and the repulsive
// model's none.
#include "density/density_pairs.hpp"
#include "forces/force_stage.hpp"
#include "scene/scene.hpp"

namespace capsph {

struct DensityStageOptions {
  bool solids_contribute = true;  // to the fluid's sums (and their own, with solid_density)
  bool solid_density = false;     // solids sum their own density (the dynamic model)
};

// The options of the scene's wall model and density summation; the reader has made
// density_summation agree with the model (scene/scene_boundary.cpp), so the record says what runs.
inline DensityStageOptions density_stage_options(const Scene& scene) {
  const bool solids_in_sums = scene.boundary.solids_in_sums();
  DensityStageOptions o;
  o.solids_contribute = solids_in_sums && !scene.density_from_fluid_only;
  o.solid_density = solids_in_sums && scene.boundary.model != WallModel::extrapolated;
  return o;
}

template <class ExecSpace, class Kernel, class S>
class DensityStage final : public ForceStage<ExecSpace> {
 public:
  DensityStage(const Kernel& kernel, const DensityStageOptions& o) : kernel_(kernel), o_(o) {}

  void run(const StageContext<ExecSpace>& ctx) const override {
    using Space = typename ExecSpace::memory_space;
    auto& s = ctx.state;
    // Solids without a self term when they sum fluid partners only (fluid-only summation).
    const int self_end = o_.solid_density && !o_.solids_contribute ? ctx.n_fluid : ctx.size();
    Kokkos::parallel_for("capsph::density_self", Kokkos::RangePolicy<ExecSpace>(0, self_end),
                         SelfDensity<Space>{s.mass, s.rho, Real(kernel_.value_sq(S(0)))});
    if (self_end < ctx.size())
      Kokkos::parallel_for("capsph::density_self",
                           Kokkos::RangePolicy<ExecSpace>(self_end, ctx.size()),
                           SelfDensity<Space>{s.mass, s.rho, 0});
    const DensityPairs<Kernel, Space, S> pairs{kernel_, s.x, s.y, s.mass, s.rho};
    fluid_pairs<ExecSpace>("capsph::density", pairs, ctx);
    if (o_.solids_contribute) fluid_solid_pairs<ExecSpace>("capsph::density_walls", pairs, ctx);
    if (o_.solid_density) {
      solid_pairs<ExecSpace>("capsph::density_of_walls", pairs, ctx);
      if (o_.solids_contribute)
        solid_pairs<ExecSpace>("capsph::density_of_walls", pairs, ctx, true);
    }
  }

 private:
  Kernel kernel_;
  DensityStageOptions o_;
};

}  // namespace capsph
