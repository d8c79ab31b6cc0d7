# The scene-reader fuzz target (clang only). It lives in the sanitizer build (CAPSPH_SANITIZE:
# ASan + UBSan on every target, cmake/CapsphSanitize.cmake), next to the test suite. libFuzzer's
# coverage instrumentation (-fsanitize=fuzzer-no-link) goes only on the code the target exercises:
# the scene reader, src/scene/*.cpp with the toml11 templates it instantiates, compiled a second
# time here and linked ahead of capsph_core so these copies are the ones used. The library, the
# tests and the benchmarks stay free of it (trace-cmp on every comparison in the Kokkos kernels
# would only slow the sanitizer test suite down).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "CAPSPH_ENABLE_FUZZING needs clang (CXX=clang++), not ${CMAKE_CXX_COMPILER_ID}")
endif()
file(GLOB capsph_fuzz_scene_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/scene/*.cpp)
add_executable(fuzz_scene_reader fuzz_scene_reader.cpp ${capsph_fuzz_scene_sources})
target_compile_options(fuzz_scene_reader PRIVATE -fsanitize=fuzzer-no-link)
target_link_libraries(fuzz_scene_reader PRIVATE capsph_core)
target_link_options(fuzz_scene_reader PRIVATE -fsanitize=fuzzer)
