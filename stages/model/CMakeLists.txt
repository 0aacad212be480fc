# The stiff-limbed passive 4-bar linkage model (docs/stages/model.md).
quadwalk_library(quadwalk_model
  SOURCES params.cpp linkage.cpp root_find.cpp cvode_segment.cpp step_model.cpp model.cpp
          sweep.cpp limit.cpp
  DEPS quadwalk_common Eigen3::Eigen quadwalk_sundials)
quadwalk_library(quadwalk_model_stage SOURCES model_stage.cpp
  DEPS quadwalk_model quadwalk_energetics quadwalk_com quadwalk_events quadwalk_h5store)
