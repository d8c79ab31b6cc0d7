#pragma once
// Where a force pair term's sums go (neighbours/pair_traversal.hpp): the accelerations ax, ay.
// A term whose sums are accelerations derives from AccelerationSink, which holds ax, ay and gives
// the traversals their three deliveries: a particle's own share arrives whole (gathered() after
// a gather, swept() after a sweep), the partner's share of each pair of a sweep block per lane
// (given(), under the block's mask). Written once here for every such term. As the term's base it
// takes the state's ax, ay as the first, braced value of the term's initialiser:
//   CohesionPairs<...>{{s.ax, s.ay}, shape, strength, ...}.
#include "core/types.hpp"
#include "neighbours/pair_traversal.hpp"

namespace capsph {

template <class MemorySpace, class S>
struct AccelerationSink {
  Kokkos::View<Real*, MemorySpace> ax, ay;

  // gathered() adds itself rather than calling swept(): one call level more, and GCC 12 stopped
  // inlining the wall gathers' walks into their parallel loops.
  template <class Own>
  KOKKOS_INLINE_FUNCTION void gathered(const int i, const Own&, const Real (&sum)[2]) const {
    ax(i) += sum[0];
    ay(i) += sum[1];
  }
  KOKKOS_INLINE_FUNCTION void swept(const int i, const Real (&sum)[2]) const {
    ax(i) += sum[0];
    ay(i) += sum[1];
  }
  KOKKOS_FORCEINLINE_FUNCTION void given(const PairIndex j, const S (&share)[2],
                                         const bool inside) const {
    Real &ax_j = ax(j), &ay_j = ay(j);  // the addresses unconditionally: masked stores
    if (inside) {
      ax_j += Real(share[0]);
      ay_j += Real(share[1]);
    }
  }
};

}  // namespace capsph
