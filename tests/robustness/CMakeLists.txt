# Robustness tests (issue 7; docs/robustness.md).

# The bad-input corpus (tests/bad_inputs/) as one batch: every bad case fails clearly, every
# good trial keeps its results, no half-written file. Needs h5py: Debian's python3.
# It works in a fresh temporary folder of its own, removed when it ends (so does crash_safety).
add_test(NAME bad_inputs_batch
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/bad_inputs/check_batch.py
                 $<TARGET_FILE:quadwalk> ${PROJECT_SOURCE_DIR})
set_tests_properties(bad_inputs_batch PROPERTIES TIMEOUT 300)

# SIGKILL of `quadwalk run` at 24 points, each followed by a resume: summaries identical to a
# clean run's. The sanitizer build (scripts/sanitize.sh) runs fewer points: there the test is
# about memory errors on the kill/resume paths, and every run is several times slower.
set(QUADWALK_CRASH_POINTS 24 CACHE STRING "kill points of the crash_safety test")
add_test(NAME crash_safety
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/crash_safety.py
                 $<TARGET_FILE:quadwalk> ${PROJECT_SOURCE_DIR}/config/study.yaml
                 ${QUADWALK_CRASH_POINTS})
set_tests_properties(crash_safety PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)

# Every input that once crashed or hung a reader (tests/fuzz/regressions/<target>/), replayed
# through the fuzz target's own code, in this build (and so in the sanitizer build).
# The committed seed files each target starts from are replayed too.
set(QW_SEEDS_fuzz_plain_csv ${PROJECT_SOURCE_DIR}/sample_trials/dog3/trial_01/grf.csv
                            ${PROJECT_SOURCE_DIR}/sample_trials/dog3/trial_01/markers.csv)
set(QW_SEEDS_fuzz_trial_yaml ${PROJECT_SOURCE_DIR}/sample_trials/dog3/trial_01/trial.yaml)
set(QW_SEEDS_fuzz_dog_yaml ${PROJECT_SOURCE_DIR}/config/dogs)
set(QW_SEEDS_fuzz_c3d ${PROJECT_SOURCE_DIR}/tests/data/c3d-org)
# The QTM and OpenSim seeds are in the real-data folder (QUADWALK_SHARED_DIR), when present.
set(QW_SEEDS_fuzz_qtm_tsv ${QUADWALK_SHARED_DIR}/real_data/qtm-tsv)
set(QW_SEEDS_fuzz_opensim ${QUADWALK_SHARED_DIR}/real_data/opensim-models)
set(QW_FUZZERS fuzz_plain_csv fuzz_trial_yaml fuzz_dog_yaml fuzz_c3d fuzz_qtm_tsv fuzz_opensim)
foreach(t ${QW_FUZZERS})
  add_executable(replay_${t} ${PROJECT_SOURCE_DIR}/tests/fuzz/${t}.cpp
                             ${PROJECT_SOURCE_DIR}/tests/fuzz/replay_main.cpp)
  target_link_libraries(replay_${t} PRIVATE quadwalk_pipeline)
  quadwalk_warnings(replay_${t})
  add_test(NAME fuzz_regressions_${t}
           COMMAND replay_${t} ${PROJECT_SOURCE_DIR}/tests/fuzz/regressions/${t} ${QW_SEEDS_${t}})
endforeach()

# The fuzzers themselves, in the sanitizer build (scripts/sanitize.sh).
if(QUADWALK_BUILD_FUZZ)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/fuzz ${CMAKE_BINARY_DIR}/fuzz)
endif()
