# Footfall events: pure core, and the stage declaration with its /events layout.
quadwalk_library(quadwalk_events SOURCES params.cpp contacts.cpp events.cpp
                 DEPS quadwalk_common Eigen3::Eigen)
quadwalk_library(quadwalk_events_stage SOURCES events_stage.cpp
  DEPS quadwalk_events quadwalk_filter quadwalk_load quadwalk_h5store)
