#pragma once
// The initial particles of a scene: every block and wall laid on a square lattice of the scene's
// spacing L0 (docs/scene_reference.md, "Particle layout").
//
// Lattice rule, along each axis of a rectangle [a, b]: n = floor((b - a)/L0) sites (to 1e-6 L0,
// so 0.4/0.01 gives 40), at a + s + (i + 1/2) L0, i = 0..n-1, where the leftover
// s = ((b - a) - n L0)/2 < L0/2 centres the lattice; a rectangle of W x H that divides by L0
// thus holds exactly (W/L0)(H/L0) particles at min + (i + 1/2) L0. A disc takes the sites of its
// bounding square [c - R, c + R]^2 whose distance to the centre is at most R; a polygon, the
// sites of its bounding box inside it; circles, the sites of their bounding box inside any of
// them. Solid discs, polygons and circles are filled by conforming layers unless they ask for
// the lattice (shape_layout.hpp). A wall lays
// `layers` rows at distances (k + 1/2) L0 outside the named sides of its inner rectangle, along
// the lattice of that rectangle's sides, and fills a corner when both sides meeting there are
// walls. Each particle has mass rho0 L0^2 (per unit depth), rho = rho0, p = 0, the block's
// velocity (walls: 0), its kind, material and group, and id = its creation index: blocks in
// file order, then walls.
#include "scene/scene.hpp"
#include "state/particle_state.hpp"

#include <Kokkos_Core.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace capsph {

// One site of the initial layout (on the lattice, or on a conforming layer of a solid shape).
struct LatticeSite {
  Real x = 0, y = 0;
  int source = 0;  // block index, or blocks.size() + wall index
  Real area = 0;   // rest area the particle stands for (m^2 per unit depth; 0: L0^2)
  // Solids under a surface: the depth below it and the unit normal out of the solid at the
  // nearest surface point (depth 0: none; the Morris no-slip extrapolation,
  // kernels/forces/viscosity_policies.hpp).
  Real nx = 0, ny = 0, depth = 0;
  int part = -1;  // the circle of a circles block it belongs to (index into Block::circles)
};

// The sites of every block (in order), then of every wall. Does not validate.
std::vector<LatticeSite> lay_out_lattice(const Scene& scene);

// The 1-D lattice of [a, b] with spacing L0 (the rule above).
std::vector<Real> lattice_positions(Real a, Real b, Real spacing);

// "block 'column'" or "wall 'tank'" for a site source, and where it was defined.
std::string source_name(const Scene& scene, int source);
SourceLocation source_location(const Scene& scene, int source);

// Throws SceneError when a block or wall holds no site, places a site outside the domain, or
// places a site closer than L0/2 to a site of another block or wall (minimum image in periodic
// directions). O(N log N): the sites are sorted into cells of size L0/2.
void check_lattice(const Scene& scene, const std::vector<LatticeSite>& sites);

// Lays out, checks and fills the initial particle state (on the host; Kokkos must be
// initialised). Throws SceneError like check_lattice.
ParticleState<Kokkos::HostSpace> build_particles(const Scene& scene);

}  // namespace capsph
