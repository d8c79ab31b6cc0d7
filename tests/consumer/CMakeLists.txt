# A project outside capsph's build that uses an installed capsph through its CMake package
# (cmake/CapsphInstall.cmake). tests/consumer/consumer_test.sh configures it against a fresh
# install, builds it, and runs a scene through the library.
cmake_minimum_required(VERSION 3.16)
project(capsph_consumer LANGUAGES C CXX)  # C: CMake's FindHDF5, through capsph's dependencies

find_package(capsph 0.1 REQUIRED)

add_executable(run_scene_with_capsph run_scene_with_capsph.cpp)
target_link_libraries(run_scene_with_capsph PRIVATE capsph::core)
