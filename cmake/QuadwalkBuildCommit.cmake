# Run at every build (cmake -P; the quadwalk_build_commit target of cmake/QuadwalkVersion.cmake):
# writes OUT, the definition of quadwalk::kBuildCommit, with the commit the source tree ROOT is
# at now, "-dirty" appended when a tracked file differs from it; outside a git checkout the
# commit an sdist recorded in ROOT/BUILD_COMMIT, else "unknown". Taken at build time, not
# configure time: a build directory that is only rebuilt after a `git pull` or an edit must not
# stamp its results with an older commit, since the commit is part of every stage's cache key
# (code_identity in pipeline/lib/trial_runner.cpp).
# OUT is rewritten only when its text changes, so an unchanged tree recompiles nothing.
# With -DPRINT=ON instead of OUT it prints the commit alone: the build backend's sdist records
# it (python/build_backend), so the rule that makes the commit lives only here.
if(NOT ROOT OR (NOT OUT AND NOT PRINT))
  message(FATAL_ERROR
          "QuadwalkBuildCommit.cmake: pass -DROOT=<source tree> and -DOUT=<file> or -DPRINT=ON")
endif()
set(commit "unknown")
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS "${ROOT}/.git")
  execute_process(COMMAND "${GIT_EXECUTABLE}" rev-parse HEAD WORKING_DIRECTORY "${ROOT}"
                  OUTPUT_VARIABLE head OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE rc ERROR_QUIET)
  if(rc EQUAL 0 AND head)
    set(commit "${head}")
    execute_process(COMMAND "${GIT_EXECUTABLE}" status --porcelain --untracked-files=no
                    WORKING_DIRECTORY "${ROOT}"
                    OUTPUT_VARIABLE dirty OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(dirty)
      string(APPEND commit "-dirty")
    endif()
  endif()
elseif(EXISTS "${ROOT}/BUILD_COMMIT")
  # An unpacked sdist: the commit it was made from (python/build_backend writes the file).
  file(STRINGS "${ROOT}/BUILD_COMMIT" recorded LIMIT_COUNT 1 REGEX "^[0-9a-f]+(-dirty)?$")
  if(recorded)
    set(commit "${recorded}")
  endif()
endif()
if(PRINT)
  execute_process(COMMAND "${CMAKE_COMMAND}" -E echo "${commit}")
  return()
endif()
set(text "// Generated at build time by cmake/QuadwalkBuildCommit.cmake: do not edit.
#include \"stages/common/version.hpp\"

namespace quadwalk {
const char* const kBuildCommit = \"${commit}\";
}  // namespace quadwalk
")
set(old "")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUT}" "${text}")
endif()
