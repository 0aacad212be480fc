# The synthetic walking-dog generator (docs/stages/simulate.md): pure core
# (limb forces, COM, markers, planner, text) and its YAML adapter.
quadwalk_library(quadwalk_simulate
  SOURCES params.cpp simulate.cpp plan.cpp text.cpp simulate_yaml.cpp
  DEPS quadwalk_common quadwalk_model Eigen3::Eigen fmt::fmt-header-only quadwalk_yaml_cpp)
