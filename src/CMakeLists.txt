# The engine as layers, one library each (docs/architecture.md). A layer is one directory of src/
# (kernels: the top-level kernels/ directory) and links PUBLIC only layers listed before it, so
# the order below is the one direction dependencies go:
#   core -> state -> neighbours -> kernels -> scene -> output -> analysis -> solver ->
#   calibration -> study -> tradeoff -> app
# capsph_add_layer() refuses (at configure time) a link to a layer that is not below, and
# scripts/check_layers (ctest layers.includes, layers.symbols) refuses an #include of a higher
# layer and an object file that needs a symbol only a higher layer defines. capsph_core links
# every layer: the library as tests, benchmarks and installed consumers use it (capsph::core).
set(CAPSPH_LAYERS core state neighbours kernels scene output analysis solver calibration study
    tradeoff app)

# capsph_add_layer(NAME [DEPENDS layer...] [LINK package-target...]): the library of layer NAME
# from src/NAME/**.cpp, or an INTERFACE library for a header-only layer. Its target is
# capsph_NAME, except the core layer's, capsph_base (capsph_core is the whole library).
function(capsph_layer_target layer out)
  if(layer STREQUAL "core")
    set(${out} capsph_base PARENT_SCOPE)
  else()
    set(${out} capsph_${layer} PARENT_SCOPE)
  endif()
endfunction()
function(capsph_add_layer name)
  cmake_parse_arguments(PARSE_ARGV 1 layer "" "" "DEPENDS;LINK")
  list(FIND CAPSPH_LAYERS ${name} rank)
  capsph_layer_target(${name} target)
  set(below "")
  foreach(dep ${layer_DEPENDS})
    list(FIND CAPSPH_LAYERS ${dep} dep_rank)
    if(dep_rank LESS 0 OR NOT dep_rank LESS rank)
      string(REPLACE ";" " -> " order "${CAPSPH_LAYERS}")
      message(FATAL_ERROR "capsph layer '${name}' may depend only on layers below it "
                          "(${order}), not on '${dep}' (src/CMakeLists.txt)")
    endif()
    capsph_layer_target(${dep} dep_target)
    list(APPEND below ${dep_target})
  endforeach()
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(sources)
    add_library(${target} ${sources})
    target_link_libraries(${target} PUBLIC ${below} ${layer_LINK})
    capsph_set_warnings(${target})
  else()
    add_library(${target} INTERFACE)
    target_link_libraries(${target} INTERFACE ${below} ${layer_LINK})
  endif()
  set_property(GLOBAL APPEND PROPERTY CAPSPH_LAYER_TARGETS ${target})
endfunction()

capsph_add_layer(core LINK Kokkos::kokkos)
target_sources(capsph_base PRIVATE ${CAPSPH_VERSION_CPP})
add_dependencies(capsph_base capsph_version_info)
target_include_directories(capsph_base PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/src>)
target_compile_features(capsph_base PUBLIC cxx_std_17)
capsph_add_layer(state DEPENDS core)
capsph_add_layer(neighbours DEPENDS core state)
# The physics kernels: header-only, in the top-level kernels/ directory, whose headers only the
# layers that link capsph_kernels see.
capsph_add_layer(kernels DEPENDS core neighbours)
target_include_directories(capsph_kernels INTERFACE $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/kernels>)
capsph_add_layer(scene DEPENDS core state neighbours kernels LINK toml11::toml11)
capsph_add_layer(output DEPENDS core state)
# HDF5 as CMake's imported target where it defines one (3.19+), so the installed package
# (cmake/CapsphInstall.cmake) names it rather than this machine's library paths.
if(TARGET hdf5::hdf5)
  target_link_libraries(capsph_output PUBLIC hdf5::hdf5)
else()
  target_link_libraries(capsph_output PUBLIC ${HDF5_C_LIBRARIES})
  target_include_directories(capsph_output SYSTEM PUBLIC ${HDF5_C_INCLUDE_DIRS})
endif()
capsph_add_layer(analysis DEPENDS core state neighbours kernels scene output)
target_link_libraries(capsph_analysis PRIVATE Eigen3::Eigen)
capsph_add_layer(solver DEPENDS core state neighbours kernels scene output analysis)
capsph_add_layer(calibration DEPENDS core state scene output analysis solver)
capsph_add_layer(study DEPENDS core scene output)
target_link_libraries(capsph_study PRIVATE Eigen3::Eigen)
capsph_add_layer(tradeoff DEPENDS scene calibration)

# capsph_core: every layer, the library as one target (exported as capsph::core).
get_property(capsph_layer_targets GLOBAL PROPERTY CAPSPH_LAYER_TARGETS)
add_library(capsph_core INTERFACE)
target_link_libraries(capsph_core INTERFACE ${capsph_layer_targets})
add_library(capsph::core ALIAS capsph_core)

# The layer check in the build (scripts/check_layers): the includes again whenever a source
# changes, the libraries' symbols whenever one is rebuilt; an upward dependency fails the build.
set(capsph_layer_libraries "")
set(capsph_built_layers "")
foreach(layer ${CAPSPH_LAYERS})
  capsph_layer_target(${layer} target)
  if(TARGET ${target})
    get_target_property(type ${target} TYPE)
    if(NOT type STREQUAL "INTERFACE_LIBRARY")
      list(APPEND capsph_layer_libraries "${layer}=$<TARGET_FILE:${target}>")
      list(APPEND capsph_built_layers ${target})
    endif()
  endif()
endforeach()
set_property(GLOBAL PROPERTY CAPSPH_LAYER_LIBRARIES ${capsph_layer_libraries})  # ctest layers.*
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  file(GLOB_RECURSE capsph_layer_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.hpp
       ${CMAKE_SOURCE_DIR}/src/*.cpp ${CMAKE_SOURCE_DIR}/kernels/*.hpp)
  set(capsph_check_layers ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/check_layers
      --root ${CMAKE_SOURCE_DIR})
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/layers_checked.stamp
    COMMAND ${capsph_check_layers}
    COMMAND ${capsph_check_layers} --symbols ${capsph_layer_libraries}
    COMMAND ${CMAKE_COMMAND} -E touch ${CMAKE_BINARY_DIR}/layers_checked.stamp
    DEPENDS ${CMAKE_SOURCE_DIR}/scripts/check_layers ${CMAKE_CURRENT_LIST_FILE}
            ${capsph_layer_sources} ${capsph_built_layers}
    COMMENT "capsph layer check (docs/architecture.md)" VERBATIM)
  add_custom_target(capsph_layer_check ALL DEPENDS ${CMAKE_BINARY_DIR}/layers_checked.stamp)
else()
  message(WARNING "capsph: no python3, so the build does not run the layer check "
                  "(scripts/check_layers)")
endif()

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

# The `capsph` program: the app layer, on top of every other.
file(GLOB capsph_app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
add_executable(capsph ${capsph_app_sources})
target_link_libraries(capsph PRIVATE capsph_core CLI11::CLI11)
capsph_set_warnings(capsph)
set_target_properties(capsph PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# In a CUDA build, scripts/build_cuda lists the sources that include no Kokkos header: they have
# no device code, so the host compiler alone compiles them (nvcc_wrapper --host-only; docs/cuda.md,
# "Its time budget"). A build without the list compiles every file through nvcc.
set(capsph_host_only_list ${CMAKE_BINARY_DIR}/host_only_sources.txt)
if(CAPSPH_HAVE_CUDA AND EXISTS ${capsph_host_only_list})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${capsph_host_only_list})
  file(STRINGS ${capsph_host_only_list} capsph_host_only_sources)
  set_source_files_properties(${capsph_host_only_sources} PROPERTIES COMPILE_OPTIONS --host-only)
endif()
