#pragma once
// The one place where the benchmarks build solver pieces themselves: the context a force stage
// runs in (the stages themselves come from make_force_stages, solver/force_stages.hpp) and the
// leapfrog kick and drift (Simulation::step runs them inside a step). When a functor's members
// change, this file is the one to adapt; everything else goes through Simulation, the stages
// and CellList.
#include "lattice_setup.hpp"
#include "eos/material_params.hpp"
#include "integration/leapfrog.hpp"
#include "motion/prescribed_motion.hpp"
#include "forces/force_stage.hpp"
#include "solver/simulation.hpp"

namespace capsph::bench {

// The context a force stage runs in (kernels/forces/force_stage.hpp) over the lattice, its
// materials and partner data.
inline StageContext<Exec> stage_context(Lattice& lat, const MaterialTable<Space>& materials,
                                        const PartnerData<Space>& partners) {
  return {lat.state,
          lat.cells.view(Segment::fluid),
          lat.cells.view(Segment::solid),
          lat.n_fluid,
          materials,
          partners,
          {},
          0,
          lat.contacts.fluid(),
          lat.contacts.solid()};
}

// The leapfrog over the state's current views, undamped, for a step [t, t + dt].
inline Leapfrog<Space> leapfrog(ParticleState<Space>& s, const MotionTable<Space>& motions,
                                const Real dt, const Real t) {
  return {s.x, s.y, s.vx, s.vy, s.ax, s.ay, s.kind, s.group, motions, dt, t, 1};
}

inline void kick_pass(const Leapfrog<Space>& lf, const std::size_t n) {
  Kokkos::parallel_for("capsph::kick", Kokkos::RangePolicy<Exec, Leapfrog<Space>::Kick>(0, n), lf);
}

inline void drift_pass(const Leapfrog<Space>& lf, const std::size_t n) {
  Kokkos::parallel_for("capsph::drift", Kokkos::RangePolicy<Exec, Leapfrog<Space>::Drift>(0, n),
                       lf);
}

}  // namespace capsph::bench
