# One version source: project(VERSION) in the top CMakeLists.txt, and the commit the tree was
# configured from (git, when the source is a checkout; "unknown" otherwise). Both reach the code
# through stages/common/version.hpp, generated into the build tree.
get_filename_component(_qw_root "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)
# The stand-alone fuzz project (tests/fuzz) has no version of its own.
set(QUADWALK_VERSION "${PROJECT_VERSION}")
if(NOT QUADWALK_VERSION)
  set(QUADWALK_VERSION "0.0.0-fuzz")
endif()
find_package(Git QUIET)
set(QUADWALK_BUILD_COMMIT "unknown")
if(GIT_FOUND AND EXISTS "${_qw_root}/.git")
  execute_process(COMMAND "${GIT_EXECUTABLE}" rev-parse HEAD
                  WORKING_DIRECTORY "${_qw_root}"
                  OUTPUT_VARIABLE _qw_commit OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE _qw_rc ERROR_QUIET)
  if(_qw_rc EQUAL 0 AND _qw_commit)
    set(QUADWALK_BUILD_COMMIT "${_qw_commit}")
    execute_process(COMMAND "${GIT_EXECUTABLE}" status --porcelain --untracked-files=no
                    WORKING_DIRECTORY "${_qw_root}"
                    OUTPUT_VARIABLE _qw_dirty OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(_qw_dirty)
      string(APPEND QUADWALK_BUILD_COMMIT "-dirty")
    endif()
  endif()
endif()
configure_file("${_qw_root}/stages/common/version.hpp.in"
               "${PROJECT_BINARY_DIR}/generated/stages/common/version.hpp" @ONLY)
