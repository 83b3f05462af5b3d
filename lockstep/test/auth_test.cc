// Message authentication: the MAC is HMAC-SHA512-256 of channel, NUL and
// message (checked against Python's hmac/hashlib, an independent
// implementation), a changed byte, channel or key fails, and key files are
// read raw or as hex and refused when others may read them or the size is
// wrong.
#include "lockstep/auth.h"

#include <gtest/gtest.h>
#include <sodium.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace marsim::lockstep {
namespace {

Key counting_key() {
  Key k{};
  for (std::size_t i = 0; i < k.size(); ++i) k[i] = static_cast<unsigned char>(i);
  return k;
}

std::string hex(const Mac& m) {
  std::string s;
  char b[3];
  for (unsigned char c : m) {
    std::snprintf(b, sizeof b, "%02x", c);
    s += b;
  }
  return s;
}

const unsigned char kAbc[] = {'a', 'b', 'c'};

TEST(Auth, MacIsHmacSha512TruncatedOverChannelNulMessage) {
  // python3: hmac.new(bytes(range(32)), b"MARSIM_TICK\0abc", hashlib.sha512).hexdigest()[:64]
  EXPECT_EQ(hex(message_mac(counting_key(), "MARSIM_TICK", kAbc, 3)),
            "099d5b95f9c3f70eb3592b28026c0a4cbab596ca470069bed402094a8005390d");
  // libsodium's one-shot crypto_auth over the same bytes.
  const unsigned char joined[] = {'M', 'A', 'R', 'S', 'I', 'M', '_', 'T', 'I', 'C', 'K', 0, 'a', 'b', 'c'};
  Mac one_shot{};
  ASSERT_EQ(sodium_init() < 0, false);
  crypto_auth(one_shot.data(), joined, sizeof joined, counting_key().data());
  EXPECT_EQ(message_mac(counting_key(), "MARSIM_TICK", kAbc, 3), one_shot);
}

TEST(Auth, VerifyFailsOnAnyChange) {
  const Key k = counting_key();
  const Mac tag = message_mac(k, "MARSIM_COMMAND", kAbc, 3);
  EXPECT_TRUE(verify_mac(k, "MARSIM_COMMAND", kAbc, 3, tag.data()));
  const unsigned char abd[] = {'a', 'b', 'd'};
  EXPECT_FALSE(verify_mac(k, "MARSIM_COMMAND", abd, 3, tag.data()));
  EXPECT_FALSE(verify_mac(k, "MARSIM_COMMAND", kAbc, 2, tag.data()));
  EXPECT_FALSE(verify_mac(k, "MARSIM_COMMAND_REPLAY", kAbc, 3, tag.data()));
  // Channel and message are kept apart: "MARSIM_COMMANDa" + "bc" differs.
  EXPECT_FALSE(verify_mac(k, "MARSIM_COMMANDa", kAbc + 1, 2, tag.data()));
  Key other = k;
  other[31] ^= 1;
  EXPECT_FALSE(verify_mac(other, "MARSIM_COMMAND", kAbc, 3, tag.data()));
  Mac bad = tag;
  bad[0] ^= 0x80;
  EXPECT_FALSE(verify_mac(k, "MARSIM_COMMAND", kAbc, 3, bad.data()));
}

class KeyFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("marsim_auth_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& bytes, mode_t mode) {
    const std::string p = (dir_ / name).string();
    std::ofstream(p, std::ios::binary) << bytes;
    ::chmod(p.c_str(), mode);
    return p;
  }
  static std::string error_of(const std::string& path) {
    try {
      load_key(path);
    } catch (const KeyError& e) {
      return e.what();
    }
    return "";
  }
  std::filesystem::path dir_;
};

TEST_F(KeyFile, RawAndHexGiveTheSameKey) {
  std::string raw;
  std::string hexed;
  for (int i = 0; i < 32; ++i) {
    raw += static_cast<char>(i);
    char b[3];
    std::snprintf(b, sizeof b, "%02X", i);
    hexed += b;
  }
  EXPECT_EQ(load_key(write("raw", raw, 0600)), counting_key());
  EXPECT_EQ(load_key(write("hex", hexed + "\n", 0400)), counting_key());
  EXPECT_EQ(load_key(write("hex_no_newline", hexed, 0600)), counting_key());
}

TEST_F(KeyFile, RefusesOpenModesWrongSizesAndNonHex) {
  const std::string key32(32, 'k');
  const std::string e644 = error_of(write("open", key32, 0644));
  EXPECT_NE(e644.find("mode 0644"), std::string::npos) << e644;
  EXPECT_NE(e644.find("0600 or stricter"), std::string::npos) << e644;
  EXPECT_NE(error_of(write("group", key32, 0640)), "");
  EXPECT_NE(error_of(write("others_exec", key32, 0601)), "");
  const std::string e31 = error_of(write("short", std::string(31, 'k'), 0600));
  EXPECT_NE(e31.find("holds 31 bytes"), std::string::npos) << e31;
  EXPECT_NE(error_of(write("long", std::string(200, 'k'), 0600)), "");
  EXPECT_NE(error_of(write("empty", "", 0600)), "");
  const std::string enh = error_of(write("nothex", std::string(64, 'g'), 0600));
  EXPECT_NE(enh.find("hexadecimal"), std::string::npos) << enh;
  EXPECT_NE(error_of((dir_ / "missing").string()), "");
  EXPECT_NE(error_of(dir_.string()), "");  // a folder
}

}  // namespace
}  // namespace marsim::lockstep
