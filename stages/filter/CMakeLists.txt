# Filter stage: Butterworth design and zero-lag application (pure numerics, no I/O).
quadwalk_library(quadwalk_filter
  SOURCES butterworth.cpp zero_lag.cpp params.cpp filter.cpp
  DEPS quadwalk_common Eigen3::Eigen)
