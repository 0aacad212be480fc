quadwalk_test(test_load SOURCES test_csv_table.cpp test_plain_text.cpp test_trial_folder.cpp
  DEPS quadwalk_load)
quadwalk_test(test_load_formats SOURCES test_c3d.cpp test_c3d_forceplate.cpp test_lab_trial.cpp
  DEPS quadwalk_load)
