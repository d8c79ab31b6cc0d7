#pragma once
// Where a force pair term's sums go (neighbours/pair_traversal.hpp): the accelerations ax, ay.
// A particle's own share arrives whole (add: from a gather's gathered() or a sweep's swept()),
// the partner's share of each pair of a sweep block arrives per lane (give, under the block's
// mask). Written once here for every term that adds to the accelerations. Declared as a term's
// last member, it takes the state's ax, ay as the last two values of the term's initialiser.
#include "core/types.hpp"
#include "neighbours/pair_traversal.hpp"

namespace capsph {

template <class MemorySpace, class S>
struct AccelerationSink {
  Kokkos::View<Real*, MemorySpace> ax, ay;

  KOKKOS_INLINE_FUNCTION void add(const int i, const Real (&sum)[2]) const {
    ax(i) += sum[0];
    ay(i) += sum[1];
  }
  KOKKOS_FORCEINLINE_FUNCTION void give(const PairIndex j, const S (&share)[2],
                                        const bool inside) const {
    Real &ax_j = ax(j), &ay_j = ay(j);  // the addresses unconditionally: masked stores
    if (inside) {
      ax_j += Real(share[0]);
      ay_j += Real(share[1]);
    }
  }
};

}  // namespace capsph
