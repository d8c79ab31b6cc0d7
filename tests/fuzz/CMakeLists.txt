# The scene-reader fuzz target (clang only). It lives in the sanitizer build (CAPSPH_SANITIZE:
# ASan + UBSan on every target, cmake/CapsphSanitize.cmake), next to the test suite. libFuzzer's
# coverage instrumentation (-fsanitize=fuzzer-no-link) goes only on the code the target
# exercises, src/scene/*.cpp with the toml11 templates it instantiates:
#   - the reading code in place, in capsph_scene's own objects, which the tests use too (reading
#     a scene is a small part of any test);
#   - the terms (src/scene/*_term.cpp), which also instantiate their pair kernels, as a second
#     copy compiled here and linked ahead of capsph_core: instrumented in place, the CSF kernel
#     ran test_laplace_csf twice as slow under the sanitizers.
# The rest of the library, the tests and the benchmarks stay free of it.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "CAPSPH_ENABLE_FUZZING needs clang (CXX=clang++), not ${CMAKE_CXX_COMPILER_ID}")
endif()
cmake_minimum_required(VERSION 3.18)  # set_source_files_properties(DIRECTORY)
file(GLOB capsph_fuzz_scene_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/scene/*.cpp)
file(GLOB capsph_fuzz_term_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/scene/*_term.cpp)
list(REMOVE_ITEM capsph_fuzz_scene_sources ${capsph_fuzz_term_sources})
set_source_files_properties(${capsph_fuzz_scene_sources} DIRECTORY ${CMAKE_SOURCE_DIR}/src
                            PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
add_executable(fuzz_scene_reader fuzz_scene_reader.cpp ${capsph_fuzz_term_sources})
target_compile_options(fuzz_scene_reader PRIVATE -fsanitize=fuzzer-no-link)
target_link_libraries(fuzz_scene_reader PRIVATE capsph_core)
target_link_options(fuzz_scene_reader PRIVATE -fsanitize=fuzzer)
