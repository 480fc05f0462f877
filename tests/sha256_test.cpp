// Tests of io/sha256.h: the FIPS 180-2 test vectors, and agreement with the
// system's sha256sum on inputs of every length around the 64-byte block
// and its padding boundary (55/56 bytes), binary bytes included.

#include "vic/io/sha256.h"

#include <gtest/gtest.h>

#include <random>
#include <string>

#include "test_support.h"

namespace vic::io {
namespace {

using vic::testing::ReadText;
using vic::testing::RunCommand;
using vic::testing::TempDir;
using vic::testing::WriteText;

TEST(Sha256, Fips180KnownAnswers) {
  EXPECT_EQ(Sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(Sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  // Two blocks (448 bits of message).
  EXPECT_EQ(Sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(Sha256Hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, AgreesWithSha256sumAtEveryLengthAroundABlock) {
  if (RunCommand("command -v sha256sum").exit_code != 0) GTEST_SKIP() << "no sha256sum";
  TempDir dir("sha256");
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int n = 0; n <= 130; ++n) {
    std::string bytes;
    for (int i = 0; i < n; ++i) bytes.push_back(static_cast<char>(byte(rng)));
    const std::string path = dir / "bytes.bin";
    WriteText(path, bytes);
    ASSERT_EQ(ReadText(path), bytes);
    const testing::CommandResult r = RunCommand("sha256sum " + path);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(Sha256Hex(bytes), r.out.substr(0, 64)) << n << " bytes";
  }
}

}  // namespace
}  // namespace vic::io
