# quadwalk_libyaml: libyaml's event parser (Debian's libyaml-dev), for trial.yaml, which a study
# reads once per trial (stages/load/trial_yaml.cpp says why not yaml-cpp there). The configuration
# files are read with yaml-cpp's node API.
find_path(QUADWALK_LIBYAML_INCLUDE_DIR yaml.h)
find_library(QUADWALK_LIBYAML_LIBRARY NAMES yaml)
if(NOT QUADWALK_LIBYAML_INCLUDE_DIR OR NOT QUADWALK_LIBYAML_LIBRARY)
  message(FATAL_ERROR "libyaml not found: install Debian's libyaml-dev "
                      "(scripts/setup.sh --deps-only does)")
endif()
quadwalk_archive_of(_qw_libyaml_archive "${QUADWALK_LIBYAML_LIBRARY}")
quadwalk_prefer_static(quadwalk_libyaml ARCHIVES "${_qw_libyaml_archive}"
  SHARED ${QUADWALK_LIBYAML_LIBRARY} INCLUDES ${QUADWALK_LIBYAML_INCLUDE_DIR})
