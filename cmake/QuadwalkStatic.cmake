# Included first by the project and by the stand-alone fuzz project (tests/fuzz), so that both
# link the dependencies the same way.
#
# Programs link Debian's static archives of the C and C++ libraries that ship one (HDF5, SUNDIALS,
# yaml-cpp, libyaml, szip, zlib), and build/quadwalk links libstdc++ statically too. A shared
# library is mapped and relocated at every process start, and quadwalk starts once per command
# (and once per Slurm array task); CHANGELOG.md (session 16) has what this saves. The archives
# hold only the objects quadwalk calls. Shared objects (the Python module, python/) link the
# shared libraries: Debian's archives are not position-independent.
option(QUADWALK_STATIC_DEPS
       "Link programs against the static archives of HDF5, SUNDIALS, yaml-cpp, libyaml, szip and zlib where installed, and build/quadwalk against libstdc++ statically"
       ON)

# True for the target being linked when it is a program, in a target's link interface.
set(QUADWALK_IS_PROGRAM "$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>")

# quadwalk_prefer_static(<name> ARCHIVES <file.a>... SHARED <target or library>...
#                        [INCLUDES <dir>...])
# An interface target <name>: programs link ARCHIVES (in that order, each after those it
# depends on), everything else SHARED. When QUADWALK_STATIC_DEPS is OFF or an archive is
# missing, everything links SHARED. Every consumer gets INCLUDES and the include directories of
# the SHARED imported targets (which bring their own only where they are linked).
function(quadwalk_prefer_static name)
  cmake_parse_arguments(A "" "" "ARCHIVES;SHARED;INCLUDES" ${ARGN})
  add_library(${name} INTERFACE)
  if(A_INCLUDES)
    target_include_directories(${name} SYSTEM INTERFACE ${A_INCLUDES})
  endif()
  foreach(_s IN LISTS A_SHARED)
    if(TARGET ${_s})
      target_include_directories(${name} SYSTEM INTERFACE
                                 "$<TARGET_PROPERTY:${_s},INTERFACE_INCLUDE_DIRECTORIES>")
    endif()
  endforeach()
  set(_static ${QUADWALK_STATIC_DEPS})
  foreach(_a IN LISTS A_ARCHIVES)
    if(NOT _a OR NOT EXISTS "${_a}")
      set(_static OFF)
    endif()
  endforeach()
  if(_static)
    foreach(_a IN LISTS A_ARCHIVES)
      target_link_libraries(${name} INTERFACE "$<${QUADWALK_IS_PROGRAM}:${_a}>")
    endforeach()
    foreach(_s IN LISTS A_SHARED)
      target_link_libraries(${name} INTERFACE "$<$<NOT:${QUADWALK_IS_PROGRAM}>:${_s}>")
    endforeach()
    message(STATUS "quadwalk: ${name}: programs link the static archives")
  else()
    target_link_libraries(${name} INTERFACE ${A_SHARED})
    message(STATUS "quadwalk: ${name}: shared libraries")
  endif()
endfunction()

# The archive beside a library CMake found (lib/x86_64-linux-gnu/libz.so -> libz.a), or empty.
function(quadwalk_archive_of var library)
  set(${var} "" PARENT_SCOPE)
  if(library)
    get_filename_component(_dir "${library}" DIRECTORY)
    get_filename_component(_base "${library}" NAME_WE)
    if(EXISTS "${_dir}/${_base}.a")
      set(${var} "${_dir}/${_base}.a" PARENT_SCOPE)
    endif()
  endif()
endfunction()

# The targets' library file, for quadwalk_archive_of.
function(quadwalk_imported_location var target)
  set(_loc "")
  foreach(_p IMPORTED_LOCATION_RELEASE IMPORTED_LOCATION_NONE IMPORTED_LOCATION
          IMPORTED_LOCATION_NOCONFIG)
    if(NOT _loc)
      get_target_property(_loc ${target} ${_p})
    endif()
  endforeach()
  set(${var} "${_loc}" PARENT_SCOPE)
endfunction()

# build/quadwalk: libstdc++ and libgcc's unwinder linked in. Not under a sanitizer, whose
# runtime must see the program's allocations through the shared libstdc++.
# Records in the global property QUADWALK_SELF_CONTAINED_PROGRAM whether it did (the test
# tests/pipeline/static_link.sh then checks the program's shared libraries).
function(quadwalk_static_runtime target)
  set(_on OFF)
  get_directory_property(_options COMPILE_OPTIONS)  # tests/fuzz sets its sanitizers here
  if(QUADWALK_STATIC_DEPS AND NOT "${CMAKE_CXX_FLAGS};${_options}" MATCHES "-fsanitize"
     AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_link_options(${target} PRIVATE -static-libstdc++ -static-libgcc)
    set(_on ON)
  endif()
  set_property(GLOBAL PROPERTY QUADWALK_SELF_CONTAINED_PROGRAM ${_on})
endfunction()
