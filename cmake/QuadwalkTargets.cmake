# Helpers so every quadwalk library and test gets the same warnings.
# Third-party headers come in through imported targets (-isystem), so
# -Werror (QUADWALK_WERROR, or CMake's own CMAKE_COMPILE_WARNING_AS_ERROR)
# only applies to the project's own code.

function(quadwalk_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion)
  if(QUADWALK_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# quadwalk_unity(target): the target's sources compiled four at a time as one translation unit
# (CMake's unity build), for every library, test program and the command-line front end. The files
# of one target share heavy headers (Eigen, HDF5, yaml-cpp, googletest, CLI11, nlohmann-json, fmt)
# whose inline code each file would otherwise compile and optimise again: the Release build took
# about 30 % less CPU (docs/performance.md). Numbers do not depend on it (no -ffast-math or FMA
# contraction: inlining across files changes no rounding; the golden test and trials.csv agree
# byte for byte). A name in an anonymous namespace must then be unique within its target.
# QUADWALK_UNITY_BUILD=OFF builds file by file.
option(QUADWALK_UNITY_BUILD "compile each target's sources a few per translation unit" ON)
function(quadwalk_unity target)
  if(QUADWALK_UNITY_BUILD)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 4)
  endif()
endfunction()

# quadwalk_library(name SOURCES ... DEPS ...)
function(quadwalk_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
  target_link_libraries(${name} PUBLIC ${ARG_DEPS})
  if(QUADWALK_BUILD_PYTHON)
    set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)  # the extension
    # -fPIC alone lets any global function be replaced at load time, so the compiler stops
    # inlining and specialising calls between the library's own functions: the CLI, linked
    # from the same archives, ran the study ~40% slower (docs/performance.md). Nothing here is
    # meant to be interposed.
    target_compile_options(${name} PRIVATE -fno-semantic-interposition)
  endif()
  quadwalk_warnings(${name})
  quadwalk_unity(${name})
endfunction()

# The folder whose real_data/ holds lab files that may not be copied into the repository (the
# real-data folder). Tests on it skip, saying so, when it is absent, as in a user's clone.
set(QUADWALK_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "folder holding real_data/")

# quadwalk_test(name SOURCES ... DEPS ... [TEST_FILTER gtest-pattern])
function(quadwalk_test name)
  cmake_parse_arguments(ARG "" "TEST_FILTER" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    QUADWALK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    QUADWALK_SHARED_DIR="${QUADWALK_SHARED_DIR}")
  quadwalk_warnings(${name})
  # The test programs' own code at -O1 in optimised builds: the libraries under test keep the
  # build's optimisation (-O3 in Release), while the googletest-heavy test files, which spend
  # their time in those libraries, compile in about half the time (CI's 20-minute budget).
  target_compile_options(${name} PRIVATE $<$<CONFIG:Release,RelWithDebInfo>:-O1>)
  quadwalk_unity(${name})
  if(NOT ARG_TEST_FILTER)
    set(ARG_TEST_FILTER "*")
  endif()
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_BINARY_DIR} DISCOVERY_TIMEOUT 60
                       TEST_FILTER "${ARG_TEST_FILTER}")
endfunction()
