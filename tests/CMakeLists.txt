# GoogleTest suite. Every binary is registered once per backend: on Serial, on OpenMP with 1 and
# with 2 threads, and on Cuda in a CUDA build; typed tests select their backend by name (the
# .serial entry also runs the tests that take no backend).
find_package(GTest REQUIRED)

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

# The test binaries whose own code instantiates capsph kernels for the device (the others call
# the library's compiled stages, or run on the host). In a CUDA build, the target
# capsph_device_tests builds these alone: the test command's CUDA step compiles them, the library
# and the program, and checks that each holds capsph device code (scripts/build_cuda; the rest
# compile no device code of their own: docs/cuda.md, "Its time budget"). A new test with
# kernels of its own goes here.
set(capsph_tests_with_device_code
    test_cell_list test_csf_operator test_extrapolated_wall_pressure test_momentum_pairs
    test_partner_data test_particle_state test_smooth_interfacial_viscosity test_smoothing_kernels
    test_summation_density)
if(CAPSPH_HAVE_CUDA)
  add_custom_target(capsph_device_tests)
  add_dependencies(capsph_device_tests ${capsph_tests_with_device_code})
  set(device_tests "")
  foreach(name ${capsph_tests_with_device_code})
    string(APPEND device_tests "$<TARGET_FILE:${name}> ${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/${name}.dir\n")
  endforeach()
  # Each line: the binary, and the folder of its own objects (scripts/build_cuda reads them).
  file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/device_tests.txt CONTENT "${device_tests}")
endif()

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
# The output in ParaView itself (tests/cli/paraview_check.py), where Debian's paraview and xvfb
# are installed (not by scripts/setup: they are large): every XDMF reader sees the vectors, the
# fluid-only density range and the field data (about 15 s).
find_program(CAPSPH_PVPYTHON pvpython)
find_program(CAPSPH_XVFB_RUN xvfb-run)
if(CAPSPH_PVPYTHON AND CAPSPH_XVFB_RUN)
  add_test(NAME cli.paraview
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/paraview.sh $<TARGET_FILE:capsph> ${CAPSPH_PVPYTHON}
                   ${CAPSPH_XVFB_RUN} ${CMAKE_CURRENT_BINARY_DIR}/cli_paraview)
  set_tests_properties(cli.paraview PROPERTIES TIMEOUT 300 ENVIRONMENT "OMP_NUM_THREADS=1")
endif()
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
# A study stopped by SIGTERM continues its interrupted runs from their checkpoints, to the
# uninterrupted study's results bit for bit (tests/cli/study_resume.sh).
add_test(NAME cli.study_resume
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/study_resume.sh $<TARGET_FILE:capsph>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_study_resume)
set_tests_properties(cli.study_resume PROPERTIES PROCESSORS 2)
# The study over 2 MPI ranks (tests/cli/study_mpi.sh, docs/study.md): a failing rank reported
# run by run, the study resumed, and the result equal to the single-process study bit for bit
# (about 30 s). Without MPI in the build: the program says so, and refuses a launch of several
# processes instead of running the study twice into one directory.
if(CAPSPH_HAVE_MPI)
  add_test(NAME cli.study_mpi
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/study_mpi.sh ${MPIEXEC_EXECUTABLE}
                   $<TARGET_FILE:capsph> ${CMAKE_CURRENT_BINARY_DIR}/cli_study_mpi)
  set_tests_properties(cli.study_mpi PROPERTIES PROCESSORS 2 TIMEOUT 300)
else()
  add_test(NAME cli.study_without_mpi
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/study_without_mpi.sh $<TARGET_FILE:capsph>
                   ${CMAKE_CURRENT_BINARY_DIR}/cli_study_without_mpi)
endif()
# `capsph choose` against the committed measured table (data/tradeoff_table.toml,
# tests/cli/check_choose.py): its choices are the table's cheapest per bound, an unmeetable
# bound exits 1, the committed table is warned stale where its physics revision is not this
# program's, a copy made fresh by a one-step run is not, stale copies of it (a changed wall model,
# another physics revision) are (about 4 s).
add_test(NAME cli.choose
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_choose.py
                 $<TARGET_FILE:capsph> ${CMAKE_SOURCE_DIR}/data/tradeoff_table.toml
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_choose)
# The study presets are read and planned (every run's scene with its overrides) without running.
foreach(preset quick quick_no_slip paper)
  add_test(NAME cli.study_preset.${preset}
           COMMAND $<TARGET_FILE:capsph> study ${CMAKE_SOURCE_DIR}/cases/study_${preset}.toml
                   --check)
endforeach()
# The layers (docs/architecture.md, scripts/check_layers): no #include and no symbol of a library
# reaches a higher layer (the build checks both too), and the check itself fails on small trees
# and libraries with an upward dependency and passes them without (about 1 s together).
get_property(capsph_layer_libraries GLOBAL PROPERTY CAPSPH_LAYER_LIBRARIES)
add_test(NAME layers.includes COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/check_layers)
add_test(NAME layers.symbols COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/check_layers
                                     --symbols ${capsph_layer_libraries})
add_test(NAME layers.check
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers_test.py
                 ${CMAKE_SOURCE_DIR}/scripts/check_layers ${CMAKE_CXX_COMPILER} ${CMAKE_AR}
                 ${CMAKE_CURRENT_BINARY_DIR}/layers_check)
# The installed CMake package as another project uses it (tests/consumer, cmake/CapsphInstall.cmake):
# `cmake --install` into a temporary prefix, the consumer configured and built against it alone,
# a scene run through capsph::core and compared bit for bit with the installed program's run
# (about 5 s: the consumer is one small file). Not in the sanitizer build, whose library needs
# the sanitizer runtime the consumer does not link.
if(NOT CAPSPH_SANITIZE)
  add_test(NAME consumer.install
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/consumer/consumer_test.sh ${CMAKE_BINARY_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/consumer ${CMAKE_SOURCE_DIR}/cases/hydrostatic_tank.toml
                   time.max_steps=20)
  set_tests_properties(consumer.install PROPERTIES PROCESSORS 2 TIMEOUT 600
                       ENVIRONMENT "OMP_PROC_BIND=false;OMP_NUM_THREADS=1")
endif()
# The extremes suite (docs/extremes.md): substrate speeds 0.0002-200 mm/s, sigma x 10,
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
# Jurin's law end to end (tests/porous/check_jurin.py, docs/porous.md): the 120-degree angle of
# a sessile drop on the case's wall and the capillary depression of cases/jurin_slot.toml at the
# CI's cost (g = 400 m/s^2, 28 ms), two one-thread runs side by side: 28 CPU-s, 101 s on the
# loaded development machine.
add_test(NAME porous.jurin
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/porous/check_jurin.py
                 $<TARGET_FILE:capsph> ${CMAKE_CURRENT_BINARY_DIR}/porous_jurin)
set_tests_properties(porous.jurin PROPERTIES PROCESSORS 2 TIMEOUT 300)
# The C++ layout: every tracked C++ file as .clang-format says (scripts/check_format; about 10 s).
add_test(NAME format.clang_format COMMAND ${CMAKE_SOURCE_DIR}/scripts/check_format)
