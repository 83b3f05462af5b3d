// Reads an LCM event log (lcm-logger's format, as liblcm writes it) byte by
// byte and says where its structure breaks, which liblcm's reader does not:
// it skips bytes to the next sync word and stops quietly at a cut event.
// Each event: sync word 0xEDA1DA01, event number (int64), timestamp [us]
// (int64), channel length (int32), data length (int32), channel, data; all
// big-endian. The numbers count up from 0, one per event.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace marsim::logger {

struct ScannedEvent {
  std::int64_t eventnum = 0, timestamp_us = 0, offset = 0;
  std::string channel;
  std::vector<unsigned char> data;
};

struct LogScan {
  std::vector<ScannedEvent> events;  // every whole event before the first break
  std::int64_t size = 0;             // the file's size [bytes]
  std::string problem;               // empty: the file is whole events, numbered 0, 1, 2, ...
};

// Throws std::runtime_error when the file cannot be read.
LogScan scan_log(const std::string& path);

}  // namespace marsim::logger
