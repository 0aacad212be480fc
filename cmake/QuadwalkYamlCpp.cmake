# Included after find_package(yaml-cpp) and cmake/QuadwalkStatic.cmake. quadwalk_yaml_cpp:
# yaml-cpp, for the configuration files; programs link its archive (cmake/QuadwalkStatic.cmake).
quadwalk_imported_location(_qw_yaml_cpp_loc yaml-cpp)
quadwalk_archive_of(_qw_yaml_cpp_archive "${_qw_yaml_cpp_loc}")
get_target_property(_qw_yaml_cpp_includes yaml-cpp INTERFACE_INCLUDE_DIRECTORIES)
if(NOT _qw_yaml_cpp_includes)
  set(_qw_yaml_cpp_includes "")
endif()
quadwalk_prefer_static(quadwalk_yaml_cpp ARCHIVES "${_qw_yaml_cpp_archive}" SHARED yaml-cpp
  INCLUDES ${_qw_yaml_cpp_includes})
