#pragma once
// Per-material constants in the form kernels use, indexed by a particle's material id.
#include "core/types.hpp"

#include <Kokkos_Core.hpp>

namespace capsph {

struct MaterialParams {
  Real rho0 = 1000;      // rest density (kg/m^3)
  Real inv_rho0 = 1e-3;  // 1 / the EOS reference density (see make_material_params)
  Real sound_speed = 0;  // c (m/s)
  Real stiffness = 0;    // Tait B = c^2 rho0 / gamma (Pa)
  Real gamma = 7;
  Real background = 0;  // background pressure (Pa)
  Real viscosity = 0;   // dynamic viscosity mu (Pa s)
};

// lattice_sum: L0^2 sum_j W(|r_j|) over a square lattice of the scene's spacing. The summation
// density of a particle at rest inside a perfect lattice is rho0 * lattice_sum, not rho0 (the
// kernel's truncation and the lattice quadrature error, 1.5e-4 for the Gaussian at h = 1.3 L0,
// 1e-2 for Wendland C2), and the stiff EOS multiplies that by gamma c^2 rho0 / gamma: the EOS
// therefore takes rho0 * lattice_sum as its reference, so a lattice at rest has zero pressure.
inline MaterialParams make_material_params(Real rho0, Real c, Real gamma, Real background, Real mu,
                                           Real lattice_sum = 1) {
  MaterialParams m;
  m.rho0 = rho0;
  m.inv_rho0 = 1 / (rho0 * lattice_sum);
  m.sound_speed = c;
  m.gamma = gamma;
  m.stiffness = c * c * rho0 / gamma;
  m.background = background;
  m.viscosity = mu;
  return m;
}

template <class MemorySpace>
using MaterialTable = Kokkos::View<const MaterialParams*, MemorySpace>;

}  // namespace capsph
