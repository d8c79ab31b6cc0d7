#pragma once
// Prescribed velocity of a solid motion group (docs/method.md section 6: the moving substrate):
// zero before `start`, a linear ramp to V over `ramp` seconds, constant V until `stop`, zero
// after. displacement() integrates the profile exactly, so a solid creeping at 1e-13 m per
// step does not accumulate the error a midpoint rule would make at the ramp's kinks.
#include "core/types.hpp"

#include <Kokkos_Core.hpp>

namespace capsph {

struct PrescribedMotion {
  Real vx = 0, vy = 0;       // target velocity V (m/s)
  Real start = 0, stop = 0;  // s; stop >= start + ramp
  Real ramp = 0;             // s

  // Fraction of V at time t.
  KOKKOS_INLINE_FUNCTION Real profile(const Real t) const {
    if (t < start || t >= stop) return 0;
    if (ramp > 0 && t < start + ramp) return (t - start) / ramp;
    return 1;
  }
  // d profile / dt at time t (1/s): 1/ramp during the ramp, else 0 (the kinks of the ramp are
  // steps of the acceleration; the wall-pressure extrapolation of a moving solid needs it).
  KOKKOS_INLINE_FUNCTION Real profile_rate(const Real t) const {
    if (t < start || t >= stop) return 0;
    if (ramp > 0 && t < start + ramp) return 1 / ramp;
    return 0;
  }
  // Integral of profile() from -infinity to t (s).
  KOKKOS_INLINE_FUNCTION Real profile_integral(Real t) const {
    if (t > stop) t = stop;
    if (t <= start) return 0;
    if (ramp > 0 && t < start + ramp) return (t - start) * (t - start) / (2 * ramp);
    return Real(0.5) * ramp + (t - start - ramp);
  }
  // Displacement over [t0, t1] along x and y.
  KOKKOS_INLINE_FUNCTION void displacement(const Real t0, const Real t1, Real& dx, Real& dy) const {
    const Real s = profile_integral(t1) - profile_integral(t0);
    dx = vx * s;
    dy = vy * s;
  }
};

// One entry per motion group, indexed by a particle's group id.
template <class MemorySpace>
using MotionTable = Kokkos::View<const PrescribedMotion*, MemorySpace>;

}  // namespace capsph
