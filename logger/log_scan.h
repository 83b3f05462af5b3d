// Reads an LCM event log (lcm-logger's format, as liblcm writes it) and says
// where its structure breaks, which liblcm's reader does not: it skips bytes
// to the next sync word and stops quietly at a cut event.
// Each event: sync word 0xEDA1DA01, event number (int64), timestamp [us]
// (int64), channel length (int32), data length (int32), channel, data; all
// big-endian. The numbers count up from 0, one per event.
//
// Every C++ log read goes through this, not lcm::LogFile (which the
// recorder, logger/run_recorder.cc, still uses to write). liblcm 1.3.1's
// reader, lcm_eventlog_read_next_event in lcm/eventlog.c (tag v1.3.1 of
// github.com/lcm-proj/lcm), searches byte by byte for the next sync word,
// callocs an event's data by its length field as `datalen + 1` (an int:
// 0x7FFFFFFF wraps), never checks that calloc, and drops a whole event
// when the 4 bytes after it are not a sync word. Measured with a 10-line
// reader (readNextEvent until NULL) on three 38-byte events:
//   junk after the last event   2 events read, "Invalid header after log data"
//   last data length 0x7FFFFFFF  SIGSEGV (calloc fails, fread into NULL)
//   last data length 0x7FFFFFF0 under ulimit -v 500000: SIGSEGV (same)
//   /dev/zero                    no answer (killed by timeout 5 s)
// A header pre-scan that bounds the lengths by the file's size before
// LogFile reads would stop the crashes, but not the dropped event (the
// last whole event before any break is lost), and the file could change
// between the two passes: so the scan reads the events itself (the first
// case is a test, LogScan.KeepsTheLastWholeEventThatLcmLogFileDrops). It
// stops at the first event header that is not one, and no length is
// believed before the bytes it claims are read: memory grows with the
// file's bytes only. docs/exit-codes.md, "marsim-log".
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lockstep/auth.h"
#include "lockstep/node.h"

namespace marsim::logger {

struct ScannedEvent {
  std::int64_t eventnum = 0, timestamp_us = 0, offset = 0;
  std::string channel;
  std::vector<unsigned char> data;
};

struct LogScan {
  std::vector<ScannedEvent> events;  // every whole event before the first break
  std::int64_t size = 0;             // bytes read (the file's size when it is whole events)
  std::string problem;               // empty: the file is whole events, numbered 0, 1, 2, ...
};

// Throws std::runtime_error when the file cannot be read.
LogScan scan_log(const std::string& path);

// Decodes a logged message, false when it does not: its array counts are
// checked against its bytes before lcm-gen's decoder sizes vectors by them
// (lockstep/counts.h), the decoder's throws for a negative string length
// are caught, and the message must fill the event's data (or be followed by
// exactly a MAC: a keyed run's log). Nothing is allocated beyond the data.
template <class M>
bool decode_logged(const ScannedEvent& e, M& m) {
  const auto n = e.data.size();
  if (!lockstep::decode_message(e.data.data(), n, &m)) return false;  // the bus's own checks
  // lcm-gen's decode consumes exactly the message's encoded size.
  const auto used = static_cast<std::size_t>(m.getEncodedSize());
  return used == n || used + lockstep::kMacBytes == n;
}

// A Taylor step whose sizes agree with its coefficients, so that its
// polynomials can be evaluated (in 64 bits: order + 1 does not overflow).
inline bool step_consistent(const taylor_step_t& s) {
  return s.order >= 0 && s.n_vars >= 0 &&
         static_cast<std::int64_t>(s.coefficients.size()) >= s.n_vars * (s.order + std::int64_t{1});
}

}  // namespace marsim::logger
