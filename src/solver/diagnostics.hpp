#pragma once
// Global quantities of the fluid for the time series, computed on the host in particle order so
// they are the same bits on every backend and thread count.
#include "scene/scene.hpp"
#include "state/particle_state.hpp"

namespace capsph {

struct FluidDiagnostics {
  Real kinetic_energy = 0;              // sum 1/2 m |v|^2 (J/m)
  Real momentum_x = 0, momentum_y = 0;  // sum m v (kg m/s per m)
  Real momentum_scale = 0;              // sum m |v|, the scale for relative momentum errors
  Real max_density_deviation = 0;       // max |rho/rho0 - 1|
  Real max_speed = 0;                   // max |v| (m/s)
  Real mass = 0;
};

FluidDiagnostics fluid_diagnostics(const ParticleState<Kokkos::HostSpace>& state,
                                   const std::vector<Material>& materials);

}  // namespace capsph
