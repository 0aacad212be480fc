#pragma once
// SHA-256 (FIPS 180-4), used to record the exact bytes of every source file
// in /raw so each output can be traced to its inputs. nettle's implementation
// (cmake/QuadwalkCrypto.cmake), checked against the FIPS vectors and hashlib.

#include <cstdint>
#include <string>
#include <string_view>

namespace quadwalk {

// Lower-case hex digest of the bytes.
std::string sha256_hex(std::string_view bytes);

}  // namespace quadwalk
