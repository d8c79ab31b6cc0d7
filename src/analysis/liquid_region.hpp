#pragma once
// How much liquid a box of the domain holds ([[liquid_region]] probes, docs/scene_reference.md):
// the liquid's area, its share of the box's pore space (saturation), and the position of a flat
// front holding the same area (the height of a capillary rise, the length of an imbibition).
//
// Each particle stands for its rest area A = m / rho0 (L0^2 on the lattice), spread over a
// square of side sqrt(A) centred on it; the part of that square inside the box counts. So a
// box edge that cuts through a row of particles counts the row's share on each side (a sharp
// cut would jump by a whole row, 1 L0 of height, as a row crosses it), and the areas are those
// the liquid's mass fills at rest density: the weight of a capillary column, rho0 g A, is what
// Jurin's law balances (docs/porous.md), whatever the column's compression.
#include "scene/scene.hpp"
#include "state/particle_state.hpp"

#include <Kokkos_Core.hpp>

namespace capsph {

struct LiquidRegionMeasure {
  Real liquid_area = 0;  // of the fluid particles in the box (m^2 per unit depth)
  Real solid_area = 0;   // of the solid particles
  Real pore_area = 0;    // box area - solid area
  Real saturation = 0;   // liquid / pore area (0 when the box is solid)
  // With a front direction: min[axis] + liquid / width (or max[axis] - ... towards -axis), the
  // width being the pore area over the box's length along the axis (0 without a direction).
  Real front = 0;
};

LiquidRegionMeasure measure_liquid_region(const ParticleState<Kokkos::HostSpace>& state,
                                          const std::vector<Material>& materials,
                                          const LiquidRegionProbe& region);

}  // namespace capsph
