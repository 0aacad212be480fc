# Filter stage: Butterworth design and zero-lag application (pure numerics, no I/O), and the
# stage declaration with its /filter layout.
quadwalk_library(quadwalk_filter
  SOURCES butterworth.cpp zero_lag.cpp params.cpp filter.cpp
  DEPS quadwalk_common Eigen3::Eigen)
quadwalk_library(quadwalk_filter_stage SOURCES filter_stage.cpp
  DEPS quadwalk_filter quadwalk_load quadwalk_h5store)
