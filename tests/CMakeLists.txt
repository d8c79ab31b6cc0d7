# GoogleTest suite. Every binary is registered once per backend: on Serial, on OpenMP with 1 and
# with 2 threads, and on Cuda in a CUDA build; typed tests select their backend by name (the
# .serial entry also runs the tests that take no backend).
find_package(GTest REQUIRED)

# The CUDA build compiles the tests' host code at -O1 (this directory only) to fit the test
# command's time budget (docs/cuda.md, "The CUDA build in the test command"); their device code
# keeps nvcc's full optimisation, and the library and the program keep the build type's flags.
if(CAPSPH_HAVE_CUDA)
  string(REGEX REPLACE "-O[23]" "-O1" CMAKE_CXX_FLAGS_RELEASE "${CMAKE_CXX_FLAGS_RELEASE}")
endif()

add_library(capsph_test_main OBJECT support/test_main.cpp)
target_link_libraries(capsph_test_main PUBLIC capsph_core GTest::gtest)

function(capsph_add_test name)
  add_executable(${name} ${ARGN} $<TARGET_OBJECTS:capsph_test_main>)
  target_link_libraries(${name} PRIVATE capsph_core GTest::gtest)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  capsph_set_warnings(${name})
  set(env "OMP_PROC_BIND=false")
  add_test(NAME ${name}.serial COMMAND ${name} --gtest_filter=-*/OpenMP.*:*/Cuda.*)
  set_tests_properties(${name}.serial PROPERTIES ENVIRONMENT "${env};OMP_NUM_THREADS=1")
  if(CAPSPH_HAVE_OPENMP)
    foreach(threads 1 2)
      add_test(NAME ${name}.openmp${threads} COMMAND ${name} --gtest_filter=*/OpenMP.*)
      set_tests_properties(${name}.openmp${threads} PROPERTIES
        ENVIRONMENT "${env};OMP_NUM_THREADS=${threads}" PROCESSORS ${threads})
    endforeach()
  endif()
  if(CAPSPH_HAVE_CUDA)
    add_test(NAME ${name}.cuda COMMAND ${name} --gtest_filter=*/Cuda.*)
  endif()
endfunction()

# One binary per tests/<area>/test_*.cpp, so adding a test file needs no edit here.
file(GLOB capsph_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/test_*.cpp)
list(FILTER capsph_test_sources EXCLUDE REGEX "/support/")
foreach(source ${capsph_test_sources})
  get_filename_component(name ${source} NAME_WE)
  capsph_add_test(${name} ${source})
endforeach()

# The capsph program end to end: every case for a few steps (its output checked as ParaView
# would read it) and the malformed-scene corpus (exit code 2, the file named, no output).
file(GLOB capsph_cases CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/cases/*.toml)
list(FILTER capsph_cases EXCLUDE REGEX "/study_[^/]*\\.toml$")  # study files, not scenes
foreach(scene ${capsph_cases})
  get_filename_component(case ${scene} NAME_WE)
  add_test(NAME cli.run.${case}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_case.sh $<TARGET_FILE:capsph> ${scene}
                   ${CMAKE_CURRENT_BINARY_DIR}/cli_output/${case} --set time.max_steps=20)
  set_tests_properties(cli.run.${case} PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1")
endforeach()
# Reliability (docs/reliability.md): SIGINT / SIGTERM at random moments, restarts equal to the
# uninterrupted run bit for bit, refused restarts; a diverging run keeps its last good snapshot.
add_test(NAME cli.interrupt_restart
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/interrupt_restart.sh $<TARGET_FILE:capsph>
                 ${CMAKE_SOURCE_DIR}/cases/dam_break.toml ${CMAKE_CURRENT_BINARY_DIR}/cli_interrupt
                 --set discretisation.spacing=0.03 "domain.min=[-0.2, -0.2]"
                 "domain.max=[4.2, 5.0]" time.end=0.15)
add_test(NAME cli.diverge
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/diverge.sh $<TARGET_FILE:capsph>
                 ${CMAKE_SOURCE_DIR}/cases/dam_break.toml ${CMAKE_CURRENT_BINARY_DIR}/cli_diverge
                 --set discretisation.spacing=0.05 "domain.min=[-0.2, -0.2]"
                 "domain.max=[4.2, 5.0]" time.dt=0.01)
set_tests_properties(cli.interrupt_restart cli.diverge PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1")
set_tests_properties(cli.interrupt_restart PROPERTIES TIMEOUT 180)
# The build's backends: --backends, --version, a run on each, an unknown one refused.
add_test(NAME cli.backends
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/backends.sh $<TARGET_FILE:capsph>
                 ${CMAKE_SOURCE_DIR}/cases/default.toml ${CMAKE_CURRENT_BINARY_DIR}/cli_backends)
set_tests_properties(cli.backends PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1")
add_test(NAME cli.bad_input
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input.sh $<TARGET_FILE:capsph>
                 ${CMAKE_CURRENT_SOURCE_DIR}/scene/malformed ${CMAKE_CURRENT_BINARY_DIR}/cli_bad)
add_test(NAME cli.calibrate
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/calibrate.sh $<TARGET_FILE:capsph>
                 ${CMAKE_SOURCE_DIR}/cases/laplace_drop.toml ${CMAKE_CURRENT_BINARY_DIR}/cli_calibrate)
set_tests_properties(cli.calibrate PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2" PROCESSORS 2)
# The study runner end to end on a 120-particle tube (tests/study/smoke_study.toml): tables,
# fits and figures written, a second call reuses every run, a bad study file exits 2.
add_test(NAME cli.study
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/study_smoke.sh $<TARGET_FILE:capsph>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_study)
set_tests_properties(cli.study PROPERTIES PROCESSORS 2)
# Both study presets are read and planned (every run's scene with its overrides) without running.
foreach(preset quick paper)
  add_test(NAME cli.study_preset.${preset}
           COMMAND $<TARGET_FILE:capsph> study ${CMAKE_SOURCE_DIR}/cases/study_${preset}.toml
                   --check)
endforeach()
# The extremes suite (issue 7, docs/extremes.md): substrate speeds 0.0002-200 mm/s, sigma x 10,
# c at 10 and 3 V_max, a fixed dt at 1x and 2x the stable limit, a single particle, a block one
# particle thick; each runs stably with its accuracy checked or stops with the right diagnosis,
# and no output file holds a NaN. Two lanes of one-thread runs (CAPSPH_EXTREMES_JOBS).
add_test(NAME extremes
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/extremes/run_extremes.sh $<TARGET_FILE:capsph>
                 ${CMAKE_CURRENT_BINARY_DIR}/extremes)
set_tests_properties(extremes PROPERTIES PROCESSORS 2 TIMEOUT 300)
# The wall the liquid touches (docs/walls.md): the quick tube's first fluid row after a 3 ms
# relaxation on the extrapolated wall (stand-off, spacing, row gaps, nothing inside a wall) and
# the repulsive model's collapsed skin, which the same measure must catch; both run records must
# state the wall physics that ran.
add_test(NAME walls.near_wall
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/walls/near_wall.sh $<TARGET_FILE:capsph>
                 ${CMAKE_CURRENT_BINARY_DIR}/walls_near_wall)
set_tests_properties(walls.near_wall PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1")
