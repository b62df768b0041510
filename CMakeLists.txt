cmake_minimum_required(VERSION 3.22)
project(abrods VERSION 0.2.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)

option(ABRODS_BUILD_TESTS "Build the test suite" ON)
option(ABRODS_BUILD_PYTHON "Build the Python module (pybind11) when pybind11 is found" ON)
# The Python module links the simulator's static libraries into a shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# Debian's pybind11 and numpy are for Debian's interpreter, not another python3 on PATH.
if(NOT DEFINED PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(PYTHON_EXECUTABLE /usr/bin/python3)
endif()
option(ABRODS_BUILD_SIM "Build the Box2D simulator (theory builds without it)" ON)

# The theory library stands alone: it needs GSL only, never Box2D.
add_subdirectory(theory)

if(ABRODS_BUILD_SIM)
  include(cmake/box2d.cmake)
  include(cmake/gsd.cmake)
  add_subdirectory(src)
  add_subdirectory(bench)
endif()

if(ABRODS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
