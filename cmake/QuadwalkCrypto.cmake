# quadwalk_crypto: OpenSSL's libcrypto (Debian's libssl-dev), for the SHA-256 of every input file
# (provenance). Its implementation is the maintained one and uses the CPU's SHA instructions where
# they exist; a hand-written portable SHA-256 was 17% of one trial's instructions. The static
# archive is preferred for the same reason as HDF5's (cmake/QuadwalkHdf5.cmake): no shared
# library to load and relocate at every process start.
set(OPENSSL_USE_STATIC_LIBS TRUE)
find_package(OpenSSL QUIET COMPONENTS Crypto)
if(NOT OpenSSL_FOUND)
  unset(OPENSSL_USE_STATIC_LIBS)
  find_package(OpenSSL REQUIRED COMPONENTS Crypto)
endif()
find_package(Threads REQUIRED)
add_library(quadwalk_crypto INTERFACE)
target_link_libraries(quadwalk_crypto INTERFACE OpenSSL::Crypto ${CMAKE_DL_LIBS} Threads::Threads)
