# libFuzzer targets for every reader. Two ways in:
#  - a project of its own, built with clang by scripts/fuzz.sh:
#      CC=clang-14 CXX=clang++-14 cmake -S tests/fuzz -B build-fuzz
#  - inside the sanitizer build of the whole project (scripts/sanitize.sh), which is configured
#    with clang, -fsanitize=address,undefined,fuzzer-no-link and -DQUADWALK_BUILD_FUZZ=ON, so
#    one build serves both the sanitized test suite and the fuzz smoke.
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.25)
  project(quadwalk_fuzz LANGUAGES C CXX)

  get_filename_component(QW_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
  # The libraries' include root (quadwalk_library() uses PROJECT_SOURCE_DIR).
  set(PROJECT_SOURCE_DIR ${QW_ROOT})

  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
  endif()
  # clang's warnings differ from GCC's, which the project's -Werror is kept for.
  option(QUADWALK_WERROR "Treat warnings in quadwalk's own code as errors" OFF)

  # Every object is instrumented for coverage and checked by ASan + UBSan; only the fuzz
  # executables link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)

  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
  find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvode kinsol nvecserial sunmatrixdense
               sunlinsoldense)
  find_package(HDF5 REQUIRED COMPONENTS C)
  find_package(yaml-cpp REQUIRED)
  include(${QW_ROOT}/cmake/QuadwalkStatic.cmake)
  include(${QW_ROOT}/cmake/QuadwalkSundials.cmake)
  include(${QW_ROOT}/cmake/QuadwalkHdf5.cmake)
  include(${QW_ROOT}/cmake/QuadwalkCrypto.cmake)
  include(${QW_ROOT}/cmake/QuadwalkLibyaml.cmake)
  include(${QW_ROOT}/cmake/QuadwalkYamlCpp.cmake)
  find_package(CLI11 REQUIRED)
  find_package(fmt REQUIRED)
  find_package(nlohmann_json REQUIRED)

  include(${QW_ROOT}/cmake/QuadwalkTargets.cmake)
  include(${QW_ROOT}/cmake/QuadwalkVersion.cmake)
  add_subdirectory(${QW_ROOT}/stages ${CMAKE_BINARY_DIR}/stages)
  add_subdirectory(${QW_ROOT}/pipeline ${CMAKE_BINARY_DIR}/pipeline)
endif()

function(quadwalk_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  # scripts/fuzz.sh finds every fuzzer in one folder, whichever way it was built.
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzzers)
endfunction()

quadwalk_fuzzer(fuzz_plain_csv quadwalk_load)
quadwalk_fuzzer(fuzz_trial_yaml quadwalk_load)
quadwalk_fuzzer(fuzz_dog_yaml quadwalk_pipeline)
quadwalk_fuzzer(fuzz_c3d quadwalk_load)
quadwalk_fuzzer(fuzz_qtm_tsv quadwalk_load)
quadwalk_fuzzer(fuzz_opensim quadwalk_load)
