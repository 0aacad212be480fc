# Included after find_package(SUNDIALS ...) and cmake/QuadwalkStatic.cmake. quadwalk_sundials:
# CVODE and KINSOL with the serial vector and the dense matrix and solver they use (the model
# stage, stages/model/); programs link the archives (cmake/QuadwalkStatic.cmake), each listed
# before those it calls.
set(_qw_sundials_archives "")
set(_qw_sundials_shared "")
foreach(_qw_c cvode kinsol sunlinsoldense sunmatrixdense nvecserial)
  set(_qw_a "")
  if(TARGET SUNDIALS::${_qw_c}_static)
    quadwalk_imported_location(_qw_a SUNDIALS::${_qw_c}_static)
  endif()
  if(NOT _qw_a)
    set(_qw_a "libsundials_${_qw_c}.a-not-installed")  # then every target links the shared ones
  endif()
  list(APPEND _qw_sundials_archives "${_qw_a}")
  list(APPEND _qw_sundials_shared SUNDIALS::${_qw_c})
endforeach()
quadwalk_prefer_static(quadwalk_sundials ARCHIVES ${_qw_sundials_archives}
  SHARED ${_qw_sundials_shared})
