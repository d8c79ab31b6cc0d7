#pragma once
// The one place where the benchmarks build kernel functors themselves, for the passes the solver's
// entry points do not expose alone: the fluid-force loop (select_force_evaluation runs it only
// after density and EOS) and the leapfrog kick and drift (Simulation::step runs them inside a
// step). When a functor's members change, this file is the one to adapt; everything else goes
// through Simulation, select_force_evaluation / select_capillary_evaluation and CellList.
#include "lattice_setup.hpp"
#include "eos/material_params.hpp"
#include "forces/fluid_forces.hpp"
#include "forces/symmetric_fluid_forces.hpp"
#include "integration/leapfrog.hpp"
#include "motion/prescribed_motion.hpp"
#include "solver/simulation.hpp"

#include <type_traits>

namespace capsph::bench {

// The viscosity policy the solver's select_viscosity picks for these parameters (alpha > 0 or
// not, laminar or not).
template <class Viscosity>
Viscosity make_viscosity(const ForceParameters& prm, const ParticleState<Space>& s) {
  if constexpr (std::is_same_v<Viscosity, ArtificialViscosity>)
    return {prm.alpha, prm.beta, prm.h};
  else if constexpr (std::is_same_v<Viscosity, LaminarViscosity<Space>>)
    return {prm.h, s.surface_nx, s.surface_ny, s.surface_depth};
  else if constexpr (std::is_same_v<Viscosity, ArtificialAndLaminarViscosity<Space>>)
    return {{prm.alpha, prm.beta, prm.h}, {prm.h, s.surface_nx, s.surface_ny, s.surface_depth}};
  else
    return {};
}

// One fluid-force pass by the gather loop (pressure gradient, the viscosity policy, gravity) over
// the current rho, p, with pair sums in S (float: mixed and float precision).
template <class Viscosity, class S = Real>
void fluid_forces_pass(const ForceParameters& prm, const CellListView<Space>& cells,
                       const PartnerData<Space>& partners, ParticleState<Space>& s) {
  const GaussianKernel kernel(prm.h);
  Kokkos::parallel_for("capsph::fluid_forces", Kokkos::RangePolicy<Exec>(0, s.size()),
                       FluidForces<GaussianKernel, Viscosity, Space, S>{
                           kernel, make_viscosity<Viscosity>(prm, s), cells, partners, s.x,
                           s.y, s.vx, s.vy, s.rho, s.p, s.mass, s.ax, s.ay, prm.gravity_x,
                           prm.gravity_y, prm.solids_in_sums});
}

// The same pass by the symmetric row sweep the solver runs on CPU threads (each pair once).
template <class Viscosity, class S = Real>
void fluid_forces_symmetric_pass(const ForceParameters& prm, const CellListView<Space>& cells,
                                 const PartnerData<Space>& partners, ParticleState<Space>& s) {
  const GaussianKernel kernel(prm.h);
  compute_symmetric_fluid_forces<Exec>(
      SymmetricFluidForces<GaussianKernel, Viscosity, Space, S>{{
          kernel, make_viscosity<Viscosity>(prm, s), cells, partners, s.x, s.y, s.vx, s.vy,
          s.rho, s.p, s.mass, s.ax, s.ay, prm.gravity_x, prm.gravity_y,
          prm.solids_in_sums}},
      s.size());
}

// The leapfrog over the state's current views, undamped, for a step [t, t + dt].
inline Leapfrog<Space> leapfrog(ParticleState<Space>& s, const MotionTable<Space>& motions,
                                const Real dt, const Real t) {
  return {s.x, s.y, s.vx, s.vy, s.ax, s.ay, s.kind, s.group, motions, dt, t, 1};
}

inline void kick_pass(const Leapfrog<Space>& lf, const std::size_t n) {
  Kokkos::parallel_for("capsph::kick", Kokkos::RangePolicy<Exec, Leapfrog<Space>::Kick>(0, n),
                       lf);
}

inline void drift_pass(const Leapfrog<Space>& lf, const std::size_t n) {
  Kokkos::parallel_for("capsph::drift", Kokkos::RangePolicy<Exec, Leapfrog<Space>::Drift>(0, n),
                       lf);
}

}  // namespace capsph::bench
