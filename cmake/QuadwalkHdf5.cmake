# Included after find_package(HDF5 REQUIRED COMPONENTS C) and cmake/QuadwalkStatic.cmake by the
# project and by the stand-alone fuzz project (tests/fuzz), so that both link HDF5 the same way.
# quadwalk_hdf5: HDF5's C library (stages/common/h5store.hpp says why not the C++ one). The
# shared libhdf5 depends on libcurl (for its S3 driver, which quadwalk never uses) and through it
# on ~30 more libraries, so programs link the archives (QUADWALK_STATIC_DEPS, CHANGELOG.md fix
# 5), with szip's and zlib's.
get_filename_component(_qw_hdf5_dir "${HDF5_C_LIBRARY_hdf5}" DIRECTORY)
quadwalk_archive_of(_qw_sz "${HDF5_C_LIBRARY_sz}")
quadwalk_archive_of(_qw_z "${HDF5_C_LIBRARY_z}")
find_library(QUADWALK_AEC_ARCHIVE NAMES libaec.a)  # szip's archive needs libaec's
quadwalk_prefer_static(quadwalk_hdf5
  ARCHIVES "${_qw_hdf5_dir}/libhdf5.a" "${_qw_sz}" "${QUADWALK_AEC_ARCHIVE}" "${_qw_z}"
  SHARED hdf5::hdf5
  INCLUDES ${HDF5_INCLUDE_DIRS})
target_compile_definitions(quadwalk_hdf5 INTERFACE ${HDF5_DEFINITIONS})
target_link_libraries(quadwalk_hdf5 INTERFACE ${CMAKE_DL_LIBS} m)
