#pragma once
// The force evaluation a scene needs, as a plain function pointer (solver/force_evaluation.hpp
// has the loops). One translation unit per pair arithmetic instantiates the selections:
// force_selection_double.cpp and force_selection_float.cpp.
#include "solver/simulation.hpp"

namespace capsph {

template <class MemorySpace>
using ForceEvaluation = void (*)(const ForceParameters&, const ForceContext<MemorySpace>&,
                                 ParticleState<MemorySpace>&);

// Density, EOS and fluid forces, with pair sums in S.
template <class ExecSpace, class S>
ForceEvaluation<typename ExecSpace::memory_space> select_force_evaluation_in(
    const ForceParameters& prm);

// Capillary terms, with pair sums in S; null when the scene enables none of them (then no loop
// runs at all).
template <class ExecSpace, class S>
ForceEvaluation<typename ExecSpace::memory_space> select_capillary_evaluation_in(
    const ForceParameters& prm);

// The selections for the scene's precision (core/precision.hpp).
template <class ExecSpace>
ForceEvaluation<typename ExecSpace::memory_space> select_force_evaluation(
    const ForceParameters& prm) {
  return pair_sums_in_float(prm.precision) ? select_force_evaluation_in<ExecSpace, float>(prm)
                                           : select_force_evaluation_in<ExecSpace, double>(prm);
}
template <class ExecSpace>
ForceEvaluation<typename ExecSpace::memory_space> select_capillary_evaluation(
    const ForceParameters& prm) {
  return pair_sums_in_float(prm.precision)
             ? select_capillary_evaluation_in<ExecSpace, float>(prm)
             : select_capillary_evaluation_in<ExecSpace, double>(prm);
}

}  // namespace capsph
