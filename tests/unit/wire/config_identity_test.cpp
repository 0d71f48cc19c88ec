// The campaign identity: SHA-256 against the test vectors of FIPS 180-2 (appendix B.1, B.2 and B.3)
// and of the empty message (NIST CAVP SHAVS, SHA256ShortMsg, Len = 0), and config_identity as the
// digest's first 8 bytes read big-endian.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "config_identity.hpp"

namespace srlv::wire {
namespace {

std::string hex(const Sha256& digest) {
  std::string out;
  char byte[3];
  for (const auto b : digest) {
    std::snprintf(byte, sizeof byte, "%02x", b);
    out += byte;
  }
  return out;
}

TEST(Sha256, FipsTestVectors) {
  EXPECT_EQ(hex(sha256("abc")), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(hex(sha256("")), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(hex(sha256("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq")),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(hex(sha256(std::string(1000000, 'a'))), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(ConfigIdentity, IsTheDigestsFirstEightBytesBigEndian) {
  EXPECT_EQ(config_identity("abc"), 0xba7816bf8f01cfeaULL);
  EXPECT_EQ(config_identity(""), 0xe3b0c44298fc1c14ULL);
  const std::string bytes = config_sha256("abc");
  ASSERT_EQ(bytes.size(), 32u);
  EXPECT_EQ(static_cast<unsigned char>(bytes.front()), 0xbau);
  EXPECT_EQ(static_cast<unsigned char>(bytes.back()), 0xadu);
}

TEST(ConfigIdentity, SameConfigChecksTheDigestWhenStored) {
  const std::string text = "mission { payload_mass_kg: 500 }\n";
  const auto id = config_identity(text);
  EXPECT_TRUE(same_config(id, config_sha256(text), text));
  EXPECT_TRUE(same_config(id, "", text));  // no digest stored: the 8 bytes decide
  EXPECT_FALSE(same_config(id ^ 1, config_sha256(text), text));
  EXPECT_FALSE(same_config(id, config_sha256(text + " "), text));
  EXPECT_FALSE(same_config(config_identity(text + " "), "", text));
}

}  // namespace
}  // namespace srlv::wire
