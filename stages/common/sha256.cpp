#include "stages/common/sha256.hpp"

#include <nettle/sha2.h>

namespace quadwalk {

std::string sha256_hex(std::string_view bytes) {
  // nettle's functions cannot fail: the context is ours, nothing is allocated.
  sha256_ctx ctx;
  sha256_init(&ctx);
  sha256_update(&ctx, bytes.size(), reinterpret_cast<const std::uint8_t*>(bytes.data()));
  std::uint8_t digest[SHA256_DIGEST_SIZE];
  sha256_digest(&ctx, SHA256_DIGEST_SIZE, digest);
  static const char* hex = "0123456789abcdef";
  std::string out(2 * SHA256_DIGEST_SIZE, '0');
  for (unsigned int i = 0; i < SHA256_DIGEST_SIZE; ++i) {
    out[2 * i] = hex[digest[i] >> 4];
    out[2 * i + 1] = hex[digest[i] & 0xf];
  }
  return out;
}

}  // namespace quadwalk
