#pragma once
// The Tait equation of state (kernels/eos/tait.hpp) for every particle: the fluid's pressure, and
// the dynamic model's solids' (the extrapolated model overwrites its solids' next).
#include "eos/tait.hpp"
#include "forces/force_stage.hpp"

namespace capsph {

template <class ExecSpace>
class EosStage final : public ForceStage<ExecSpace> {
 public:
  explicit EosStage(bool clamp_negative) : clamp_negative_(clamp_negative) {}
  void run(const StageContext<ExecSpace>& ctx) const override {
    auto& s = ctx.state;
    Kokkos::parallel_for("capsph::eos", Kokkos::RangePolicy<ExecSpace>(0, ctx.size()),
                         TaitPressure<typename ExecSpace::memory_space>{
                             ctx.materials, s.rho, s.material, s.p, clamp_negative_});
  }

 private:
  bool clamp_negative_;
};

}  // namespace capsph
