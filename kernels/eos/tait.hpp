#pragma once
// Tait equation of state (Becker & Teschner 2007; docs/method.md section 1):
//   P = (c^2 rho0 / gamma) [(rho/rho0)^gamma - 1] + P_background.
// With clamp_negative, P is floored at the background pressure: at a free surface the summation
// density is deficient and the unclamped EOS would pull surface particles into clumps
// (tensile instability); with pair forces it collapses the outer rows into a dense skin. The bulk
// pressure that balances cohesion is positive, so capillary scenes keep the clamp too.
#include "eos/material_params.hpp"
#include "core/kokkos_compat.hpp"

namespace capsph {

KOKKOS_INLINE_FUNCTION Real tait_pressure(const MaterialParams& m, const Real rho) {
  const Real ratio = rho * m.inv_rho0;
  // gamma = 7 (the usual value) by multiplication: pow() would dominate this pass.
  Real power;
  if (m.gamma == 7) {
    const Real r2 = ratio * ratio;
    power = r2 * r2 * r2 * ratio;
  } else {
    power = math::pow(ratio, m.gamma);
  }
  return m.stiffness * (power - 1) + m.background;
}

template <class MemorySpace>
struct TaitPressure {
  MaterialTable<MemorySpace> materials;
  Kokkos::View<const Real*, MemorySpace> rho;
  Kokkos::View<const int*, MemorySpace> material;
  Kokkos::View<Real*, MemorySpace> p;
  bool clamp_negative;

  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    const MaterialParams& m = materials(material(i));
    const Real pressure = tait_pressure(m, rho(i));
    p(i) = (clamp_negative && pressure < m.background) ? m.background : pressure;
  }
};

}  // namespace capsph
