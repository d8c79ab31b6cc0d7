#pragma once
// The Kokkos execution spaces capsph compiles its solver for, listed once: every explicit
// instantiation (Simulation, the force stages, the calibrations) and every run-time choice
// of a backend (capsph run, calibrate, the tests) goes through this list, so a new backend is
// a few lines here and in core/backend.cpp.
#include "core/backend.hpp"

#include <Kokkos_Core.hpp>

#include <stdexcept>
#include <type_traits>

// CAPSPH_FOR_EACH_EXECUTION_SPACE(M) expands to M(Space) for every execution space of this
// build (Kokkos::Serial, Kokkos::OpenMP, Kokkos::Cuda, as Kokkos has them), e.g.
//   #define CAPSPH_INSTANTIATE(Space) template class Simulation<Space>;
//   CAPSPH_FOR_EACH_EXECUTION_SPACE(CAPSPH_INSTANTIATE)
#ifdef KOKKOS_ENABLE_SERIAL
#define CAPSPH_ON_SERIAL(M) M(Kokkos::Serial)
#else
#define CAPSPH_ON_SERIAL(M)
#endif
#ifdef KOKKOS_ENABLE_OPENMP
#define CAPSPH_ON_OPENMP(M) M(Kokkos::OpenMP)
#else
#define CAPSPH_ON_OPENMP(M)
#endif
#ifdef KOKKOS_ENABLE_CUDA
#define CAPSPH_ON_CUDA(M) M(Kokkos::Cuda)
#else
#define CAPSPH_ON_CUDA(M)
#endif
#define CAPSPH_FOR_EACH_EXECUTION_SPACE(M) CAPSPH_ON_SERIAL(M) CAPSPH_ON_OPENMP(M) CAPSPH_ON_CUDA(M)

namespace capsph {

// A backend's execution space as a type (with_execution_space passes one to its function).
template <class ExecSpace>
struct ExecutionSpaceTag {
  using type = ExecSpace;
};

// Calls f(ExecutionSpaceTag<Space>{}) for the execution space of `backend` and returns what it
// returns; throws std::invalid_argument when this build does not have the backend.
template <class F>
decltype(auto) with_execution_space(const Backend backend, F&& f) {
  switch (backend) {
#ifdef KOKKOS_ENABLE_CUDA
    case Backend::cuda:
      return f(ExecutionSpaceTag<Kokkos::Cuda>{});
#endif
#ifdef KOKKOS_ENABLE_OPENMP
    case Backend::openmp:
      return f(ExecutionSpaceTag<Kokkos::OpenMP>{});
#endif
#ifdef KOKKOS_ENABLE_SERIAL
    case Backend::serial:
      return f(ExecutionSpaceTag<Kokkos::Serial>{});
#endif
    default:
      break;
  }
  throw std::invalid_argument("backend " + backend_name(backend) +
                              " is not in this build (it has " + available_backends_text() + ")");
}

// The backend an execution space belongs to.
template <class ExecSpace>
constexpr Backend backend_of() {
#ifdef KOKKOS_ENABLE_CUDA
  if constexpr (std::is_same_v<ExecSpace, Kokkos::Cuda>) return Backend::cuda;
#endif
#ifdef KOKKOS_ENABLE_OPENMP
  if constexpr (std::is_same_v<ExecSpace, Kokkos::OpenMP>) return Backend::openmp;
#endif
  return Backend::serial;
}

}  // namespace capsph
