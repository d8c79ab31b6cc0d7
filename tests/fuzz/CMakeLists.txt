# The scene-reader fuzz target (clang only). Every target of this build is instrumented for
# libFuzzer's coverage and built with AddressSanitizer and UndefinedBehaviorSanitizer.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "CAPSPH_ENABLE_FUZZING needs clang (CXX=clang++), not ${CMAKE_CXX_COMPILER_ID}")
endif()
add_executable(fuzz_scene_reader fuzz_scene_reader.cpp)
target_link_libraries(fuzz_scene_reader PRIVATE capsph_core)
target_link_options(fuzz_scene_reader PRIVATE -fsanitize=fuzzer)
