cmake_minimum_required(VERSION 3.25)
project(quadwalk VERSION 0.1.0 LANGUAGES C CXX)

# quadwalk: forceplate processing for quadrupedal walking (Usherwood et al.).
# Every dependency comes from Debian's packages (see scripts/setup.sh); the
# build never downloads anything.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

# Warnings are on for every build (cmake/QuadwalkTargets.cmake); they are errors only where
# asked for: the presets in CMakePresets.json that CI and development use (scripts/test.sh).
option(QUADWALK_WERROR "Treat warnings in quadwalk's own code as errors" OFF)
option(QUADWALK_BUILD_TESTS "Build the test suite" ON)
# The Python module (python/, docs/python.md): built when pybind11 is found. Its libraries are
# then compiled position-independent so they can be linked into the extension.
option(QUADWALK_BUILD_PYTHON "Build the Python module under build/python/ when pybind11 is found"
       ON)
if(QUADWALK_BUILD_PYTHON)
  # Debian's interpreter (numpy, pybind11 and pandas are its packages), also where another
  # python3 comes first on PATH.
  if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3.9 COMPONENTS Interpreter Development.Module)
  if(Python_FOUND)
    set(PYBIND11_FINDPYTHON ON)
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
  if(NOT pybind11_FOUND)
    message(STATUS "quadwalk: pybind11 not found, the Python module is not built")
    set(QUADWALK_BUILD_PYTHON OFF)
  endif()
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvode kinsol nvecserial sunmatrixdense sunlinsoldense)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(yaml-cpp REQUIRED)
include(cmake/QuadwalkStatic.cmake)  # programs link static archives (QUADWALK_STATIC_DEPS)
include(cmake/QuadwalkSundials.cmake)  # quadwalk_sundials: CVODE, KINSOL
include(cmake/QuadwalkHdf5.cmake)  # quadwalk_hdf5
include(cmake/QuadwalkCrypto.cmake)  # quadwalk_crypto: nettle's SHA-256
include(cmake/QuadwalkLibyaml.cmake)  # quadwalk_libyaml: the trial.yaml parser
include(cmake/QuadwalkYamlCpp.cmake)  # quadwalk_yaml_cpp: the configuration files' parser
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)

include(cmake/QuadwalkTargets.cmake)
include(cmake/QuadwalkVersion.cmake)

add_subdirectory(stages)
add_subdirectory(pipeline)
if(QUADWALK_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(QUADWALK_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

option(QUADWALK_BUILD_BENCH "Build the Google Benchmark targets under bench/" OFF)
if(QUADWALK_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
