quadwalk_library(quadwalk_events SOURCES params.cpp contacts.cpp events.cpp
                 DEPS quadwalk_common Eigen3::Eigen)
