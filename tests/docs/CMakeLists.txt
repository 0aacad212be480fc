# The documentation and sources refer to nothing outside the repository (docs/spec/ holds the
# contracts; the real-data folder is reached only through QUADWALK_SHARED_DIR).
add_test(NAME docs_no_outside_refs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_no_outside_refs.sh ${PROJECT_SOURCE_DIR})
