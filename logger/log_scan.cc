#include "logger/log_scan.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace marsim::logger {
namespace {

constexpr std::uint32_t kSync = 0xEDA1DA01u;
constexpr std::int64_t kHeaderBytes = 4 + 8 + 8 + 4 + 4;
constexpr std::int64_t kMaxChannelBytes = 256;  // LCM's limit on a channel name

std::uint64_t big_endian(const unsigned char* p, int n) {
  std::uint64_t v = 0;
  for (int i = 0; i < n; ++i) v = (v << 8) | p[i];
  return v;
}

}  // namespace

LogScan scan_log(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path + ": " + std::strerror(errno));
  const std::vector<unsigned char> b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw std::runtime_error("cannot read " + path + ": " + std::strerror(errno));
  LogScan s;
  s.size = static_cast<std::int64_t>(b.size());
  std::int64_t at = 0;
  while (at < s.size) {
    const std::string where = " at byte " + std::to_string(at);
    if (s.size - at < kHeaderBytes) {
      s.problem = "truncated: an event header cut" + where + " (" + std::to_string(s.size - at) + " bytes left)";
      break;
    }
    const unsigned char* p = b.data() + at;
    if (big_endian(p, 4) != kSync) {
      s.problem = "corrupt: no event" + where + " (no sync word; written by two writers at once?)";
      break;
    }
    ScannedEvent e;
    e.offset = at;
    e.eventnum = static_cast<std::int64_t>(big_endian(p + 4, 8));
    e.timestamp_us = static_cast<std::int64_t>(big_endian(p + 12, 8));
    const auto channel_len = static_cast<std::int32_t>(big_endian(p + 20, 4));
    const auto data_len = static_cast<std::int32_t>(big_endian(p + 24, 4));
    if (channel_len <= 0 || channel_len > kMaxChannelBytes || data_len < 0) {
      s.problem = "corrupt: impossible lengths (channel " + std::to_string(channel_len) + ", data " +
                  std::to_string(data_len) + ")" + where;
      break;
    }
    const std::int64_t need = kHeaderBytes + channel_len + data_len;
    if (s.size - at < need) {
      s.problem = "truncated: the event" + where + " needs " + std::to_string(need) + " bytes, the file has " +
                  std::to_string(s.size - at) + " more";
      break;
    }
    const std::int64_t expected = s.events.empty() ? 0 : s.events.back().eventnum + 1;
    if (e.eventnum != expected) {
      s.problem = e.eventnum == 0 ? "mixed: a second log starts" + where + " (event numbers restart at 0)"
                                  : "mixed or cut: event number " + std::to_string(e.eventnum) + where +
                                        ", expected " + std::to_string(expected);
      break;
    }
    e.channel.assign(reinterpret_cast<const char*>(p + kHeaderBytes), channel_len);
    e.data.assign(p + kHeaderBytes + channel_len, p + need);
    s.events.push_back(std::move(e));
    at += need;
  }
  return s;
}

}  // namespace marsim::logger
