# The load stage: the reader registry (reader.hpp, registry.cpp), one folder per input format
# under formats/, the shared force-plate module, trial.yaml, and the /raw HDF5 adapter.
quadwalk_library(quadwalk_load SOURCES
  raw.cpp file_cache.cpp plausible.cpp force_plate.cpp registry.cpp trial_folder.cpp
  trial_yaml.cpp lab_files.cpp load_h5.cpp
  formats/plain_text/csv_table.cpp formats/plain_text/plain_text.cpp formats/plain_text/reader.cpp
  formats/c3d/c3d.cpp formats/c3d/c3d_forceplate.cpp formats/c3d/reader.cpp
  formats/qtm_tsv/qtm_tsv.cpp formats/qtm_tsv/reader.cpp
  formats/opensim/opensim.cpp formats/opensim/reader.cpp
  DEPS quadwalk_common quadwalk_h5store Eigen3::Eigen quadwalk_libyaml)
# The load stage's declaration (its /raw layout is write_raw/read_raw).
quadwalk_library(quadwalk_load_stage SOURCES load_stage.cpp DEPS quadwalk_load quadwalk_h5store)
