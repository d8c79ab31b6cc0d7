#pragma once
// The one place where a pair force's run-time shape picks its compiled one
// (kernels/forces/pair_force_shapes.hpp): the term's stage, the continuum estimates and the
// drop virial all go through with_pair_force_shape().
#include "forces/pair_force_shapes.hpp"
#include "scene/pair_force.hpp"

namespace capsph {

// Calls f(shape) with the shape as its compiled struct; f returns the same type for both.
template <class F>
decltype(auto) with_pair_force_shape(const PairForce& pf, F&& f) {
  switch (pf.shape) {
    case PairForceShape::spline:
      return f(
          SplinePairForce(pf.range, pf.spline_ratio, pf.spline_repulsion, pf.spline_attraction));
    case PairForceShape::cosine:
      break;
  }
  return f(CosinePairForce(pf.range));
}

}  // namespace capsph
