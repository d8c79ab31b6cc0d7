# Installation and the CMake package: `cmake --install BUILD --prefix PREFIX` gives
#   PREFIX/bin/capsph                         the program
#   PREFIX/lib/libcapsph_<layer>.a            the library, one archive per layer
#   PREFIX/include/capsph/...                 the headers of src/ and kernels/, as the sources
#                                             include them ("solver/run_driver.hpp")
#   PREFIX/lib/cmake/capsph/                  capsphConfig.cmake: find_package(capsph) gives
#                                             the targets as capsph::<name>
#   PREFIX/share/capsph/{scripts,cases,data}  what the program finds next to itself (below)
# A consumer: find_package(capsph REQUIRED) and target_link_libraries(app PRIVATE capsph::core);
# tests/consumer is one, built against an install by ctest (consumer.install).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The exported targets: capsph_<name> is exported as capsph::<name>. capsph::core is the whole
# library; the layers it links (src/CMakeLists.txt, docs/architecture.md) are exported too, as
# capsph::base (src/core), capsph::state, ..., capsph::tradeoff, for a consumer that needs only
# the lower layers.
get_property(capsph_layer_targets GLOBAL PROPERTY CAPSPH_LAYER_TARGETS)
set(CAPSPH_EXPORTED_TARGETS
  capsph_core
  ${capsph_layer_targets}
  capsph   # the program, as capsph::capsph (its path: $<TARGET_FILE:capsph::capsph>)
)

foreach(target ${CAPSPH_EXPORTED_TARGETS})
  string(REGEX REPLACE "^capsph_" "" export_name ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name})
endforeach()
set(CAPSPH_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/capsph)
install(TARGETS ${CAPSPH_EXPORTED_TARGETS} EXPORT capsphTargets
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/capsph)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/ ${PROJECT_SOURCE_DIR}/kernels/
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/capsph
        FILES_MATCHING PATTERN "*.hpp" PATTERN "app" EXCLUDE)
install(EXPORT capsphTargets NAMESPACE capsph:: DESTINATION ${CAPSPH_INSTALL_CMAKEDIR})

# The dependencies a consumer of the library needs, found again by capsphConfig.cmake, with the
# directories this build used as hints (Kokkos is often a private install: build/_deps).
set(CAPSPH_KOKKOS_HINT "${Kokkos_DIR}")
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/capsphConfig.cmake.in
  ${CMAKE_BINARY_DIR}/capsphConfig.cmake INSTALL_DESTINATION ${CAPSPH_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/capsphConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/capsphConfig.cmake ${CMAKE_BINARY_DIR}/capsphConfigVersion.cmake
        DESTINATION ${CAPSPH_INSTALL_CMAKEDIR})

# Files the program finds next to itself (src/app/share_path.hpp): in an install under
# PREFIX/share/capsph, in the build tree under BUILD/share/capsph (links to the sources, so an
# edited script is used without a rebuild).
set(CAPSPH_SHARED_DIRS scripts cases data)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scripts/ DESTINATION ${CMAKE_INSTALL_DATADIR}/capsph/scripts
        FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE PATTERN "cmake" EXCLUDE)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/cases/ DESTINATION ${CMAKE_INSTALL_DATADIR}/capsph/cases)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/capsph/data)
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/capsph)
foreach(dir ${CAPSPH_SHARED_DIRS})
  if(NOT EXISTS ${CMAKE_BINARY_DIR}/share/capsph/${dir})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${dir} ${CMAKE_BINARY_DIR}/share/capsph/${dir} SYMBOLIC)
  endif()
endforeach()
