# quadwalk_crypto: nettle's SHA-256 (Debian's nettle-dev), for the hash of every input file
# (provenance). It is the maintained implementation and, built "fat" as Debian builds it, uses
# the CPU's SHA instructions where they exist; a hand-written portable SHA-256 was 17% of one
# trial's instructions. nettle rather than OpenSSL's libcrypto: sha256_init/update/digest are
# plain functions on a caller-owned context, where OpenSSL 3's EVP layer builds its provider and
# name tables on first use (~150 KB of heap and ~100 relocated pages at every process start,
# docs/performance.md). The static archive is preferred for the same reason as HDF5's
# (cmake/QuadwalkHdf5.cmake): no shared library to load and relocate at every process start.
find_library(QUADWALK_NETTLE_LIBRARY NAMES libnettle.a nettle)
find_path(QUADWALK_NETTLE_INCLUDE_DIR nettle/sha2.h)
if(NOT QUADWALK_NETTLE_LIBRARY OR NOT QUADWALK_NETTLE_INCLUDE_DIR)
  message(FATAL_ERROR "nettle (SHA-256) not found: install Debian's nettle-dev "
                      "(scripts/setup.sh --deps-only does)")
endif()
add_library(quadwalk_crypto INTERFACE)
target_include_directories(quadwalk_crypto SYSTEM INTERFACE ${QUADWALK_NETTLE_INCLUDE_DIR})
target_link_libraries(quadwalk_crypto INTERFACE ${QUADWALK_NETTLE_LIBRARY})
