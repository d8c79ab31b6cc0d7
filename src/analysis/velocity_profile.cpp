#include "analysis/velocity_profile.hpp"

#include <cmath>
#include <limits>

namespace capsph {

VelocityProfile fit_velocity_profile(const ParticleState<Kokkos::HostSpace>& s,
                                     const VelocityProfileProbe& probe) {
  const Real mid = 0.5 * (probe.face_lo + probe.face_hi);
  const Real a = 0.5 * (probe.face_hi - probe.face_lo);
  // Least squares of u = c0 + c1 q, q = (xi / a)^2: the 2x2 normal equations.
  Real n = 0, sq = 0, sqq = 0, su = 0, squ = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind(i) != static_cast<int>(ParticleKind::fluid)) continue;
    const Real across = probe.across == 0 ? s.x(i) : s.y(i);
    const Real along = probe.across == 0 ? s.y(i) : s.x(i);
    if (across < probe.face_lo || across > probe.face_hi) continue;
    if (along < probe.band_lo || along > probe.band_hi) continue;
    const Real u = probe.across == 0 ? s.vy(i) : s.vx(i);
    const Real q = (across - mid) * (across - mid) / (a * a);
    n += 1;
    sq += q;
    sqq += q * q;
    su += u;
    squ += q * u;
  }
  VelocityProfile p;
  p.points = static_cast<int>(n);
  const Real det = n * sqq - sq * sq;
  // det is n^2 times the variance of q: zero when every particle sits at one distance.
  if (n < 3 || !(det > 1e-12 * n * n)) return p;
  const Real c0 = (sqq * su - sq * squ) / det;
  const Real c1 = (n * squ - sq * su) / det;
  p.valid = true;
  p.u_centre = c0;
  p.u_wall = c0 + c1;
  return p;
}

Real slip_length(const Real half_width, const Real u_wall, const Real u_centre) {
  const Real excess = u_centre - u_wall;
  // In the direction of the flow (the centre's): a profile whose centre is not ahead of its walls
  // is a plug, with no finite slip length. A wall velocity against the flow gives b < 0 (the
  // no-slip plane inside the fluid), which is kept.
  if (!(excess * (u_centre >= 0 ? 1 : -1) > 0)) return std::numeric_limits<Real>::infinity();
  return half_width * u_wall / (2 * excess);
}

}  // namespace capsph
