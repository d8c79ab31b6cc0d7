#pragma once
// The interfacial viscous force in a form smooth in the solid neighbours (docs/walls.md):
//
//   F_l = -2 eta* N_c sum_s w_ls (v_l - v_s) / max(S_l, S_c),   S_l = sum_s w_ls,
//   w_ls = (1 - q)^4 (1 + 4 q), q = r_ls / L0^S < 1 (Wendland C2),
//
// where N_c is the method's per-pair count for a liquid particle in contact with a flat solid
// (one spacing off its first row, averaged over the lattice phase) and S_c the smallest weight sum
// of that particle over the phase. A particle in contact, or closer, takes the method's mean force
// -2 eta* N_c (v_l - v_s)
// with the solids' velocity kernel-averaged, whatever its place along the lattice or its exact
// stand-off; one further off takes a share S_l / S_c of it, falling continuously to zero at
// L0^S. So the force per unit wall length is 2 eta* N_c / L0 times the slip, set by eta* and L0^S
// alone, and the per-pair form's jumps (a partner entering or leaving the cut-off) are gone.
#include "neighbours/pair_traversal.hpp"

#include <cmath>

namespace capsph {

// The Wendland C2 weight of q = r / L0^S (0 for q >= 1).
template <class S>
KOKKOS_FORCEINLINE_FUNCTION S interfacial_weight(const S q) {
  const S t = q < 1 ? 1 - q : S(0), t2 = t * t;
  return t2 * t2 * (1 + 4 * q);
}

// N_c and S_c of a cut-off (in units of L0) for a particle one spacing off a flat solid lattice:
// the count of solid sites within the cut-off averaged over the particle's place along the
// lattice, and the smallest sum of their weights over that place (so that every particle one
// spacing off, or closer, counts as in contact).
struct InterfacialContact {
  double count = 0, weight = 0;
};
inline InterfacialContact interfacial_contact(const double cutoff_in_spacings) {
  const double R = cutoff_in_spacings;
  InterfacialContact c;
  // A row at distance z holds, on average over the phase, as many sites within R as its chord is
  // long: 2 sqrt(R^2 - z^2).
  for (double z = 1; z < R; z += 1) c.count += 2 * std::sqrt(R * R - z * z);
  constexpr int phases = 64;  // over half a spacing: the lattice is symmetric about phase 1/2
  const int reach = static_cast<int>(R) + 2;
  c.weight = 1e300;
  for (int f = 0; f <= phases; ++f) {
    const double phase = 0.5 * f / phases;
    double weight = 0;
    for (int row = 0; row < reach; ++row)
      for (int k = -reach; k <= reach; ++k) {
        const double dx = k + phase, dz = 1.0 + row;
        weight += interfacial_weight(std::sqrt(dx * dx + dz * dz) / R);
      }
    c.weight = std::fmin(c.weight, weight);
  }
  return c;
}

// A pair term of neighbours/pair_traversal.hpp, gathered by fluid particles over the solids: the
// weight and the weighted relative velocity, normalised per particle when gathered.
template <class MemorySpace>
struct SmoothInterfacialViscosity {
  using S = Real;
  static constexpr int width = 3;
  static constexpr bool zero_beyond_cutoff = true;  // the weight is
  using RealView = Kokkos::View<Real*, MemorySpace>;

  RealView x, y, vx, vy, mass, ax, ay;
  Real eta, cut;
  Real contact_count, contact_weight;  // N_c and S_c (interfacial_contact)

  KOKKOS_INLINE_FUNCTION Real cutoff() const { return cut; }

  struct Own {
    Real xi, yi, vxi, vyi;
  };
  KOKKOS_INLINE_FUNCTION Own own(const int i) const { return {x(i), y(i), vx(i), vy(i)}; }

  KOKKOS_FORCEINLINE_FUNCTION void pair(const Own& o, const PairIndex j, const Separation<S>& d,
                                        S (&to_i)[3], S (&to_j)[3]) const {
    const S w = interfacial_weight(math::sqrt(d.r2) / cut);
    to_i[0] = w;
    to_i[1] = w * (o.vxi - vx(j));
    to_i[2] = w * (o.vyi - vy(j));
    to_j[0] = to_j[1] = to_j[2] = 0;  // solids feel nothing
  }
  KOKKOS_INLINE_FUNCTION void gathered(const int i, const Own&, const Real (&sum)[3]) const {
    if (!(sum[0] > 0)) return;
    const Real norm = sum[0] > contact_weight ? sum[0] : contact_weight;
    const Real factor = -2 * eta * contact_count / (norm * mass(i));
    ax(i) += factor * sum[1];
    ay(i) += factor * sum[2];
  }
};

}  // namespace capsph
