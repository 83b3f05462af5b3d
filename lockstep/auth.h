// Message authentication for runs on a shared network (docs/lockstep.md,
// "Threat model"): a 32-byte key shared by the processes of a run, and an
// HMAC-SHA512-256 tag (libsodium's crypto_auth) over the channel name and
// the encoded message, sent after the message bytes.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace marsim::lockstep {

inline constexpr std::size_t kKeyBytes = 32;  // crypto_auth_KEYBYTES
inline constexpr std::size_t kMacBytes = 32;  // crypto_auth_BYTES

using Key = std::array<unsigned char, kKeyBytes>;
using Mac = std::array<unsigned char, kMacBytes>;

struct KeyError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Reads a key file: a regular file of mode 0600 or stricter (no bit for
// group or others) holding the 32 key bytes, raw (exactly 32 bytes) or as
// 64 hexadecimal digits (one trailing newline allowed). Throws KeyError
// naming the file and what is wrong.
Key load_key(const std::string& path);

// The tag of a message: HMAC-SHA512-256 under `key` of
// channel || 0x00 || bytes (the NUL keeps channel and bytes apart).
Mac message_mac(const Key& key, const std::string& channel, const unsigned char* bytes, std::size_t size);

// Whether `tag` is the tag of the message (compared in constant time).
bool verify_mac(const Key& key, const std::string& channel, const unsigned char* bytes, std::size_t size,
                const unsigned char* tag);

}  // namespace marsim::lockstep
