# Issue 14's safety tests, names, commands and set-up (docs/robustness.md). Each test works in
# a fresh temporary folder of its own and runs the quadwalk binary without a shell.
quadwalk_test(test_safety SOURCES test_safety_names.cpp test_safety_simulate.cpp
  test_safety_summarize.cpp test_safety_cli.cpp DEPS quadwalk_pipeline)
target_compile_definitions(test_safety PRIVATE QUADWALK_BINARY="$<TARGET_FILE:quadwalk>")
add_dependencies(test_safety quadwalk)
