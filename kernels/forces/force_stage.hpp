#pragma once
// A force evaluation is an ordered list of stages (docs/solver.md): summation density, the
// equation of state, the wall pressure, the momentum sums, the capillary terms. Each stage
// launches its kernels on its backend; the list is built once per run from the scene
// (force_stages.hpp), so a scene pays only for the stages its physics asks for, and each stage
// picks its compiled variant (smoothing kernel, viscosity, pair arithmetic) once, not per step.
#include "eos/material_params.hpp"
#include "forces/partner_data.hpp"
#include "motion/prescribed_motion.hpp"
#include "neighbours/contact_lists.hpp"
#include "neighbours/pair_traversal.hpp"
#include "state/particle_state.hpp"

#include <type_traits>

namespace capsph {

// What a stage sees: the state in the cell list's order, fluid particles [0, n_fluid) and
// solids [n_fluid, n), each a segment of the list (neighbours/cell_list.hpp).
template <class ExecSpace>
struct StageContext {
  using Space = typename ExecSpace::memory_space;
  ParticleState<Space>& state;
  CellListView<Space> fluid, solid;
  int n_fluid;
  MaterialTable<Space> materials;
  PartnerData<Space> partners;  // filled for the state's current order
  MotionTable<Space> motions;
  Real time;  // of the state being evaluated
  // The fluid particles within the largest cut-off of a solid and the solids within it of the
  // fluid (neighbours/contact_lists.hpp): the ones the fluid-solid and solid gathers visit.
  Kokkos::View<const int*, Space> fluid_contacts, solid_contacts;

  int size() const { return static_cast<int>(state.size()); }
};

template <class ExecSpace>
class ForceStage {
 public:
  virtual ~ForceStage() = default;
  virtual void run(const StageContext<ExecSpace>& ctx) const = 0;
};

// Fluid-fluid pairs are evaluated once and given to both particles on CPU threads (the symmetric
// sweep), and from both sides on a GPU, whose thousands of threads the sweep's few long work
// items would leave idle (neighbours/pair_traversal.hpp).
template <class ExecSpace>
constexpr bool sweeps_symmetric_pairs =
    std::is_same_v<typename ExecSpace::memory_space, Kokkos::HostSpace>;

template <class ExecSpace, class Term>
void fluid_pairs(const char* label, const Term& term, const StageContext<ExecSpace>& ctx) {
  if constexpr (sweeps_symmetric_pairs<ExecSpace>)
    sweep_pairs<ExecSpace>(label, term, ctx.fluid);
  else
    gather_pairs<ExecSpace>(label, term, ctx.fluid, 0, ctx.n_fluid, true);
}

// Each fluid particle's solid partners (one-sided: solids feel nothing), for the fluid
// particles near a solid.
template <class ExecSpace, class Term>
void fluid_solid_pairs(const char* label, const Term& term, const StageContext<ExecSpace>& ctx) {
  gather_pairs<ExecSpace>(label, term, ctx.solid, ctx.fluid_contacts);
}

// Each solid particle's fluid partners, or (with_solids) its solid ones, for the solid
// particles near the fluid: the others have no fluid partner to act on.
template <class ExecSpace, class Term>
void solid_pairs(const char* label, const Term& term, const StageContext<ExecSpace>& ctx,
                 const bool with_solids = false) {
  gather_pairs<ExecSpace>(label, term, with_solids ? ctx.solid : ctx.fluid, ctx.solid_contacts,
                          with_solids);
}

}  // namespace capsph
