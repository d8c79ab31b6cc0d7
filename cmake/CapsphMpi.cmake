# MPI for `capsph study` over several processes (src/app/study_ranks.hpp, docs/study.md): only the
# program links it, the library does not. CAPSPH_ENABLE_MPI (default ON where MPI is found, OFF in
# the sanitizer build, whose LeakSanitizer would report OpenMPI's never-freed allocations; that
# build also keeps the build without MPI tested). Without MPI, `capsph --version` says so and a
# study launched by mpirun with more than one process is refused.
if(CAPSPH_SANITIZE)
  set(capsph_mpi_default OFF)
else()
  set(capsph_mpi_default ON)
endif()
option(CAPSPH_ENABLE_MPI "Studies over MPI ranks (mpirun -np N capsph study FILE)" ${capsph_mpi_default})
set(CAPSPH_HAVE_MPI OFF)
if(CAPSPH_ENABLE_MPI)
  find_package(MPI COMPONENTS C)
  if(MPI_C_FOUND)
    set(CAPSPH_HAVE_MPI ON)
    target_link_libraries(capsph PRIVATE MPI::MPI_C)
    target_compile_definitions(capsph PRIVATE CAPSPH_HAVE_MPI=1)
    message(STATUS "capsph: MPI ${MPI_C_VERSION} (${MPIEXEC_EXECUTABLE}) for capsph study")
  else()
    message(STATUS "capsph: no MPI found: `capsph study` runs on one process (apt-get install libopenmpi-dev)")
  endif()
endif()
