quadwalk_test(test_pipeline SOURCES test_config.cpp test_summary.cpp test_trial_runner.cpp
  test_trial_bad_inputs.cpp test_trial_incremental.cpp test_study_run.cpp test_fits.cpp trial_fixture.cpp
  test_stale_temporaries.cpp test_registry.cpp test_layouts.cpp test_golden.cpp
  test_trial_report.cpp
  DEPS quadwalk_pipeline)
target_compile_definitions(test_pipeline PRIVATE QUADWALK_BINARY="$<TARGET_FILE:quadwalk>")
add_dependencies(test_pipeline quadwalk)

# The batch's worker processes (one killed on purpose): its own binary, as it forks.
quadwalk_test(test_batch SOURCES test_batch.cpp trial_fixture.cpp DEPS quadwalk_pipeline)

# OUT's lock (pipeline/lib/run_lock.hpp): its holders are forked children.
quadwalk_test(test_run_lock SOURCES test_run_lock.cpp DEPS quadwalk_pipeline)

# The command line: exit statuses and the printed row.
# Each script works in a fresh temporary folder of its own (mktemp -d), removed at exit.
add_test(NAME cli_trial COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_trial.sh $<TARGET_FILE:quadwalk>
         ${PROJECT_SOURCE_DIR})
# The build commit recorded in every result is the tree's at build time (issue 13).
add_test(NAME build_commit COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/build_commit.sh ${CMAKE_COMMAND}
         ${PROJECT_SOURCE_DIR}/cmake/QuadwalkBuildCommit.cmake)
add_test(NAME cli_run_lock COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_run_lock.sh
         $<TARGET_FILE:quadwalk> ${PROJECT_SOURCE_DIR})
add_test(NAME cli_slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_slurm.sh $<TARGET_FILE:quadwalk>
         ${PROJECT_SOURCE_DIR})
# The longest of these scripts start first under ctest -j (tests/cluster/CMakeLists.txt: COST).
set_tests_properties(cli_slurm PROPERTIES COST 15)
add_test(NAME cli_formats COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_formats.sh $<TARGET_FILE:quadwalk>
         ${PROJECT_SOURCE_DIR})

# The bundled study against the paper's Table 1, its truth and Fig. 4 (docs/validation.md).
quadwalk_test(test_study_acceptance SOURCES test_study_acceptance.cpp trial_fixture.cpp
  DEPS quadwalk_pipeline)

# The study-level stages (pipeline/lib/study_stages.hpp): provenance, rebuild only what is stale.
quadwalk_test(test_study_stages SOURCES test_study_stages.cpp trial_fixture.cpp
  DEPS quadwalk_pipeline)
target_compile_definitions(test_study_stages PRIVATE QUADWALK_BINARY="$<TARGET_FILE:quadwalk>")
add_dependencies(test_study_stages quadwalk)

# The real-data corpus through `inspect` and `convert` (not run without the real-data folder).
quadwalk_test(test_real_corpus SOURCES test_real_corpus.cpp DEPS quadwalk_pipeline)
target_compile_definitions(test_real_corpus PRIVATE QUADWALK_BINARY="$<TARGET_FILE:quadwalk>")
add_dependencies(test_real_corpus quadwalk)

# The uncertainty stage in the trial runner (pipeline/lib/uncertainty_stage.hpp): few draws;
# the study-level uncertainty summaries (bands, tornado charts) from in-memory groups.
quadwalk_test(test_uncertainty_stage SOURCES test_uncertainty_stage.cpp
  test_uncertainty_summary.cpp trial_fixture.cpp
  DEPS quadwalk_pipeline)
add_test(NAME cli_uncertainty COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_uncertainty.sh
         $<TARGET_FILE:quadwalk> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_uncertainty PROPERTIES COST 8)

# build/quadwalk loads no shared library but libc's (cmake/QuadwalkStatic.cmake), where the
# build links it so (QUADWALK_STATIC_DEPS, no sanitizer).
get_property(_qw_self_contained GLOBAL PROPERTY QUADWALK_SELF_CONTAINED_PROGRAM)
if(_qw_self_contained)
  add_test(NAME static_link COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/static_link.sh
           $<TARGET_FILE:quadwalk>)
endif()
