# The Python package `quadwalk` (docs/python.md): the C++ extension _quadwalk over the same
# pipeline library as the CLI, and the pure-Python part, assembled under build/python/quadwalk
# so that PYTHONPATH=build/python imports it. pyproject.toml builds the same for pip.
# No link-time optimisation (pybind11 adds it to Release modules unless told): it recompiled the
# whole pipeline library serially at link time, slowly, with a linker warning, for no speed a
# user sees (the stages are already optimised; the binding is a thin layer).
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
pybind11_add_module(_quadwalk MODULE src/module.cpp)
target_link_libraries(_quadwalk PRIVATE quadwalk_pipeline)
quadwalk_warnings(_quadwalk)
set(QUADWALK_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/quadwalk)
set_target_properties(_quadwalk PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${QUADWALK_PYTHON_DIR})

file(GLOB QUADWALK_PY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/quadwalk/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/quadwalk/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/quadwalk/py.typed)
set(_qw_py_out "")
foreach(f ${QUADWALK_PY_FILES})
  get_filename_component(n ${f} NAME)
  add_custom_command(OUTPUT ${QUADWALK_PYTHON_DIR}/${n} COMMAND ${CMAKE_COMMAND} -E copy ${f}
                     ${QUADWALK_PYTHON_DIR}/${n} DEPENDS ${f} VERBATIM)
  list(APPEND _qw_py_out ${QUADWALK_PYTHON_DIR}/${n})
endforeach()
add_custom_target(quadwalk_python ALL DEPENDS ${_qw_py_out} _quadwalk)

# The wheel's package folder (python/build_backend/quadwalk_backend.py runs `cmake --install
# --component python`): the extension and the Python files under quadwalk/. Left out of a plain
# `cmake --install`, which installs the program only: a package folder at PREFIX/quadwalk is
# of no use outside a wheel.
install(TARGETS _quadwalk LIBRARY DESTINATION quadwalk COMPONENT python EXCLUDE_FROM_ALL)
install(FILES ${QUADWALK_PY_FILES} DESTINATION quadwalk COMPONENT python EXCLUDE_FROM_ALL)
