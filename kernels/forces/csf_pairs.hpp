#pragma once
// The continuum surface force (Brackbill, Kothe & Zemach 1992) for one liquid with a free
// surface (docs/csf.md): the pair terms of its two passes over the fluid pairs and the
// per-particle steps between and after them.
//
//   colour gradient   n_i = sum_j V_j grad_i W_ij,  V_j = m_j / rho0_j  (points into the liquid)
//   smoothed          nbar_i = sum_j V_j n_j W_ij / sum_j V_j W_ij  (i itself included)
//   unit normal       nhat_i = nbar_i / |nbar_i| where |nbar_i| h >= threshold, else none
//   curvature         kappa_i = -D_i / T_i,  D_i = sum_j V_j (nhat_j - nhat_i) . grad_i W_ij,
//                     T_i = sum_j V_j W_ij, both over the particles that have a normal (i itself
//                     included in T_i)
//   at the edge       kappa_s,i = kappa_i / (1 + kappa_i d_i), d_i the depth below the edge
//   acceleration      a_i += 2 sigma kappa_s,i n_i / rho0_i
//
// T_i is the kernel-deficiency correction (Morris 2000): near a surface only the band of
// particles with normals takes part in D_i, and T_i is the share of the support they fill. The
// normals are taken from the smoothed gradient: the raw one turns from particle to particle along
// a lattice's steps, and its curvature scatters by the order of 1/R on a disc of 18 L0, and
// grows without bound where a surface row separates (docs/csf.md). The factor 2 gives the liquid
// the whole jump of the colour: the particles sample its smoothed profile from 1 down to 1/2 at
// the edge (a half plane fills half a kernel), the half that a second phase would carry is
// missing in vacuum. The curvature of the level line through a particle d below the edge is
// that of the edge's line at that depth (1/(R - d) on a disc); the Laplace jump is set by the
// edge's, so kappa is carried there (without it sigma comes out 4 % high at R = 18 L0). Solids
// do not take part (the term refuses them).
#include "eos/material_params.hpp"
#include "neighbours/pair_traversal.hpp"

namespace capsph {

// The term's per-particle cache, in the state's current (cell) order; recomputed at every force
// evaluation, so a reorder needs no permutation of it.
template <class MemorySpace>
struct CsfField {
  using View = Kokkos::View<Real*, MemorySpace>;
  View volume;       // V_i = m_i / rho0_i (m^2)
  View nx, ny;       // colour gradient n_i (1/m)
  View sx, sy, sw;   // the smoothing sums: sum_j V_j W_ij n_j (1/m) and sum_j V_j W_ij
  View ux, uy;       // unit normal, (0, 0) where none
  View has_normal;   // 1 or 0
  View divergence;   // D_i (1/m)
  View band_weight;  // T_i
  View curvature;    // kappa_i (1/m), 0 where no normal

  std::size_t size() const { return volume.extent(0); }
};

template <class MemorySpace>
CsfField<MemorySpace> allocate_csf_field(const std::size_t n) {
  using View = Kokkos::View<Real*, MemorySpace>;
  return {View("capsph::csf_volume", n),      View("capsph::csf_nx", n),
          View("capsph::csf_ny", n),          View("capsph::csf_sx", n),
          View("capsph::csf_sy", n),          View("capsph::csf_sw", n),
          View("capsph::csf_ux", n),          View("capsph::csf_uy", n),
          View("capsph::csf_has_normal", n),  View("capsph::csf_divergence", n),
          View("capsph::csf_band_weight", n), View("capsph::csf_curvature", n)};
}

// How a CSF pair term adds up (neighbours/pair_traversal.hpp): its `width` sums go to `width`
// views of the cache, i's in gathered() and swept(), j's share in given() under the sweep's mask.
template <class MemorySpace, class S, int width>
struct CsfPairSums {
  Kokkos::View<Real*, MemorySpace> out[width];

  template <class Own>
  KOKKOS_INLINE_FUNCTION void gathered(const int i, const Own&, const Real (&sum)[width]) const {
    swept(i, sum);
  }
  KOKKOS_FORCEINLINE_FUNCTION void given(const PairIndex j, const S (&share)[width],
                                         const bool inside) const {
    Real* at[width];
    for (int c = 0; c < width; ++c) at[c] = &out[c](j);  // unconditionally: masked stores
    if (inside)
      for (int c = 0; c < width; ++c) *at[c] += Real(share[c]);
  }
  KOKKOS_INLINE_FUNCTION void swept(const int i, const Real (&sum)[width]) const {
    for (int c = 0; c < width; ++c) out[c](i) += sum[c];
  }
};

// What the three passes share: the kernel, the positions and the cache they read, and where
// their sums go. Every pass is a pair term over the fluid pairs within the kernel's support.
template <class Kernel, class MemorySpace, class PairArithmetic, int sum_width>
struct CsfPass : CsfPairSums<MemorySpace, PairArithmetic, sum_width> {
  using S = PairArithmetic;
  static constexpr int width = sum_width;
  static constexpr bool zero_beyond_cutoff = true;  // W and grad W are
  using RealView = Kokkos::View<Real*, MemorySpace>;

  Kernel kernel;
  RealView x, y;
  CsfField<MemorySpace> f;

  CsfPass(const Kernel& k, const RealView& x_, const RealView& y_, const CsfField<MemorySpace>& f_,
          const RealView (&out_)[sum_width])
      : kernel(k), x(x_), y(y_), f(f_) {
    for (int c = 0; c < sum_width; ++c) this->out[c] = out_[c];
  }

  KOKKOS_INLINE_FUNCTION Real cutoff() const { return kernel.support(); }
};

// Before the first pass: V_i, and the sums zeroed.
template <class MemorySpace>
struct CsfStart {
  CsfField<MemorySpace> f;
  Kokkos::View<const Real*, MemorySpace> mass;
  Kokkos::View<const int*, MemorySpace> material;
  MaterialTable<MemorySpace> materials;
  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    f.volume(i) = mass(i) * materials(material(i)).inv_rho0;
    f.nx(i) = f.ny(i) = f.divergence(i) = 0;
  }
};

// First pass: n_i = sum_j V_j grad_i W_ij; j takes V_i grad_j W_ji = -V_i grad_i W_ij.
template <class Kernel, class MemorySpace, class PairArithmetic = Real>
struct ColourGradientPairs : CsfPass<Kernel, MemorySpace, PairArithmetic, 2> {
  using Pass = CsfPass<Kernel, MemorySpace, PairArithmetic, 2>;
  using Pass::f, Pass::kernel, Pass::x, Pass::y;
  using typename Pass::RealView, typename Pass::S;
  ColourGradientPairs(const Kernel& k, const RealView& x_, const RealView& y_,
                      const CsfField<MemorySpace>& f_)
      : Pass(k, x_, y_, f_, {f_.nx, f_.ny}) {}

  struct Own {
    Real xi, yi;
    S v_i;
  };
  KOKKOS_INLINE_FUNCTION Own own(const int i) const { return {x(i), y(i), S(f.volume(i))}; }

  KOKKOS_FORCEINLINE_FUNCTION void pair(const Own& o, const PairIndex j, const Separation<S>& d,
                                        S (&to_i)[2], S (&to_j)[2]) const {
    const S gf = kernel.gradient_factor_sq(d.r2);
    const S gx = d.rx * gf, gy = d.ry * gf, vj = S(f.volume(j));
    to_i[0] = vj * gx;
    to_i[1] = vj * gy;
    to_j[0] = -o.v_i * gx;
    to_j[1] = -o.v_i * gy;
  }
};

// After the first pass: the smoothing sums start from i's own term V_i W(0) (n_i, 1).
template <class MemorySpace>
struct CsfSmoothingStart {
  CsfField<MemorySpace> f;
  Real self_value;  // W(0)
  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    const Real w = f.volume(i) * self_value;
    f.sx(i) = w * f.nx(i);
    f.sy(i) = w * f.ny(i);
    f.sw(i) = w;
  }
};

// Second pass: the Shepard smoothing of the gradient, V_j W_ij (n_j, 1) to i, V_i W_ij (n_i, 1)
// to j.
template <class Kernel, class MemorySpace, class PairArithmetic = Real>
struct GradientSmoothingPairs : CsfPass<Kernel, MemorySpace, PairArithmetic, 3> {
  using Pass = CsfPass<Kernel, MemorySpace, PairArithmetic, 3>;
  using Pass::f, Pass::kernel, Pass::x, Pass::y;
  using typename Pass::RealView, typename Pass::S;
  GradientSmoothingPairs(const Kernel& k, const RealView& x_, const RealView& y_,
                         const CsfField<MemorySpace>& f_)
      : Pass(k, x_, y_, f_, {f_.sx, f_.sy, f_.sw}) {}

  struct Own {
    Real xi, yi;
    S vnx, vny, v;  // V_i n_i, V_i
  };
  KOKKOS_INLINE_FUNCTION Own own(const int i) const {
    const Real v = f.volume(i);
    return {x(i), y(i), S(v * f.nx(i)), S(v * f.ny(i)), S(v)};
  }

  KOKKOS_FORCEINLINE_FUNCTION void pair(const Own& o, const PairIndex j, const Separation<S>& d,
                                        S (&to_i)[3], S (&to_j)[3]) const {
    const S w = kernel.value_sq(d.r2), vw = S(f.volume(j)) * w;
    to_i[0] = vw * S(f.nx(j));
    to_i[1] = vw * S(f.ny(j));
    to_i[2] = vw;
    to_j[0] = o.vnx * w;
    to_j[1] = o.vny * w;
    to_j[2] = o.v * w;
  }
};

// Between the passes: the unit normal where |nbar_i| h >= threshold (the interior's is noise),
// and the curvature's weight T_i from i's own term.
template <class MemorySpace>
struct CsfUnitNormal {
  CsfField<MemorySpace> f;
  Real threshold_over_h;  // threshold / h: the smallest |nbar| with a normal (1/m)
  Real self_value;        // W(0)
  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    const Real bx = f.sx(i) / f.sw(i), by = f.sy(i) / f.sw(i);  // sw >= V_i W(0) > 0
    const Real m = math::sqrt(bx * bx + by * by);
    const bool has = m >= threshold_over_h && m > 0;
    const Real inv = has ? 1 / m : Real(0);
    f.ux(i) = bx * inv;
    f.uy(i) = by * inv;
    f.has_normal(i) = has ? Real(1) : Real(0);
    f.band_weight(i) = has ? f.volume(i) * self_value : Real(0);
  }
};

// Third pass, over the pairs where both have a normal: D_i and T_i (header). The divergence
// share is symmetric: (nhat_i - nhat_j) . grad_j W_ji = (nhat_j - nhat_i) . grad_i W_ij.
template <class Kernel, class MemorySpace, class PairArithmetic = Real>
struct CurvaturePairs : CsfPass<Kernel, MemorySpace, PairArithmetic, 2> {
  using Pass = CsfPass<Kernel, MemorySpace, PairArithmetic, 2>;
  using Pass::f, Pass::kernel, Pass::x, Pass::y;
  using typename Pass::RealView, typename Pass::S;
  CurvaturePairs(const Kernel& k, const RealView& x_, const RealView& y_,
                 const CsfField<MemorySpace>& f_)
      : Pass(k, x_, y_, f_, {f_.divergence, f_.band_weight}) {}

  struct Own {
    Real xi, yi;
    S ux, uy, has, v_i;
  };
  KOKKOS_INLINE_FUNCTION Own own(const int i) const {
    return {x(i), y(i), S(f.ux(i)), S(f.uy(i)), S(f.has_normal(i)), S(f.volume(i))};
  }

  KOKKOS_FORCEINLINE_FUNCTION void pair(const Own& o, const PairIndex j, const Separation<S>& d,
                                        S (&to_i)[2], S (&to_j)[2]) const {
    const S both = o.has * S(f.has_normal(j));
    const S div = ((S(f.ux(j)) - o.ux) * d.rx + (S(f.uy(j)) - o.uy) * d.ry) *
                  kernel.gradient_factor_sq(d.r2) * both;
    const S w = kernel.value_sq(d.r2) * both;
    const S vj = S(f.volume(j));
    to_i[0] = vj * div;
    to_i[1] = vj * w;
    to_j[0] = o.v_i * div;
    to_j[1] = o.v_i * w;
  }
};

// After the passes: kappa_i = -D_i / T_i, the curvature of the colour's level line through i,
// taken to the edge (where the colour is 1/2) along the normal, kappa_s = kappa / (1 + kappa d_i),
// and a_i += 2 sigma kappa_s n_i / rho0_i (header). The depth d_i below the edge is where a flat
// surface of the Gaussian kernel has this |n_i|: |n| h = exp(-d^2/h^2) / sqrt(pi) (docs/csf.md).
template <class MemorySpace>
struct CsfAcceleration {
  CsfField<MemorySpace> f;
  Kokkos::View<const Real*, MemorySpace> mass;
  Kokkos::View<Real*, MemorySpace> ax, ay;
  Real sigma, h;
  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    const Real t = f.band_weight(i);
    const bool has = f.has_normal(i) > 0 && t > 0;
    const Real kappa = has ? -f.divergence(i) / t : Real(0);
    f.curvature(i) = kappa;
    const Real q = Real(1.7724538509055160) * h * math::sqrt(f.nx(i) * f.nx(i) + f.ny(i) * f.ny(i));
    // ln q as (q^e - 1) / e (e = 1e-6: relative error e |ln q| / 2 < 3e-6 for the q >= 3e-3 of
    // the band, rounding 1e-10): src/core/kokkos_compat.hpp has no log.
    const Real log_q = (math::pow(q, Real(1e-6)) - 1) * Real(1e6);
    const Real depth = q > 0 && q < 1 ? h * math::sqrt(-log_q) : Real(0);
    // A level line past the centre of curvature (1 + kappa d <= 0) cannot be carried to the
    // edge; the bound keeps the factor finite there (at most 2).
    const Real kappa_s = kappa / math::fmax(1 + kappa * depth, Real(0.5));
    // V_i / m_i = 1 / rho0_i: the force 2 sigma kappa_s n per unit volume, on the volume V_i.
    const Real c = 2 * sigma * kappa_s * f.volume(i) / mass(i);
    ax(i) += c * f.nx(i);
    ay(i) += c * f.ny(i);
  }
};

}  // namespace capsph
