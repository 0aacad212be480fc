# One version source: project(VERSION) in the top CMakeLists.txt, reaching the code through
# stages/common/version.hpp (generated into the build tree at configure time), and the commit
# the tree is at when the binary is built (git, when the source is a checkout; "unknown"
# otherwise): stages/common/build_commit.cpp, generated at every build by
# cmake/QuadwalkBuildCommit.cmake and compiled into quadwalk_pipeline
# (QUADWALK_BUILD_COMMIT_SOURCE).
get_filename_component(_qw_root "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)
# The stand-alone fuzz project (tests/fuzz) has no version of its own.
set(QUADWALK_VERSION "${PROJECT_VERSION}")
if(NOT QUADWALK_VERSION)
  set(QUADWALK_VERSION "0.0.0-fuzz")
endif()
configure_file("${_qw_root}/stages/common/version.hpp.in"
               "${PROJECT_BINARY_DIR}/generated/stages/common/version.hpp" @ONLY)

set(QUADWALK_BUILD_COMMIT_SOURCE "${PROJECT_BINARY_DIR}/generated/stages/common/build_commit.cpp")
# A target, not a custom command: it runs at every build; the file changes only with the commit.
add_custom_target(quadwalk_build_commit
  COMMAND "${CMAKE_COMMAND}" "-DROOT=${_qw_root}" "-DOUT=${QUADWALK_BUILD_COMMIT_SOURCE}"
          -P "${_qw_root}/cmake/QuadwalkBuildCommit.cmake"
  BYPRODUCTS "${QUADWALK_BUILD_COMMIT_SOURCE}"
  VERBATIM)
