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
  # -O2: fmt 9 + GCC 12 at -O3 raises a false -Wstringop-overflow (notes/dependencies.md).
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(QUADWALK_WERROR "Treat warnings in quadwalk's own code as errors" ON)
option(QUADWALK_BUILD_TESTS "Build the test suite" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvode kinsol nvecserial sunmatrixdense sunlinsoldense)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
# quadwalk_hdf5: HDF5's C and C++ libraries. Debian's static archives are preferred: the shared
# libhdf5 depends on libcurl (for its S3 driver, which quadwalk never uses) and through it on
# ~30 more libraries, whose loading and relocation took ~17 ms of every process start
# (docs/performance.md). The archives pull in only the objects quadwalk calls.
option(QUADWALK_STATIC_HDF5 "Link Debian's static HDF5 archives when they are installed" ON)
add_library(quadwalk_hdf5 INTERFACE)
set(_qw_hdf5_static "")
if(QUADWALK_STATIC_HDF5)
  get_filename_component(_qw_hdf5_dir "${HDF5_C_LIBRARY_hdf5}" DIRECTORY)
  if(EXISTS "${_qw_hdf5_dir}/libhdf5.a" AND EXISTS "${_qw_hdf5_dir}/libhdf5_cpp.a")
    set(_qw_hdf5_static "${_qw_hdf5_dir}/libhdf5_cpp.a" "${_qw_hdf5_dir}/libhdf5.a")
  endif()
endif()
if(_qw_hdf5_static)
  message(STATUS "quadwalk: HDF5 linked statically (${_qw_hdf5_static})")
  target_include_directories(quadwalk_hdf5 SYSTEM INTERFACE ${HDF5_INCLUDE_DIRS})
  target_compile_definitions(quadwalk_hdf5 INTERFACE ${HDF5_DEFINITIONS})
  target_link_libraries(quadwalk_hdf5 INTERFACE ${_qw_hdf5_static} ${HDF5_C_LIBRARY_sz}
                        ${HDF5_C_LIBRARY_z} ${CMAKE_DL_LIBS} m)
else()
  target_link_libraries(quadwalk_hdf5 INTERFACE hdf5::hdf5_cpp hdf5::hdf5)
endif()
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)

include(cmake/QuadwalkTargets.cmake)

add_subdirectory(stages)
add_subdirectory(pipeline)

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
