# One folder per stage. Each stage has two targets: its pure core (quadwalk_<x>: numerics, no
# HDF5, no YAML) and its declaration with the HDF5 layout (quadwalk_<x>_stage), which the
# pipeline's registry lists (pipeline/lib/registry.cpp).
add_subdirectory(common)
add_subdirectory(load)
add_subdirectory(filter)
add_subdirectory(events)
add_subdirectory(com)
add_subdirectory(energetics)
add_subdirectory(model)
add_subdirectory(simulate)
add_subdirectory(uncertainty)
