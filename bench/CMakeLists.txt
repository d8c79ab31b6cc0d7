# Google Benchmark programs, one per concept (bench_<name>.cpp), sharing a main that initialises
# Kokkos and the lattice set-up (bench_main.cpp, lattice_setup.cpp). They run on the default
# execution space (OpenMP, threads from OMP_NUM_THREADS); bench/README.md has the figures and the
# commands behind them.
find_package(benchmark REQUIRED)

add_library(capsph_bench_support OBJECT bench_main.cpp lattice_setup.cpp)
target_link_libraries(capsph_bench_support PUBLIC capsph_core benchmark::benchmark)
capsph_set_warnings(capsph_bench_support)

# capsph_add_benchmark(name): builds bench_<name> and registers a short ctest smoke run
# (bench_smoke.<name>: the N = 1000 cases, ~10 ms each) so the program keeps building and running;
# its JSON output feeds the table script's smoke run below.
function(capsph_add_benchmark name)
  set(json ${CMAKE_CURRENT_BINARY_DIR}/smoke_${name}.json)
  set(capsph_bench_smoke_json ${capsph_bench_smoke_json} ${json} PARENT_SCOPE)
  add_executable(bench_${name} bench_${name}.cpp $<TARGET_OBJECTS:capsph_bench_support>)
  target_link_libraries(bench_${name} PRIVATE capsph_core benchmark::benchmark)
  capsph_set_warnings(bench_${name})
  # Debian's benchmark 1.7.1 takes --benchmark_min_time as a plain number of seconds.
  add_test(NAME bench_smoke.${name}
           COMMAND bench_${name} --benchmark_filter=/1000/ --benchmark_min_time=0.01
                   --benchmark_out=${json} --benchmark_out_format=json)
  set_tests_properties(bench_smoke.${name} PROPERTIES
    ENVIRONMENT "OMP_NUM_THREADS=2;OMP_PROC_BIND=false" PROCESSORS 2 TIMEOUT 120
    FIXTURES_SETUP bench_smoke_json)
endfunction()

capsph_add_benchmark(neighbours)   # CellList::build and CellList::reorder
capsph_add_benchmark(density)      # one summation-density pass
capsph_add_benchmark(forces)       # fluid forces and each capillary term, one pass each
capsph_add_benchmark(integration)  # leapfrog kick and drift passes
capsph_add_benchmark(step)         # one Simulation::step of the dam break sized to N
target_compile_definitions(bench_step PRIVATE CAPSPH_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")

# The whole-run driver (20 steps of each case on 1 thread, ~4 s) and the table script over every
# smoke run's JSON, so both keep working.
list(APPEND capsph_bench_smoke_json ${CMAKE_CURRENT_BINARY_DIR}/smoke_run_cases.json)
add_test(NAME bench_smoke.run_cases
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_cases.sh --smoke
                 ${CMAKE_CURRENT_BINARY_DIR}/smoke_run_cases.json)
set_tests_properties(bench_smoke.run_cases PROPERTIES
  ENVIRONMENT "CAPSPH=$<TARGET_FILE:capsph>" PROCESSORS 1 TIMEOUT 120
  FIXTURES_SETUP bench_smoke_json)
add_test(NAME bench_smoke.bench_table
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/bench_table.py
                 ${capsph_bench_smoke_json})
set_tests_properties(bench_smoke.bench_table PROPERTIES FIXTURES_REQUIRED bench_smoke_json)

# The speed-accuracy driver (scripts/tradeoff_study/sweep.py, docs/tradeoff.md) in its smoke mode: one tiny run
# per reference problem plus a precision row, then its JSON, CSV, Markdown table and Pareto PNG are
# read back and checked (every row parsed, with a status; measured rows with a value and the
# program's version). A few seconds; the full sweep (~20 CPU minutes) is run on demand.
add_test(NAME bench_smoke.tradeoff
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/tradeoff_study/sweep.py --smoke
                 --capsph $<TARGET_FILE:capsph> --out ${CMAKE_CURRENT_BINARY_DIR}/tradeoff_smoke)
set_tests_properties(bench_smoke.tradeoff PROPERTIES PROCESSORS 1 TIMEOUT 60)
