#pragma once
// The execution spaces every backend-dependent test runs on (typed tests). ctest runs each
// test binary once per backend: Serial, OpenMP with 1 and with 2 threads, and Cuda in a CUDA
// build (tests/CMakeLists.txt), selecting the instantiation by its name.
#include "core/execution_spaces.hpp"

#include <Kokkos_Core.hpp>

#include <gtest/gtest.h>

#include <string>
#include <tuple>
#include <type_traits>
#include <utility>

namespace capsph::testing {

// Whether an execution space runs on the host. The host backends run the symmetric row sweeps,
// a GPU the gathers (kernels/forces/force_stage.hpp: sweeps_symmetric_pairs).
template <class ExecSpace>
constexpr bool runs_on_host = std::is_same_v<typename ExecSpace::memory_space, Kokkos::HostSpace>;

// The backend whose results ExecSpace's equal bit for bit, for the tests that compare so:
// Serial for the host backends, which run the same compiled loops in the same order on every
// thread count; ExecSpace itself (a second run) for a GPU, which sums in another order (gather
// loops instead of the sweeps) and whose compiler fuses a * b + c elsewhere than GCC does, so
// that its results differ from Serial's in the last bits but are the same bits run to run
// (docs/cuda.md).
template <class ExecSpace>
using BitwiseReference = std::conditional_t<runs_on_host<ExecSpace>, Kokkos::Serial, ExecSpace>;

namespace detail {
#define CAPSPH_TEST_SPACE_TUPLE(Space) std::tuple<Space>{},
using AllSpaces = decltype(std::tuple_cat(CAPSPH_FOR_EACH_EXECUTION_SPACE(CAPSPH_TEST_SPACE_TUPLE)
                                              std::tuple<>{}));
#undef CAPSPH_TEST_SPACE_TUPLE
template <class... Spaces>
auto host_only(std::tuple<Spaces...>) -> decltype(std::tuple_cat(
    std::conditional_t<runs_on_host<Spaces>, std::tuple<Spaces>, std::tuple<>>{}...));
template <class... Spaces>
::testing::Types<Spaces...> as_types(std::tuple<Spaces...>);
}  // namespace detail

// Every backend of the build.
using Backends = decltype(detail::as_types(std::declval<detail::AllSpaces>()));
// The host backends only: for the symmetric row sweeps, which run on CPU threads only.
using HostBackends = decltype(detail::as_types(
    std::declval<decltype(detail::host_only(std::declval<detail::AllSpaces>()))>()));

struct BackendName {
  template <class ExecSpace>
  static std::string GetName(int) {
    return ExecSpace::name();
  }
};

}  // namespace capsph::testing
