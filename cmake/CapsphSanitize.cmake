# CAPSPH_SANITIZE=ON: AddressSanitizer + UndefinedBehaviorSanitizer on every target of the build
# (library, program, tests, benchmarks, fuzz targets); scripts/sanitize builds so in build-asan.
#   -fsanitize=address,undefined -fno-sanitize-recover=undefined: any UBSan report ends the
#     process with an error (a failing test), as an ASan report does;
#   -fno-omit-frame-pointer and line tables (-gline-tables-only; -g1 with g++): stack traces
#     with file and line (also from ASan's fast unwinder), at a fraction of full -g's compile
#     and link time;
#   -O1 in Debug: -O0 Kokkos code (every View access, functor and lambda an out-of-line call)
#     under the sanitizers ran test_poiseuille 4-5x slower than -O1 (230 s against 47-62 s of CPU;
#     Release: 8 s), which would push the CI suite past its budget, and -O2 was no faster than -O1
#     (the cost is the checks, not the missing optimisations). -O1 keeps the checks: UBSan's are
#     emitted by the front end and survive any -O level, ASan instruments every load and store the
#     optimised code still makes (its documentation asks for -O1 or higher). Other build
#     types keep their own -O level.
# Kokkos and the system libraries stay uninstrumented (ASan intercepts their malloc/free).
if(NOT CAPSPH_SANITIZE)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang|GNU")
  message(FATAL_ERROR "CAPSPH_SANITIZE needs clang or g++, not ${CMAKE_CXX_COMPILER_ID}")
endif()
add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                    -fno-omit-frame-pointer)
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_compile_options(-gline-tables-only)
else()
  add_compile_options(-g1)
endif()
add_link_options(-fsanitize=address,undefined)
if(CMAKE_BUILD_TYPE STREQUAL "Debug")
  # Debug's own -g would bring back the full debug information the line tables replace.
  set(CMAKE_CXX_FLAGS_DEBUG "")
  add_compile_options(-O1)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    # clang does not vectorise at -O1, so every `omp simd` loop would warn "loop not vectorized".
    add_compile_options(-Wno-pass-failed)
  endif()
endif()
message(STATUS "capsph: AddressSanitizer + UndefinedBehaviorSanitizer on every target")
