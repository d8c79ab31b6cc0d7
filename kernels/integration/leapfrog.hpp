#pragma once
// Kick-drift-kick leapfrog (velocity Verlet), docs/method.md section 1:
//   v(t + dt/2) = v(t) + dt/2 a(t);  x(t + dt) = x(t) + dt v(t + dt/2);
//   [forces at x(t + dt)];           v(t + dt) = v(t + dt/2) + dt/2 a(t + dt).
// It is time-reversible and conserves momentum to round-off when all pair forces are
// antisymmetric. Velocity-dependent forces are evaluated with the half-step velocity.
// During a relaxation phase each kick also multiplies fluid velocities by exp(-zeta dt/2)
// (exact decay of dv/dt = -zeta v over the half step). Solids do not kick: the drift moves them by
// the exact integral of their prescribed velocity and sets their velocity to its value at t + dt.
// In float precision (core/precision.hpp) every position and velocity a step stores is rounded
// to float, as a float code would hold it.
#include "core/types.hpp"
#include "motion/prescribed_motion.hpp"

#include <Kokkos_Core.hpp>

namespace capsph {

template <class MemorySpace>
struct Leapfrog {
  struct Kick {};
  struct Drift {};

  using RealView = Kokkos::View<Real*, MemorySpace>;
  RealView x, y, vx, vy;
  Kokkos::View<const Real*, MemorySpace> ax, ay;
  Kokkos::View<const int*, MemorySpace> kind, group;
  MotionTable<MemorySpace> motions;  // indexed by group; groups >= extent are fixed
  Real dt, t;                        // step size and the time at the start of the step
  Real damping = 1;                  // factor applied to fluid velocities after a kick (<= 1)
  bool store_float = false;          // round what is stored to float (float precision)

  KOKKOS_INLINE_FUNCTION Real stored(const Real v) const {
    return store_float ? Real(static_cast<float>(v)) : v;
  }

  KOKKOS_INLINE_FUNCTION bool is_fluid(const int i) const {
    return kind(i) == static_cast<int>(ParticleKind::fluid);
  }

  KOKKOS_INLINE_FUNCTION void operator()(Kick, const int i) const {
    if (!is_fluid(i)) return;
    const Real half = Real(0.5) * dt;
    vx(i) = stored(damping * (vx(i) + half * ax(i)));
    vy(i) = stored(damping * (vy(i) + half * ay(i)));
  }

  KOKKOS_INLINE_FUNCTION void operator()(Drift, const int i) const {
    if (is_fluid(i)) {
      x(i) = stored(x(i) + dt * vx(i));
      y(i) = stored(y(i) + dt * vy(i));
      return;
    }
    const int g = group(i);
    if (g < 0 || g >= static_cast<int>(motions.extent(0))) return;  // fixed solid
    const PrescribedMotion& m = motions(g);
    Real dx, dy;
    m.displacement(t, t + dt, dx, dy);
    x(i) = stored(x(i) + dx);
    y(i) = stored(y(i) + dy);
    const Real phi = m.profile(t + dt);
    vx(i) = stored(m.vx * phi);
    vy(i) = stored(m.vy * phi);
  }
};

}  // namespace capsph
