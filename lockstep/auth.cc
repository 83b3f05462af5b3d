#include "lockstep/auth.h"

#include <fcntl.h>
#include <sodium.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

namespace marsim::lockstep {
namespace {

static_assert(kKeyBytes == crypto_auth_KEYBYTES && kMacBytes == crypto_auth_BYTES);

void init_sodium() {
  if (sodium_init() < 0) throw std::runtime_error("libsodium failed to initialise");
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

Key load_key(const std::string& path) {
  init_sodium();
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) throw KeyError("key file " + path + ": " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw KeyError("key file " + path + ": not a regular file");
  }
  if ((st.st_mode & 077) != 0) {
    ::close(fd);
    char mode[8];
    std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.st_mode & 07777));
    throw KeyError("key file " + path + ": mode " + mode +
                   " lets group or others read it; it must be 0600 or stricter (chmod 600 " + path + ")");
  }
  unsigned char buf[2 * kKeyBytes + 3];
  std::size_t n = 0;
  while (n < sizeof buf) {
    const ssize_t r = ::read(fd, buf + n, sizeof buf - n);
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) {
      const std::string why = std::strerror(errno);
      ::close(fd);
      throw KeyError("key file " + path + ": " + why);
    }
    if (r == 0) break;
    n += static_cast<std::size_t>(r);
  }
  ::close(fd);
  Key key{};
  std::size_t hex_len = n;
  if (hex_len > 0 && buf[hex_len - 1] == '\n') --hex_len;
  if (n == kKeyBytes) {
    std::memcpy(key.data(), buf, kKeyBytes);
  } else if (hex_len == 2 * kKeyBytes) {
    for (std::size_t i = 0; i < kKeyBytes; ++i) {
      const int hi = hex_digit(static_cast<char>(buf[2 * i])), lo = hex_digit(static_cast<char>(buf[2 * i + 1]));
      if (hi < 0 || lo < 0) {
        sodium_memzero(buf, sizeof buf);
        throw KeyError("key file " + path + ": 64 characters but not all hexadecimal digits");
      }
      key[i] = static_cast<unsigned char>(16 * hi + lo);
    }
  } else {
    sodium_memzero(buf, sizeof buf);
    throw KeyError("key file " + path + ": holds " + (n >= sizeof buf ? "more than 66" : std::to_string(n)) +
                   " bytes; a key is 32 raw bytes or 64 hexadecimal digits");
  }
  sodium_memzero(buf, sizeof buf);
  return key;
}

Mac message_mac(const Key& key, const std::string& channel, const unsigned char* bytes, std::size_t size) {
  crypto_auth_hmacsha512256_state st;
  crypto_auth_hmacsha512256_init(&st, key.data(), key.size());
  crypto_auth_hmacsha512256_update(&st, reinterpret_cast<const unsigned char*>(channel.data()), channel.size());
  const unsigned char nul = 0;
  crypto_auth_hmacsha512256_update(&st, &nul, 1);
  crypto_auth_hmacsha512256_update(&st, bytes, size);
  Mac tag{};
  crypto_auth_hmacsha512256_final(&st, tag.data());
  return tag;
}

bool verify_mac(const Key& key, const std::string& channel, const unsigned char* bytes, std::size_t size,
                const unsigned char* tag) {
  const Mac want = message_mac(key, channel, bytes, size);
  return sodium_memcmp(want.data(), tag, kMacBytes) == 0;
}

}  // namespace marsim::lockstep
