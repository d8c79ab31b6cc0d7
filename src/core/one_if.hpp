#pragma once
// one_if<S>(condition): 1 where the condition holds, else 0, in the pair arithmetic S, for the
// vectorised pair loops' range tests. A select rather than S(condition): S(a & b) converts
// through a 32-bit int (bool & bool is an int), and GCC sizes a vectorised loop by its narrowest
// type, so one such conversion halves a double block's vector width (neighbours/pair_loop.hpp).
#include "core/kokkos_compat.hpp"

namespace capsph {

template <class S>
KOKKOS_FORCEINLINE_FUNCTION S one_if(const bool condition) {
  return condition ? S(1) : S(0);
}

}  // namespace capsph
