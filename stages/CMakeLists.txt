add_subdirectory(common)
add_subdirectory(load)
add_subdirectory(filter)
add_subdirectory(events)
add_subdirectory(com)
add_subdirectory(energetics)
add_subdirectory(model)

# HDF5 adapters of the stages whose cores were written separately.
target_sources(quadwalk_filter PRIVATE filter/filter_h5.cpp)
target_link_libraries(quadwalk_filter PUBLIC quadwalk_h5store)
target_sources(quadwalk_events PRIVATE events/events_h5.cpp)
target_link_libraries(quadwalk_events PUBLIC quadwalk_h5store)
