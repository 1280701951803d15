#include "common/sha256.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace leggen {
namespace {

// The digests of FIPS 180-4's examples and of the empty message (NIST's published values).
TEST(Sha256Test, MatchesThePublishedDigests) {
  EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256Hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256Test, AFilesPrefixHashesLikeTheSameBytes) {
  const std::string path = ::testing::TempDir() + "/leggen_sha256_prefix";
  std::ofstream(path, std::ios::binary) << "abcdef";
  EXPECT_EQ(sha256OfFile(path, 3), sha256Hex("abc"));
  EXPECT_EQ(sha256OfFile(path, 0), sha256Hex(""));
  EXPECT_EQ(sha256OfFile(path, 7), "");  // shorter than asked
  EXPECT_EQ(sha256OfFile(path + ".none", 0), "");
}

}  // namespace
}  // namespace leggen
