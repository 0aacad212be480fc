# tests of the events stage
quadwalk_test(test_events
  SOURCES synthetic_gait.cpp
          test_contacts.cpp
          test_gait_accuracy.cpp
          test_direction.cpp
          test_gaps.cpp
          test_phase_window.cpp
          test_selection.cpp
          test_failures.cpp
          test_params.cpp
          test_profile_sweep.cpp
  DEPS quadwalk_events GTest::gmock)
