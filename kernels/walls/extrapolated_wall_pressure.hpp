#pragma once
// The pressure and density of solid particles extrapolated from the fluid next to them (Adami,
// Hu & Adams 2012, J. Comput. Phys. 231:7057; docs/walls.md):
//
//   p_w = [ sum_f p_f W_wf + (g - a_w) . sum_f rho_f r_wf W_wf ] / sum_f W_wf,   r_wf = x_w - x_f
//   rho_w = the density the wall material's Tait EOS gives for p_w
//
// so that a fluid particle next to a wall sees a complete neighbourhood: the solids fill its
// density sum with their mass and its pressure gradient with a pressure continuous across the
// wall face, the hydrostatic step (g - a_w) . r_wf included. A solid with no fluid in the kernel's
// support keeps the background pressure and the reference density. With the clamp the extrapolated
// pressure is floored at the background, as the fluid's EOS pressure is.
// Gathered per solid particle over its fluid neighbours; fluid particles are left untouched.
#include "eos/tait.hpp"
#include "motion/prescribed_motion.hpp"
#include "neighbours/pair_traversal.hpp"

namespace capsph {

// rho from the Tait EOS: the inverse of tait_pressure() (p at or above the background).
KOKKOS_INLINE_FUNCTION Real tait_density(const MaterialParams& m, const Real p) {
  const Real ratio = (p - m.background) / m.stiffness + 1;
  const Real base = ratio > 0 ? ratio : Real(0);
  return math::pow(base, 1 / m.gamma) / m.inv_rho0;
}

// A pair term of neighbours/pair_traversal.hpp, gathered by solid particles over the fluid: the
// sums of W, p_f W and rho_f r_wf W, turned into p_w and rho_w when gathered.
template <class Kernel, class MemorySpace>
struct ExtrapolatedWallPressure {
  using S = Real;
  static constexpr int width = 4;
  static constexpr bool zero_beyond_cutoff = true;  // the kernel is
  using RealView = Kokkos::View<Real*, MemorySpace>;

  Kernel kernel;
  MaterialTable<MemorySpace> materials;
  MotionTable<MemorySpace> motions;  // indexed by group; groups past its end are fixed
  Kokkos::View<const int*, MemorySpace> material, group;
  RealView x, y, rho, p;  // read for fluid particles, written for solids
  Real gravity_x, gravity_y, time;
  bool clamp_negative;

  KOKKOS_INLINE_FUNCTION Real cutoff() const { return kernel.support(); }

  struct Own {
    Real xi, yi;
  };
  KOKKOS_INLINE_FUNCTION Own own(const int i) const { return {x(i), y(i)}; }

  KOKKOS_FORCEINLINE_FUNCTION void pair(const Own&, const PairIndex j, const Separation<S>& d,
                                        S (&to_i)[4], S (&to_j)[4]) const {
    const S w = kernel.value_sq(d.r2), rho_w = rho(j) * w;
    to_i[0] = w;
    to_i[1] = p(j) * w;
    to_i[2] = d.rx * rho_w;  // r_wf = x_w - x_f: i is the wall particle
    to_i[3] = d.ry * rho_w;
    to_j[0] = to_j[1] = to_j[2] = to_j[3] = 0;  // the fluid's own pressure stays
  }

  // The solid's acceleration a_w: its motion group's prescribed velocity profile, differentiated.
  KOKKOS_INLINE_FUNCTION void acceleration(const int i, Real& awx, Real& awy) const {
    awx = awy = 0;
    const int g = group(i);
    if (g < 0 || g >= static_cast<int>(motions.extent(0))) return;
    const PrescribedMotion& m = motions(g);
    const Real rate = m.profile_rate(time);
    awx = m.vx * rate;
    awy = m.vy * rate;
  }

  KOKKOS_INLINE_FUNCTION void gathered(const int i, const Own&, const Real (&sum)[4]) const {
    const MaterialParams& m = materials(material(i));
    if (!(sum[0] > 0)) {
      p(i) = m.background;
      rho(i) = 1 / m.inv_rho0;
      return;
    }
    Real awx, awy;
    acceleration(i, awx, awy);
    const Real hydrostatic = (gravity_x - awx) * sum[2] + (gravity_y - awy) * sum[3];
    Real pw = (sum[1] + hydrostatic) / sum[0];
    if (clamp_negative && pw < m.background) pw = m.background;
    p(i) = pw;
    rho(i) = tait_density(m, pw);
  }
};

}  // namespace capsph
