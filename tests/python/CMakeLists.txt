# The Python module's tests (pytest from python3-pytest), one ctest entry per file so they run
# in parallel. Release leg only: scripts/sanitize.sh builds without the module
# (-DQUADWALK_BUILD_PYTHON=OFF), since an ASan-built extension cannot load into Debian's python.
add_executable(make_c3d make_c3d.cpp)
target_link_libraries(make_c3d PRIVATE quadwalk_load quadwalk_test_c3d_writer)
quadwalk_warnings(make_c3d)

file(GLOB QUADWALK_PY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(t ${QUADWALK_PY_TESTS})
  get_filename_component(n ${t} NAME_WE)
  add_test(NAME python_${n}
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python_${n} PROPERTIES LABELS python TIMEOUT 120
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;QUADWALK_EXE=$<TARGET_FILE:quadwalk>;QUADWALK_MAKE_C3D=$<TARGET_FILE:make_c3d>;QUADWALK_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
endforeach()
