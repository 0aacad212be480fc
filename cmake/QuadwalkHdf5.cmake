# Included after find_package(HDF5 REQUIRED COMPONENTS C CXX) by the project and by the
# stand-alone fuzz project (tests/fuzz), so that both link HDF5 the same way.
# quadwalk_hdf5: HDF5's C and C++ libraries. Debian's static archives are preferred: the shared
# libhdf5 depends on libcurl (for its S3 driver, which quadwalk never uses) and through it on
# ~30 more libraries, all loaded and relocated at every process start although none is used
# (CHANGELOG.md, fix 5). The archives pull in only the objects quadwalk calls.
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
  # For programs only: Debian's libhdf5_cpp.a is not position-independent, so a shared object
  # (the Python module, python/) links the shared libraries instead.
  set(_qw_exe "$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>")
  foreach(_qw_lib ${_qw_hdf5_static} ${HDF5_C_LIBRARY_sz} ${HDF5_C_LIBRARY_z})
    target_link_libraries(quadwalk_hdf5 INTERFACE "$<${_qw_exe}:${_qw_lib}>")
  endforeach()
  target_link_libraries(quadwalk_hdf5 INTERFACE "$<$<NOT:${_qw_exe}>:hdf5::hdf5_cpp>"
                        "$<$<NOT:${_qw_exe}>:hdf5::hdf5>" ${CMAKE_DL_LIBS} m)
else()
  target_link_libraries(quadwalk_hdf5 INTERFACE hdf5::hdf5_cpp hdf5::hdf5)
endif()
