# capsph_core: the engine library (state, neighbour search, physics kernels, solver, I/O).
# Every .cpp under src/ except the program's own sources (src/app).
file(GLOB_RECURSE capsph_core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER capsph_core_sources EXCLUDE REGEX "/src/app/")
add_library(capsph_core ${capsph_core_sources} ${CAPSPH_VERSION_CPP})
add_dependencies(capsph_core capsph_version_info)
add_library(capsph::core ALIAS capsph_core)
target_include_directories(capsph_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/src>
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/kernels>)
target_link_libraries(capsph_core PUBLIC Kokkos::kokkos toml11::toml11 Eigen3::Eigen)
# HDF5 as CMake's imported target where it defines one (3.19+), so the installed package
# (cmake/CapsphInstall.cmake) names it rather than this machine's library paths.
if(TARGET hdf5::hdf5)
  target_link_libraries(capsph_core PUBLIC hdf5::hdf5)
else()
  target_link_libraries(capsph_core PUBLIC ${HDF5_C_LIBRARIES})
  target_include_directories(capsph_core SYSTEM PUBLIC ${HDF5_C_INCLUDE_DIRS})
endif()
target_compile_features(capsph_core PUBLIC cxx_std_17)
capsph_set_warnings(capsph_core)
# Eigen's AVX-512 reductions (used where -march=native has AVX-512) trip GCC 12's
# -Wmaybe-uninitialized inside GCC's own intrinsics headers: a false positive in code that is not
# ours, silenced for the three files that use Eigen only.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(analysis/circle_fit.cpp analysis/contact_angle.cpp
                              study/least_squares_line.cpp PROPERTIES
                              COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
string(TOUPPER "${CMAKE_BUILD_TYPE}" capsph_build_type)
# A CUDA build also names the toolkit and the GPU architecture it compiled for (docs/cuda.md).
set(capsph_device_description "")
if(CAPSPH_HAVE_CUDA)
  set(capsph_device_description " CUDA ${CUDAToolkit_VERSION} ${Kokkos_ARCH}")
endif()
set_source_files_properties(core/build_info.cpp PROPERTIES COMPILE_DEFINITIONS
  "CAPSPH_BUILD_DESCRIPTION=\"${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} ${CMAKE_BUILD_TYPE} ${CMAKE_CXX_FLAGS_${capsph_build_type}} ${CAPSPH_ARCH_FLAGS}${capsph_device_description}\"")

# The `capsph` program.
file(GLOB capsph_app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
add_executable(capsph ${capsph_app_sources})
target_link_libraries(capsph PRIVATE capsph_core CLI11::CLI11)
capsph_set_warnings(capsph)
set_target_properties(capsph PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
