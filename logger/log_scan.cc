#include "logger/log_scan.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace marsim::logger {
namespace {

constexpr std::uint32_t kSync = 0xEDA1DA01u;
constexpr std::int64_t kHeaderBytes = 4 + 8 + 8 + 4 + 4;
constexpr std::int64_t kMaxChannelBytes = 256;  // LCM's limit on a channel name
// Data are read in pieces of this size, so that a length field claiming
// more than the file holds costs only the bytes that are there.
constexpr std::int64_t kReadPiece = 1 << 20;

std::uint64_t big_endian(const unsigned char* p, int n) {
  std::uint64_t v = 0;
  for (int i = 0; i < n; ++i) v = (v << 8) | p[i];
  return v;
}

// Appends up to n bytes of `in` to `to`; returns how many there were.
std::int64_t read_into(std::istream& in, std::vector<unsigned char>& to, std::int64_t n) {
  std::int64_t got = 0;
  while (got < n && in) {
    const std::int64_t piece = std::min(kReadPiece, n - got);
    const std::size_t at = to.size();
    to.resize(at + static_cast<std::size_t>(piece));
    in.read(reinterpret_cast<char*>(to.data() + at), piece);
    const std::int64_t read = in.gcount();
    to.resize(at + static_cast<std::size_t>(read));
    got += read;
  }
  return got;
}

// The next event at byte `at` into `e`; empty when it is whole, else why
// the scan stops there. s.size counts the bytes read.
std::string read_event(std::istream& in, LogScan& s, ScannedEvent& e) {
  const std::int64_t at = s.size;
  const std::string where = " at byte " + std::to_string(at);
  std::vector<unsigned char> head;
  s.size += read_into(in, head, kHeaderBytes);
  if (static_cast<std::int64_t>(head.size()) < kHeaderBytes)
    return "truncated: an event header cut" + where + " (" + std::to_string(head.size()) + " bytes left)";
  const unsigned char* p = head.data();
  if (big_endian(p, 4) != kSync) return "corrupt: no event" + where + " (no sync word; written by two writers at once?)";
  e.offset = at;
  e.eventnum = static_cast<std::int64_t>(big_endian(p + 4, 8));
  e.timestamp_us = static_cast<std::int64_t>(big_endian(p + 12, 8));
  const auto channel_len = static_cast<std::int32_t>(big_endian(p + 20, 4));
  const auto data_len = static_cast<std::int32_t>(big_endian(p + 24, 4));
  if (channel_len <= 0 || channel_len > kMaxChannelBytes || data_len < 0)
    return "corrupt: impossible lengths (channel " + std::to_string(channel_len) + ", data " +
           std::to_string(data_len) + ")" + where;
  std::vector<unsigned char> channel;
  const std::int64_t body = read_into(in, channel, channel_len) + read_into(in, e.data, data_len);
  s.size += body;
  const std::int64_t claimed = std::int64_t{channel_len} + data_len;  // in 64 bits: 1 + (2^31 - 1) does not wrap
  const std::int64_t need = kHeaderBytes + claimed;
  if (body < claimed) {
    // A crash cuts the last event; an event with another's sync word inside
    // it has a wrong length (edited, or two logs spliced), not a cut.
    channel.insert(channel.end(), e.data.begin(), e.data.end());
    const unsigned char sync[] = {0xED, 0xA1, 0xDA, 0x01};
    const auto next = std::search(channel.begin(), channel.end(), std::begin(sync), std::end(sync));
    if (next != channel.end())
      return "corrupt: the event" + where + " claims " + std::to_string(need) + " bytes, but another event starts at byte " +
             std::to_string(at + kHeaderBytes + (next - channel.begin())) + " (a changed length, or two logs spliced)";
    return "truncated: the event" + where + " needs " + std::to_string(need) + " bytes, the file has " +
           std::to_string(kHeaderBytes + body) + " more";
  }
  e.channel.assign(channel.begin(), channel.end());
  return {};
}

}  // namespace

LogScan scan_log(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path + ": " + std::strerror(errno));
  LogScan s;
  while (in.peek() != std::ifstream::traits_type::eof()) {
    ScannedEvent e;
    s.problem = read_event(in, s, e);
    if (!s.problem.empty()) break;
    const std::int64_t expected = s.events.empty() ? 0 : s.events.back().eventnum + 1;
    if (e.eventnum != expected) {
      const std::string where = " at byte " + std::to_string(e.offset);
      s.problem = e.eventnum == 0 ? "mixed: a second log starts" + where + " (event numbers restart at 0)"
                                  : "mixed or cut: event number " + std::to_string(e.eventnum) + where +
                                        ", expected " + std::to_string(expected);
      break;
    }
    s.events.push_back(std::move(e));
  }
  if (in.bad()) throw std::runtime_error("cannot read " + path + ": " + std::strerror(errno));
  return s;
}

}  // namespace marsim::logger
