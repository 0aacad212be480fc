quadwalk_library(quadwalk_common SOURCES errors.cpp sha256.cpp)

# The HDF5 helpers every stage adapter uses (kept apart so the pure cores
# and their tests do not link HDF5).
quadwalk_library(quadwalk_h5store SOURCES h5store.cpp provenance.cpp
  DEPS quadwalk_common quadwalk_hdf5 Eigen3::Eigen)
