#pragma once
// Every difference between Kokkos 3.4 and 4.x that capsph relies on lives in this header.
//  - math functions: Kokkos::Experimental:: in 3.4, Kokkos:: in 4.x
//  - initialisation settings: InitArguments in 3.4, InitializationSettings in 4.x
#include <Kokkos_Core.hpp>

#include <cmath>
#include <string>

namespace capsph {

namespace math {
#if KOKKOS_VERSION >= 40000
namespace kokkos_math = ::Kokkos;
#else
namespace kokkos_math = ::Kokkos::Experimental;
#endif
using kokkos_math::acos;
using kokkos_math::atan2;
using kokkos_math::cos;
using kokkos_math::exp;
using kokkos_math::fabs;
using kokkos_math::floor;
using kokkos_math::fmax;
using kokkos_math::fmin;
using kokkos_math::hypot;
using kokkos_math::pow;
using kokkos_math::remainder;
using kokkos_math::sin;
using kokkos_math::sqrt;

KOKKOS_INLINE_FUNCTION constexpr double infinity() { return HUGE_VAL; }

// Integer min/max usable in kernels (std::min/max are host-only under CUDA).
KOKKOS_INLINE_FUNCTION int imin(int a, int b) { return a < b ? a : b; }
KOKKOS_INLINE_FUNCTION int imax(int a, int b) { return a > b ? a : b; }
}  // namespace math

namespace compat {

// Initialises Kokkos with a thread count (<= 0: Kokkos' default, e.g. OMP_NUM_THREADS).
inline void initialize_kokkos(int num_threads) {
#if KOKKOS_VERSION >= 40000
  Kokkos::InitializationSettings settings;
  if (num_threads > 0) settings.set_num_threads(num_threads);
  Kokkos::initialize(settings);
#else
  Kokkos::InitArguments arguments;
  arguments.num_threads = num_threads > 0 ? num_threads : -1;
  Kokkos::initialize(arguments);
#endif
}

// Number of threads (host backends) an execution space instance runs with.
template <class ExecSpace>
int concurrency() {
  return static_cast<int>(ExecSpace().concurrency());
}

inline std::string kokkos_version_string() {
  const int v = KOKKOS_VERSION;
  return std::to_string(v / 10000) + "." + std::to_string(v / 100 % 100) + "." +
         std::to_string(v % 100);
}

}  // namespace compat
}  // namespace capsph
