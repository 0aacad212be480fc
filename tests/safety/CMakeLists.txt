# Safety at the edges (issue 14; docs/robustness.md, "Safety: processes and files"): hostile
# names, planted links, a full disk, interrupts, hanging or failing external programs. The
# tests drive the quadwalk binary as a user would, each in a fresh temporary folder of its own.
#
# The sanitizer build (scripts/sanitize.sh) leaves out the end-to-end runs whose time goes to
# drawing real figures (gnuplot is not instrumented; their quadwalk code paths are run there by
# the other tests): QUADWALK_SAFETY_TEST_FILTER, a gtest pattern.
set(QUADWALK_SAFETY_TEST_FILTER "*" CACHE STRING "gtest filter of the tests/safety programs")

quadwalk_test(test_safety_processes SOURCES test_safety_processes.cpp DEPS quadwalk_pipeline
  TEST_FILTER "${QUADWALK_SAFETY_TEST_FILTER}")
target_compile_definitions(test_safety_processes PRIVATE QUADWALK_BINARY="$<TARGET_FILE:quadwalk>")
add_dependencies(test_safety_processes quadwalk)

quadwalk_test(test_safety_files SOURCES test_safety_files.cpp DEPS quadwalk_pipeline
  TEST_FILTER "${QUADWALK_SAFETY_TEST_FILTER}")
target_compile_definitions(test_safety_files PRIVATE QUADWALK_BINARY="$<TARGET_FILE:quadwalk>")
add_dependencies(test_safety_files quadwalk)

quadwalk_test(test_safety_report SOURCES test_safety_report.cpp DEPS quadwalk_pipeline
  TEST_FILTER "${QUADWALK_SAFETY_TEST_FILTER}")
target_compile_definitions(test_safety_report PRIVATE QUADWALK_BINARY="$<TARGET_FILE:quadwalk>")
add_dependencies(test_safety_report quadwalk)

# Part B (docs/robustness.md, "Safety: names, commands and set-up"): names, simulate,
# summarize, the command line. Each test works in a fresh temporary folder of its own and runs
# the quadwalk binary without a shell.
quadwalk_test(test_safety SOURCES test_safety_names.cpp test_safety_simulate.cpp
  test_safety_summarize.cpp test_safety_cli.cpp DEPS quadwalk_pipeline)
target_compile_definitions(test_safety PRIVATE QUADWALK_BINARY="$<TARGET_FILE:quadwalk>")
add_dependencies(test_safety quadwalk)
