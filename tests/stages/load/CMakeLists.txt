# Test support: a small C3D writer for synthetic files (tests/support/c3d_writer.hpp).
quadwalk_library(quadwalk_test_c3d_writer SOURCES ${PROJECT_SOURCE_DIR}/tests/support/c3d_writer.cpp
  DEPS quadwalk_load)

quadwalk_test(test_load SOURCES test_csv_table.cpp test_plain_text.cpp test_trial_folder.cpp
  test_load_h5.cpp test_registry.cpp
  DEPS quadwalk_load quadwalk_test_c3d_writer)
quadwalk_test(test_load_formats SOURCES test_c3d.cpp test_c3d_steps.cpp test_c3d_forceplate.cpp
  test_force_plate.cpp test_lab_trial.cpp test_reader_policies.cpp
  DEPS quadwalk_load quadwalk_load_stage quadwalk_test_c3d_writer)
