quadwalk_library(quadwalk_load SOURCES csv_table.cpp plain_text.cpp trial_folder.cpp
  DEPS quadwalk_common Eigen3::Eigen yaml-cpp)
