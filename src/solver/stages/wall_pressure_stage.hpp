#pragma once
// The extrapolated wall model's solid pressure and density (kernels/walls/
// extrapolated_wall_pressure.hpp), gathered by every solid particle over its fluid neighbours.
#include "forces/force_stage.hpp"
#include "walls/extrapolated_wall_pressure.hpp"

namespace capsph {

template <class ExecSpace, class Kernel>
class WallPressureStage final : public ForceStage<ExecSpace> {
 public:
  WallPressureStage(const Kernel& kernel, Real gx, Real gy, bool clamp_negative)
      : kernel_(kernel), gx_(gx), gy_(gy), clamp_(clamp_negative) {}
  void run(const StageContext<ExecSpace>& ctx) const override {
    auto& s = ctx.state;
    solid_pairs<ExecSpace>("capsph::wall_pressure",
                           ExtrapolatedWallPressure<Kernel, typename ExecSpace::memory_space>{
                               kernel_, ctx.materials, ctx.motions, s.material, s.group, s.x, s.y,
                               s.rho, s.p, gx_, gy_, ctx.time, clamp_},
                           ctx);
  }

 private:
  Kernel kernel_;
  Real gx_, gy_;
  bool clamp_;
};

}  // namespace capsph
