#pragma once
// One force evaluation: summation density, Tait EOS, then the fluid accelerations.
//
// select_force_evaluation() is the single place where the scene's run-time choices (smoothing
// kernel, viscosity terms) pick a compiled instantiation; the result is a plain function
// pointer called every step, so unused terms cost nothing inside the loops. S is the arithmetic
// of the pair sums; force_selection_double.cpp and force_selection_float.cpp instantiate one
// each (force_selection.hpp declares them), so the two compile in parallel.
#include "core/execution_spaces.hpp"
#include "density/symmetric_density.hpp"
#include "eos/tait.hpp"
#include "forces/capillary_forces.hpp"
#include "forces/symmetric_fluid_forces.hpp"
#include "solver/force_selection.hpp"

#include <type_traits>

namespace capsph {

// Only fluid particles contribute to density sums. Tested on the partner data's fluid flag
// (1 or 0), not on kind(j): a 32-bit load would keep the sweep's giving loop from vectorising
// (forces/partner_data.hpp).
template <class MemorySpace>
struct FluidParticlesContribute {
  Kokkos::View<const Real*, MemorySpace> fluid;
  KOKKOS_FORCEINLINE_FUNCTION bool operator()(const PairIndex j) const {
    return fluid(j) > Real(0.5);
  }
};

// The SPH sums run as symmetric row sweeps (neighbours/row_phases.hpp: each pair evaluated once)
// on CPU threads, and as gather loops (each particle sums all its neighbours) on a GPU, whose
// thousands of threads the sweeps' few long work items would leave idle.
template <class ExecSpace>
constexpr bool sweeps_symmetric_pairs =
    std::is_same_v<typename ExecSpace::memory_space, Kokkos::HostSpace>;

template <class ExecSpace, class S, class Kernel, class Contributes>
void evaluate_density(const Kernel& kernel,
                      const CellListView<typename ExecSpace::memory_space>& cells,
                      ParticleState<typename ExecSpace::memory_space>& s,
                      const Contributes& contributes) {
  using Space = typename ExecSpace::memory_space;
  if constexpr (sweeps_symmetric_pairs<ExecSpace>)
    compute_symmetric_density<ExecSpace, S>(kernel, cells, s, contributes);
  else
    Kokkos::parallel_for("capsph::density", Kokkos::RangePolicy<ExecSpace>(0, s.size()),
                         SummationDensity<Kernel, Space, Contributes, S>{
                             kernel, cells, s.x, s.y, s.mass, s.rho, contributes});
}

template <class ExecSpace, class S, class Kernel, class Viscosity>
void evaluate_density_and_forces(const ForceParameters& prm,
                                 const ForceContext<typename ExecSpace::memory_space>& ctx,
                                 ParticleState<typename ExecSpace::memory_space>& s) {
  using Space = typename ExecSpace::memory_space;
  const auto& cells = ctx.cells;
  const auto& materials = ctx.materials;
  const Kernel kernel(prm.h);
  const Kokkos::RangePolicy<ExecSpace> all(0, s.size());
  if (prm.fluid_only_density)
    evaluate_density<ExecSpace, S>(kernel, cells, s,
                                   FluidParticlesContribute<Space>{ctx.partners.fluid});
  else
    evaluate_density<ExecSpace, S>(kernel, cells, s, AllParticlesContribute{});
  Kokkos::parallel_for("capsph::eos", all,
                       TaitPressure<Space>{materials, s.rho, s.material, s.p,
                                           prm.clamp_negative_pressure});
  Viscosity viscosity{};
  if constexpr (std::is_same_v<Viscosity, ArtificialViscosity>) {
    viscosity = ArtificialViscosity{prm.alpha, prm.beta, prm.h};
  } else if constexpr (std::is_same_v<Viscosity, LaminarViscosity<Space>>) {
    viscosity = LaminarViscosity<Space>{prm.h, s.surface_nx, s.surface_ny, s.surface_depth};
  } else if constexpr (std::is_same_v<Viscosity, ArtificialAndLaminarViscosity<Space>>) {
    viscosity = ArtificialAndLaminarViscosity<Space>{
        {prm.alpha, prm.beta, prm.h}, {prm.h, s.surface_nx, s.surface_ny, s.surface_depth}};
  }
  if constexpr (sweeps_symmetric_pairs<ExecSpace>)
    compute_symmetric_fluid_forces<ExecSpace>(
        SymmetricFluidForces<Kernel, Viscosity, Space, S>{{
            kernel, viscosity, cells, ctx.partners, s.x, s.y, s.vx, s.vy, s.rho, s.p, s.mass,
            s.ax, s.ay, prm.gravity_x, prm.gravity_y, prm.solids_in_sums}},
        s.size());
  else
    Kokkos::parallel_for("capsph::fluid_forces", all,
                         FluidForces<Kernel, Viscosity, Space, S>{
                             kernel, viscosity, cells, ctx.partners, s.x, s.y, s.vx, s.vy,
                             s.rho, s.p, s.mass, s.ax, s.ay, prm.gravity_x, prm.gravity_y,
                             prm.solids_in_sums});
}

template <class ExecSpace, class S, class Kernel>
ForceEvaluation<typename ExecSpace::memory_space> select_viscosity(const ForceParameters& prm) {
  using Space = typename ExecSpace::memory_space;
  const bool artificial = prm.alpha > 0 || prm.beta > 0;
  if (artificial && prm.laminar)
    return &evaluate_density_and_forces<ExecSpace, S, Kernel,
                                        ArtificialAndLaminarViscosity<Space>>;
  if (artificial) return &evaluate_density_and_forces<ExecSpace, S, Kernel, ArtificialViscosity>;
  if (prm.laminar)
    return &evaluate_density_and_forces<ExecSpace, S, Kernel, LaminarViscosity<Space>>;
  return &evaluate_density_and_forces<ExecSpace, S, Kernel, NoViscosity>;
}

// Capillary terms: pair force, repulsive walls, interfacial viscosity, added to (ax, ay).
template <class ExecSpace, class S, class Pair, class Wall, class Interfacial>
void evaluate_capillary(const ForceParameters& prm,
                        const ForceContext<typename ExecSpace::memory_space>& ctx,
                        ParticleState<typename ExecSpace::memory_space>& s) {
  using Space = typename ExecSpace::memory_space;
  Pair pair{};
  if constexpr (std::is_same_v<Pair, PairwiseForce<CosinePairForce, Space>>)
    pair = Pair{CosinePairForce(prm.pair_range), ctx.pair_strength, prm.num_materials};
  if constexpr (std::is_same_v<Pair, PairwiseForce<SplinePairForce, Space>>)
    pair = Pair{SplinePairForce(prm.pair_range, prm.spline_ratio, prm.spline_repulsion,
                                prm.spline_attraction),
                ctx.pair_strength, prm.num_materials};
  Wall wall{};
  if constexpr (std::is_same_v<Wall, MonaghanKajtarWall>)
    wall = MonaghanKajtarWall{prm.wall_k_over_beta, prm.wall_h};
  Interfacial interfacial{};
  if constexpr (std::is_same_v<Interfacial, InterfacialViscousForce>)
    interfacial = InterfacialViscousForce{prm.interfacial_eta, prm.interfacial_cutoff};
  Kokkos::parallel_for("capsph::capillary_forces", Kokkos::RangePolicy<ExecSpace>(0, s.size()),
                       CapillaryForces<Pair, Wall, Interfacial, Space, S>{
                           pair, wall, interfacial, ctx.cells, ctx.partners, s.x, s.y, s.vx,
                           s.vy, s.mass, s.ax, s.ay});
}

template <class ExecSpace, class S, class Pair, class Wall>
ForceEvaluation<typename ExecSpace::memory_space> select_interfacial(const ForceParameters& prm) {
  if (prm.interfacial)
    return &evaluate_capillary<ExecSpace, S, Pair, Wall, InterfacialViscousForce>;
  return &evaluate_capillary<ExecSpace, S, Pair, Wall, NoInterfacialViscosity>;
}

template <class ExecSpace, class S, class Pair>
ForceEvaluation<typename ExecSpace::memory_space> select_wall(const ForceParameters& prm) {
  if (prm.repulsive_wall) return select_interfacial<ExecSpace, S, Pair, MonaghanKajtarWall>(prm);
  return select_interfacial<ExecSpace, S, Pair, NoWallForce>(prm);
}

template <class ExecSpace, class S>
ForceEvaluation<typename ExecSpace::memory_space> select_capillary_evaluation_in(
    const ForceParameters& prm) {
  using Space = typename ExecSpace::memory_space;
  if (prm.pair_shape == PairForceShape::none && !prm.repulsive_wall && !prm.interfacial)
    return nullptr;
  switch (prm.pair_shape) {
    case PairForceShape::cosine:
      return select_wall<ExecSpace, S, PairwiseForce<CosinePairForce, Space>>(prm);
    case PairForceShape::spline:
      return select_wall<ExecSpace, S, PairwiseForce<SplinePairForce, Space>>(prm);
    case PairForceShape::none: break;
  }
  return select_wall<ExecSpace, S, NoPairForce>(prm);
}

template <class ExecSpace, class S>
ForceEvaluation<typename ExecSpace::memory_space> select_force_evaluation_in(
    const ForceParameters& prm) {
  return with_smoothing_kernel(prm.kernel, prm.h, [&](auto kernel) {
    return select_viscosity<ExecSpace, S, decltype(kernel)>(prm);
  });
}

// Explicit instantiations of the selections for pair arithmetic S (double or float) on every
// backend of the build (core/execution_spaces.hpp; force_selection_double.cpp,
// force_selection_float.cpp).
#define CAPSPH_INSTANTIATE_FORCE_SELECTION_ON(Space, S)                                    \
  template ForceEvaluation<Space::memory_space> select_force_evaluation_in<Space, S>(     \
      const ForceParameters&);                                                           \
  template ForceEvaluation<Space::memory_space> select_capillary_evaluation_in<Space, S>( \
      const ForceParameters&);
#define CAPSPH_INSTANTIATE_FORCE_SELECTION_double(Space) \
  CAPSPH_INSTANTIATE_FORCE_SELECTION_ON(Space, double)
#define CAPSPH_INSTANTIATE_FORCE_SELECTION_float(Space) \
  CAPSPH_INSTANTIATE_FORCE_SELECTION_ON(Space, float)
#define CAPSPH_INSTANTIATE_FORCE_SELECTIONS(S) \
  CAPSPH_FOR_EACH_EXECUTION_SPACE(CAPSPH_INSTANTIATE_FORCE_SELECTION_##S)

}  // namespace capsph
