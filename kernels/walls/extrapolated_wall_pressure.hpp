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
#include "forces/partner_data.hpp"
#include "motion/prescribed_motion.hpp"
#include "neighbours/pair_loop.hpp"

namespace capsph {

// rho from the Tait EOS: the inverse of tait_pressure() (p at or above the background).
KOKKOS_INLINE_FUNCTION Real tait_density(const MaterialParams& m, const Real p) {
  const Real ratio = (p - m.background) / m.stiffness + 1;
  const Real base = ratio > 0 ? ratio : Real(0);
  return math::pow(base, 1 / m.gamma) / m.inv_rho0;
}

template <class Kernel, class MemorySpace>
struct ExtrapolatedWallPressure {
  using RealView = Kokkos::View<Real*, MemorySpace>;
  using ConstRealView = Kokkos::View<const Real*, MemorySpace>;

  Kernel kernel;
  CellListView<MemorySpace> cells;
  PartnerData<MemorySpace> partners;  // the fluid flag (1 fluid, 0 solid)
  MaterialTable<MemorySpace> materials;
  MotionTable<MemorySpace> motions;  // indexed by group; groups past its end are fixed
  Kokkos::View<const int*, MemorySpace> material, group;
  ConstRealView x, y;
  RealView rho, p;  // read for fluid particles, written for solids
  Real gravity_x, gravity_y, time;
  bool clamp_negative;

  struct Sum : LaneWalk<Sum> {
    const ExtrapolatedWallPressure& f;
    Real xi, yi;
    Real cutoff2;
    Real lane_w[simd_lanes] = {}, lane_pw[simd_lanes] = {};
    Real lane_rx[simd_lanes] = {}, lane_ry[simd_lanes] = {};  // sum rho_f r_wf W

    KOKKOS_FORCEINLINE_FUNCTION void term(const int j, const int lane, const bool valid) {
      const Separation<Real> d = separation<Real>(*this, xi, yi, f.x, f.y, j);
      const Real fluid = f.partners.fluid(j);
      const Real w = one_if<Real>(valid & (d.r2 < cutoff2)) * fluid * f.kernel.value_sq(d.r2);
      const Real rho_w = f.rho(j) * w;
      lane_w[lane] += w;
      lane_pw[lane] += f.p(j) * w;
      lane_rx[lane] += d.rx * rho_w;
      lane_ry[lane] += d.ry * rho_w;
    }
  };

  // The solid's acceleration a_w: its motion group's prescribed velocity profile, differentiated.
  KOKKOS_INLINE_FUNCTION void acceleration(const int i, Real& ax, Real& ay) const {
    ax = ay = 0;
    const int g = group(i);
    if (g < 0 || g >= static_cast<int>(motions.extent(0))) return;
    const PrescribedMotion& m = motions(g);
    const Real rate = m.profile_rate(time);
    ax = m.vx * rate;
    ay = m.vy * rate;
  }

  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    if (partners.fluid(i) != 0) return;
    const Real support = kernel.support();
    Sum sum{{static_cast<int>(x.extent(0))}, *this, x(i), y(i), support * support};
    for_each_candidate_range(cells, x(i), y(i), support, sum);
    const Real w = sum_lanes(sum.lane_w);
    const MaterialParams& m = materials(material(i));
    if (!(w > 0)) {
      p(i) = m.background;
      rho(i) = 1 / m.inv_rho0;
      return;
    }
    Real awx, awy;
    acceleration(i, awx, awy);
    const Real hydrostatic =
        (gravity_x - awx) * sum_lanes(sum.lane_rx) + (gravity_y - awy) * sum_lanes(sum.lane_ry);
    Real pw = (sum_lanes(sum.lane_pw) + hydrostatic) / w;
    if (clamp_negative && pw < m.background) pw = m.background;
    p(i) = pw;
    rho(i) = tait_density(m, pw);
  }
};

}  // namespace capsph
