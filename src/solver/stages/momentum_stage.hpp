#pragma once
// The momentum sums (kernels/forces/momentum_pairs.hpp): gravity, then the fluid-fluid pairs
// with the fluid's viscosity policy, then, unless the wall model takes solids out of the sums,
// each fluid particle's solid partners with the wall's policy (artificial viscosity as the fluid
// has it; the Morris wall extrapolation for no-slip walls, no laminar term for free-slip ones).
#include "forces/force_stage.hpp"
#include "forces/momentum_pairs.hpp"
#include "scene/scene.hpp"

#include <memory>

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
    using FluidPairs = MomentumPairs<Kernel, Viscosity, Space, S>;
    const FluidPairs fluid{{s.ax, s.ay}, kernel_, viscosity_, ctx.partners, s.x,   s.y,
                           s.vx,         s.vy,    s.rho,      p_over_rho2_, s.mass};
    fluid_pairs<ExecSpace>("capsph::fluid_forces", fluid, ctx);
    if (!solids_) return;
    using WallPairs = MomentumPairs<Kernel, WallViscosity, Space, S>;
    const WallPairs wall{{s.ax, s.ay}, kernel_, bind_to_state(wall_viscosity_, s),
                         ctx.partners, s.x,     s.y,
                         s.vx,         s.vy,    s.rho,
                         p_over_rho2_, s.mass};
    fluid_solid_pairs<ExecSpace>("capsph::wall_forces", wall, ctx);
  }

 private:
  Kernel kernel_;
  Viscosity viscosity_;
  WallViscosity wall_viscosity_;
  Real gx_, gy_;
  bool solids_;
  mutable Kokkos::View<Real*, typename ExecSpace::memory_space> p_over_rho2_;  // scratch
};

// The scene's momentum stage: its fluid and wall viscosity policies (artificial viscosity as
// [physics] gives it, the Morris wall extrapolation for no-slip walls with laminar viscosity),
// its gravity, and whether its wall model keeps solids in the sums (docs/walls.md).
template <class ExecSpace, class S, class Kernel>
std::unique_ptr<ForceStage<ExecSpace>> make_momentum_stage(const Scene& scene,
                                                           const Kernel& kernel) {
  const Real h = scene.smoothing_length();
  const bool artificial = scene.artificial_alpha > 0 || scene.artificial_beta > 0;
  const bool laminar = scene.laminar_viscosity;
  const bool no_slip = scene.boundary.viscous == WallViscous::no_slip;
  const ArtificialViscosity av{scene.artificial_alpha, scene.artificial_beta, h};
  const LaminarViscosity lv{h};
  using Morris = MorrisWallViscosity<typename ExecSpace::memory_space>;
  const Morris morris{h, {}, {}, {}};  // the wall data bound at each evaluation
  auto make = [&](auto fluid, auto wall) -> std::unique_ptr<ForceStage<ExecSpace>> {
    return std::make_unique<MomentumStage<ExecSpace, Kernel, decltype(fluid), decltype(wall), S>>(
        kernel, fluid, wall, scene.gravity[0], scene.gravity[1], scene.boundary.solids_in_sums());
  };
  if (artificial && laminar) {
    if (no_slip)
      return make(ArtificialAnd<LaminarViscosity>{av, lv}, ArtificialAnd<Morris>{av, morris});
    return make(ArtificialAnd<LaminarViscosity>{av, lv}, av);
  }
  if (artificial) return make(av, av);
  if (laminar) {
    if (no_slip) return make(lv, morris);
    return make(lv, NoViscosity{});
  }
  return make(NoViscosity{}, NoViscosity{});
}

}  // namespace capsph
