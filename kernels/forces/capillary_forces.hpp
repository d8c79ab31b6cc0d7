#pragma once
// Forces on fluid particles beyond the SPH sums: the pairwise inter-particle force (surface
// tension and wettability), Monaghan-Kajtar repulsive walls and the interfacial viscous force
// (physics.md sections 3-5). Each is a compile-time policy with a null version, so a scene pays
// only for the terms it enables; the functor walks one neighbour stencil with the largest
// cut-off in use and adds its accelerations to (ax, ay). Solids feel nothing.
#include "forces/pair_force_shapes.hpp"
#include "forces/partner_data.hpp"
#include "neighbours/pair_loop.hpp"

namespace capsph {

// What a policy sees of one pair (i fluid, j any, j != i, r < the largest cut-off), in the pair
// arithmetic S (double, or float in mixed and float precision). Policies compute without
// branches and multiply their result by their own range test, so the pair loop vectorises;
// divisions by r are guarded (r = 0: two particles on one spot) so a masked-out pair never
// makes an infinity that the mask would turn into NaN.
template <class S>
struct CapillaryPair {
  LaneIndex<S> j;
  S solid_j;  // 1 if j is a solid particle, else 0 (a number, not a bool: GCC 12 vectorises
              // the loop only when its masks are numbers)
  S rx, ry, r2, r;  // r_ij = x_i - x_j
  S vx, vy;         // v_i - v_j
  S m_i, m_j;
  LaneIndex<S> mat_i, mat_j;
};

struct NoPairForce {
  KOKKOS_INLINE_FUNCTION Real cutoff() const { return 0; }
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION void add(const CapillaryPair<S>&, S&, S&) const {}
};

// F_ij = s_ab shape(r) e_ij on i, for fluid-fluid and fluid-solid pairs alike.
template <class Shape, class MemorySpace>
struct PairwiseForce {
  Shape shape;
  Kokkos::View<const Real*, MemorySpace> strength;  // num_materials^2
  int num_materials;
  KOKKOS_INLINE_FUNCTION Real cutoff() const { return shape.range(); }
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION void add(const CapillaryPair<S>& p, S& ax, S& ay) const {
    const S acts = one_if<S>((p.r < S(shape.range())) & (p.r > 0));
    const S f = acts * S(strength(p.mat_i * num_materials + p.mat_j)) * shape.value(p.r) /
                ((p.r + one_if<S>(p.r == 0)) * p.m_i);
    ax += f * p.rx;
    ay += f * p.ry;
  }
};

struct NoWallForce {
  KOKKOS_INLINE_FUNCTION Real cutoff() const { return 0; }
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION void add(const CapillaryPair<S>&, S&, S&) const {}
};

// Monaghan & Kajtar (2009): f = (K/beta) (r / |r|^2) Phi(q) 2 m_k/(m_a + m_k), q = |r|/h < 2,
// Phi(q) = (1.77/32)(1 + 5q/2 + 2q^2)(2 - q)^5.
struct MonaghanKajtarWall {
  Real k_over_beta, h;
  KOKKOS_INLINE_FUNCTION Real cutoff() const { return 2 * h; }
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION void add(const CapillaryPair<S>& p, S& ax, S& ay) const {
    const S q = p.r / S(h);
    const S acts = p.solid_j * one_if<S>((p.r > 0) & (q < 2));
    const S t = 2 - q, t2 = t * t;
    const S phi = S(1.77 / 32) * (1 + S(2.5) * q + 2 * q * q) * t2 * t2 * t;
    const S f = acts * S(k_over_beta) * phi * 2 * p.m_j /
                ((p.m_i + p.m_j) * (p.r2 + one_if<S>(p.r2 == 0)));
    ax += f * p.rx;
    ay += f * p.ry;
  }
};

struct NoInterfacialViscosity {
  KOKKOS_INLINE_FUNCTION Real cutoff() const { return 0; }
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION void add(const CapillaryPair<S>&, S&, S&) const {}
};

// The paper's interfacial viscous force: F_l = -2 eta* (v_l - v_s) per liquid-solid pair within
// the cut-off L0^S, with the solid's prescribed velocity.
struct InterfacialViscousForce {
  Real eta, cut;
  KOKKOS_INLINE_FUNCTION Real cutoff() const { return cut; }
  template <class S>
  KOKKOS_FORCEINLINE_FUNCTION void add(const CapillaryPair<S>& p, S& ax, S& ay) const {
    const S f = p.solid_j * one_if<S>(p.r <= S(cut)) * (S(-2 * eta) / p.m_i);
    ax += f * p.vx;
    ay += f * p.vy;
  }
};

// S: the arithmetic of the pair sums (double, or float in mixed and float precision).
template <class Pair, class Wall, class Interfacial, class MemorySpace, class S = Real>
struct CapillaryForces {
  Pair pair;
  Wall wall;
  Interfacial interfacial;
  CellListView<MemorySpace> cells;
  PartnerData<MemorySpace> partners;  // fluid flag and material id as Reals (partner_data.hpp)
  Kokkos::View<const Real*, MemorySpace> x, y, vx, vy, mass;
  Kokkos::View<Real*, MemorySpace> ax, ay;

  KOKKOS_INLINE_FUNCTION Real cutoff() const {
    return math::fmax(pair.cutoff(), math::fmax(wall.cutoff(), interfacial.cutoff()));
  }

  // Sums the candidate runs, one accumulator pair per vector lane (pair_loop.hpp); the state is
  // in the list's cell order.
  struct Sum : LaneWalk<Sum> {
    using Index = LaneIndex<S>;  // no 32-bit data in the double loop: one AVX-512 vector
    const CapillaryForces& f;
    Index i;
    Real xi, yi, vxi, vyi;
    S cutoff2, m_i;
    Index mat_i;
    S lane_ax[simd_lanes] = {}, lane_ay[simd_lanes] = {};

    KOKKOS_FORCEINLINE_FUNCTION void term(const Index j, const int lane, const bool valid) {
      const Separation<S> d = separation<S>(*this, xi, yi, f.x, f.y, j);
      const S counts = one_if<S>(valid & (d.r2 < cutoff2) & (j != i));
      const CapillaryPair<S> p{j,
                               S(1) - S(f.partners.fluid(j)),
                               d.rx,
                               d.ry,
                               d.r2,
                               math::sqrt(d.r2),
                               S(vxi - f.vx(j)),
                               S(vyi - f.vy(j)),
                               m_i,
                               S(f.mass(j)),
                               mat_i,
                               static_cast<Index>(f.partners.material(j))};
      S pair_ax = 0, pair_ay = 0;
      f.pair.add(p, pair_ax, pair_ay);
      f.wall.add(p, pair_ax, pair_ay);
      f.interfacial.add(p, pair_ax, pair_ay);
      lane_ax[lane] += counts * pair_ax;
      lane_ay[lane] += counts * pair_ay;
    }
  };

  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    if (partners.fluid(i) == 0) return;
    const Real c = cutoff();
    Sum sum{{static_cast<int>(x.extent(0))}, *this, i, x(i), y(i), vx(i), vy(i), S(c * c),
            S(mass(i)), static_cast<typename Sum::Index>(partners.material(i))};
    for_each_candidate_range(cells, x(i), y(i), c, sum);
    ax(i) += sum_lanes(sum.lane_ax);
    ay(i) += sum_lanes(sum.lane_ay);
  }
};

}  // namespace capsph
