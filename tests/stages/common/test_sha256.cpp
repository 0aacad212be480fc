#include "stages/common/sha256.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

namespace {

// Expected digests are the FIPS 180-4 examples (and sha256sum's output), checked on both the
// portable code (false) and the CPU-extension code (true; the portable code again on a CPU
// without SHA-NI).
class Sha256 : public ::testing::TestWithParam<bool> {};

TEST_P(Sha256, EmptyString) {
  EXPECT_EQ(quadwalk::sha256_hex("", GetParam()),
            "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST_P(Sha256, Abc) {
  EXPECT_EQ(quadwalk::sha256_hex("abc", GetParam()),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST_P(Sha256, TwoBlockMessage) {
  EXPECT_EQ(
      quadwalk::sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq", GetParam()),
      "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST_P(Sha256, MillionA) {
  EXPECT_EQ(quadwalk::sha256_hex(std::string(1000000, 'a'), GetParam()),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

std::string path_name(const ::testing::TestParamInfo<bool>& p) {
  return p.param ? "cpu" : "portable";
}

INSTANTIATE_TEST_SUITE_P(PortableAndCpu, Sha256, ::testing::Values(false, true), path_name);

// Every length around the block and padding boundaries (0..300 bytes of varied content): the
// two implementations agree byte for byte.
TEST(Sha256Paths, AgreeOnEveryLengthTo300) {
  std::string s;
  std::uint32_t x = 12345;
  for (int n = 0; n <= 300; ++n) {
    EXPECT_EQ(quadwalk::sha256_hex(s, true), quadwalk::sha256_hex(s, false)) << "length " << n;
    x = x * 1664525U + 1013904223U;  // LCG: every byte value appears
    s.push_back(static_cast<char>(x >> 24));
  }
}

}  // namespace
