#pragma once
// The velocity profile across a straight channel (docs/walls.md): the velocity along the channel
// of the fluid particles between two parallel wall faces, fitted by least squares with the
// parabola of a pressure- or wall-driven channel flow with slip,
//   u(xi) = u_centre + (u_wall - u_centre) (xi / a)^2,   xi from the mid-plane, a the half-width,
// so that u_wall is the fluid's velocity extrapolated to the faces (the slip velocity over walls
// at rest) and the slip length is b = u_wall / |du/dn|_wall = a u_wall / (2 (u_centre - u_wall)).
#include "scene/scene.hpp"
#include "state/particle_state.hpp"

namespace capsph {

struct VelocityProfile {
  bool valid = false;  // at least three particles at two or more distances from the mid-plane
  Real u_wall = 0, u_centre = 0;  // m/s, along +y (faces across x) or +x (faces across y)
  int points = 0;
};

VelocityProfile fit_velocity_profile(const ParticleState<Kokkos::HostSpace>& state,
                                     const VelocityProfileProbe& probe);

// b = a u_wall / (2 (u_centre - u_wall)) (m); +inf for a flat or inverted profile (a plug),
// negative when the wall velocity opposes the centre's.
Real slip_length(Real half_width, Real u_wall, Real u_centre);

}  // namespace capsph
