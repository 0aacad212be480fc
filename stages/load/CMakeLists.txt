quadwalk_library(quadwalk_load SOURCES csv_table.cpp plain_text.cpp trial_folder.cpp file_cache.cpp plausible.cpp load_h5.cpp
  c3d.cpp c3d_forceplate.cpp c3d_writer.cpp qtm_tsv.cpp opensim.cpp lab_trial.cpp
  DEPS quadwalk_common quadwalk_h5store Eigen3::Eigen yaml-cpp)
# The load stage's declaration (its /raw layout is write_raw/read_raw).
quadwalk_library(quadwalk_load_stage SOURCES load_stage.cpp DEPS quadwalk_load quadwalk_h5store)
