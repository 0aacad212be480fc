#pragma once
// SHA-256 (FIPS 180-4), used to record the exact bytes of every source file
// in /raw so each output can be traced to its inputs. Hand-written to avoid a
// crypto dependency for a provenance hash.

#include <cstdint>
#include <string>
#include <string_view>

namespace quadwalk {

// Lower-case hex digest of the bytes. Uses the CPU's SHA extensions when it has them.
std::string sha256_hex(std::string_view bytes);
// The same, with `cpu_extensions = false` forcing the portable code (tests compare the two).
std::string sha256_hex(std::string_view bytes, bool cpu_extensions);
// True when this CPU has the SHA extensions quadwalk uses (x86 SHA-NI).
bool sha256_uses_cpu_extensions();

}  // namespace quadwalk
