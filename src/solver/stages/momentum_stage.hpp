#pragma once
// The momentum sums (kernels/forces/momentum_pairs.hpp): gravity, then the fluid-fluid pairs
// with the fluid's viscosity policy, then, unless the wall model takes solids out of the sums,
// each fluid particle's solid partners with the wall's policy (artificial viscosity as the fluid
// has it; the Morris wall extrapolation for no-slip walls, no laminar term for free-slip ones).
#include "forces/momentum_pairs.hpp"
#include "forces/force_stage.hpp"

namespace capsph {

template <class ExecSpace, class Kernel, class Viscosity, class WallViscosity, class S>
class MomentumStage final : public ForceStage<ExecSpace> {
 public:
  MomentumStage(const Kernel& kernel, const Viscosity& v, const WallViscosity& wv, Real gx, Real gy,
                bool solids_in_sums)
      : kernel_(kernel),
        viscosity_(v),
        wall_viscosity_(wv),
        gx_(gx),
        gy_(gy),
        solids_(solids_in_sums) {}

  void run(const StageContext<ExecSpace>& ctx) const override {
    using Space = typename ExecSpace::memory_space;
    auto& s = ctx.state;
    if (static_cast<int>(p_over_rho2_.extent(0)) != ctx.size())
      p_over_rho2_ = Kokkos::View<Real*, Space>(
          Kokkos::view_alloc(Kokkos::WithoutInitializing, "capsph::p_over_rho2"), ctx.size());
    const Kokkos::RangePolicy<ExecSpace> all(0, ctx.size());
    Kokkos::parallel_for("capsph::pressure_term", all,
                         PressureTerm<Space>{s.p, s.rho, p_over_rho2_});
    Kokkos::parallel_for("capsph::body_force", all, BodyForce<Space>{s.ax, s.ay, s.kind, gx_, gy_});
    fluid_pairs<ExecSpace>("capsph::fluid_forces",
                           MomentumPairs<Kernel, Viscosity, Space, S>{
                               kernel_, viscosity_, ctx.partners, s.x, s.y, s.vx, s.vy, s.rho,
                               p_over_rho2_, s.mass, s.ax, s.ay},
                           ctx);
    if (solids_)
      fluid_solid_pairs<ExecSpace>(
          "capsph::wall_forces",
          MomentumPairs<Kernel, WallViscosity, Space, S>{kernel_, bind_to_state(wall_viscosity_, s),
                                                         ctx.partners, s.x, s.y, s.vx, s.vy, s.rho,
                                                         p_over_rho2_, s.mass, s.ax, s.ay},
          ctx);
  }

 private:
  Kernel kernel_;
  Viscosity viscosity_;
  WallViscosity wall_viscosity_;
  Real gx_, gy_;
  bool solids_;
  mutable Kokkos::View<Real*, typename ExecSpace::memory_space> p_over_rho2_;  // scratch
};

}  // namespace capsph
