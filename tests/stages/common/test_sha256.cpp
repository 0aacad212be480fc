#include "stages/common/sha256.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace {

// Expected digests are the FIPS 180-4 examples (and sha256sum's output).
TEST(Sha256, EmptyString) {
  EXPECT_EQ(quadwalk::sha256_hex(""),
            "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST(Sha256, Abc) {
  EXPECT_EQ(quadwalk::sha256_hex("abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(Sha256, TwoBlockMessage) {
  EXPECT_EQ(quadwalk::sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST(Sha256, MillionA) {
  EXPECT_EQ(quadwalk::sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

// The lengths around the block and padding boundaries (the length field fits in the last
// block up to 55 bytes of remainder, needs another from 56), on varied content: every byte
// value appears. Expected digests from Python's hashlib.sha256 on the same bytes.
TEST(Sha256, BlockAndPaddingBoundaries) {
  const std::vector<std::pair<int, std::string>> expected = {
      {1, "e77b9a9ae9e30b0dbdb6f510a264ef9de781501d7b6b92ae89eb059c5ab743db"},
      {55, "1b852bbf2866b9cf1739eb0da1176681001586d8e7b07b810b2b93d97e71498e"},
      {56, "68fee00b0c696850ed7bf2e737990bee047e0a7a4518a0ea1f164e321366e9a2"},
      {63, "553f7e18d2b23ad05ed875c4b2e6f60d0388fff6b5f0eb80b3d068fd6bcd0040"},
      {64, "34be89c8cf53356ed1b5101c14e006ea642f7f9b68279d8ab387d7c570b2840f"},
      {65, "d4662c83999c9cc2fe26ad44f25a7ca847b5d115b37495e5a5389be74f80f938"},
      {119, "52bfd54ee2f999e7a73ec4129e4e04d3901b4280f9071dc6b63f44fd83829348"},
      {120, "3f0c0a8679288a4ecd721e7cb311cf41418111d77c18bc0a7e88ade074b88da1"},
      {127, "ebc83949d3ab3b6df1a60bffc8c9a622278c4d686e70a1fe60bab0993bd7f385"},
      {128, "124598e70f3243640ad4a0cec50f0d964e3c17011bbe66d2282a58c912a34a2d"},
      {300, "3de478e895d4a8979f19505aa0d15cbf5812d122551c89ea971c25c6b9890b19"},
  };
  for (const auto& [n, digest] : expected) {
    std::string s;
    std::uint32_t x = 12345;
    for (int i = 0; i < n; ++i) {
      x = x * 1664525U + 1013904223U;  // LCG
      s.push_back(static_cast<char>(x >> 24));
    }
    EXPECT_EQ(quadwalk::sha256_hex(s), digest) << "length " << n;
  }
}

}  // namespace
