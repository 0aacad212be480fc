# Included after find_package(yaml-cpp) and cmake/QuadwalkStatic.cmake. quadwalk_yaml_cpp:
# yaml-cpp, for the configuration files; programs link its archive (cmake/QuadwalkStatic.cmake).
quadwalk_imported_location(_qw_yaml_cpp_loc yaml-cpp)
quadwalk_archive_of(_qw_yaml_cpp_archive "${_qw_yaml_cpp_loc}")
quadwalk_prefer_static(quadwalk_yaml_cpp ARCHIVES "${_qw_yaml_cpp_archive}" SHARED yaml-cpp)
