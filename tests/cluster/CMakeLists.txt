# A real single-node Slurm (Debian's slurm-wlm, munge) started by the test itself: `quadwalk
# slurm --submit` on the bundled study, a cancelled array task, the resubmission. Label
# `cluster`: scripts/sanitize.sh leaves it out (it tests the scheduling, not memory safety, and
# the Release leg already runs it). Exit 77 (not root, packages absent) marks it as not run.
add_library(quadwalk_hold_rename MODULE hold_rename.cpp)
target_link_libraries(quadwalk_hold_rename PRIVATE ${CMAKE_DL_LIBS})
quadwalk_warnings(quadwalk_hold_rename)

add_test(NAME cluster_slurm_array
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_array.sh $<TARGET_FILE:quadwalk>
                 ${PROJECT_SOURCE_DIR} $<TARGET_FILE:quadwalk_hold_rename>)
# COST: ctest -j starts the costliest tests first (a clean build has no timings of its own), so
# the longest test, mostly waiting on the scheduler, overlaps the others instead of running last.
set_tests_properties(cluster_slurm_array PROPERTIES LABELS cluster SKIP_RETURN_CODE 77
                     TIMEOUT 400 COST 40)
