# The pipeline library: HDF5 store, configuration, the trial runner.
file(GLOB QUADWALK_PIPELINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lib/*.cpp)
quadwalk_library(quadwalk_pipeline SOURCES ${QUADWALK_PIPELINE_SOURCES}
  DEPS quadwalk_load_stage quadwalk_filter_stage quadwalk_events_stage quadwalk_com_stage
       quadwalk_energetics_stage quadwalk_model_stage quadwalk_simulate quadwalk_uncertainty
       quadwalk_hdf5 quadwalk_yaml_cpp nlohmann_json::nlohmann_json fmt::fmt-header-only)
# The build commit (cmake/QuadwalkVersion.cmake): compiled on its own, outside the unity
# batches, so a new commit recompiles this one file.
target_sources(quadwalk_pipeline PRIVATE ${QUADWALK_BUILD_COMMIT_SOURCE})
set_source_files_properties(${QUADWALK_BUILD_COMMIT_SOURCE} PROPERTIES GENERATED ON
                            SKIP_UNITY_BUILD_INCLUSION ON)
add_dependencies(quadwalk_pipeline quadwalk_build_commit)

# The binary: one subcommand per file in cli/.
file(GLOB QUADWALK_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(quadwalk main.cpp ${QUADWALK_CLI_SOURCES})
target_link_libraries(quadwalk PRIVATE quadwalk_pipeline CLI11::CLI11)
quadwalk_static_runtime(quadwalk)
quadwalk_warnings(quadwalk)
quadwalk_unity(quadwalk)
# build/quadwalk, as the README says.
set_target_properties(quadwalk PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# `cmake --install build --prefix DIR` puts the program in DIR/bin; the Python wheel
# (python/build_backend) installs this component as its `quadwalk` script.
include(GNUInstallDirs)
install(TARGETS quadwalk RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT cli)
