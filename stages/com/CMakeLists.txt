# COM integration: pure core, and the stage declaration with its /com layout.
quadwalk_library(quadwalk_com SOURCES com.cpp DEPS quadwalk_common Eigen3::Eigen)
quadwalk_library(quadwalk_com_stage SOURCES com_stage.cpp
  DEPS quadwalk_com quadwalk_events quadwalk_filter quadwalk_load quadwalk_h5store)
