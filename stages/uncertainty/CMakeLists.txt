# The uncertainty analysis' pure core: the measurement model, the processing choices, the
# intervals. Its stage declaration lives in pipeline/lib (uncertainty_stage.cpp) because each
# draw re-runs the pipeline's stage chain (docs/stages/uncertainty.md).
quadwalk_library(quadwalk_uncertainty SOURCES uncertainty.cpp params.cpp
  DEPS quadwalk_common quadwalk_filter quadwalk_load Eigen3::Eigen)
