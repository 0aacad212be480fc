# Errors, hashing and the stage declaration types (stage.hpp, param_field.hpp, subject.hpp:
# header-only, no HDF5).
quadwalk_library(quadwalk_common SOURCES errors.cpp sha256.cpp DEPS quadwalk_crypto)

# The HDF5 helpers every stage's layout uses (h5store, h5layout, stage_builder, provenance),
# kept apart so the pure cores and their tests do not link HDF5.
quadwalk_library(quadwalk_h5store SOURCES h5store.cpp provenance.cpp
  DEPS quadwalk_common quadwalk_hdf5 Eigen3::Eigen)
