// scan_log against logs whose structure is known by construction: written
// with liblcm's writer, then cut, doubled or spoilt byte by byte.
#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "logger/log_scan.h"

namespace marsim::logger {
namespace {

std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + "/log_scan_test_" + name + ".lcmlog";
}

// Three events on channel "C" of 10, 0 and 5 data bytes (each byte its index).
std::string write_log(const std::string& name) {
  const std::string path = temp_path(name);
  lcm::LogFile log(path, "w");
  for (int n : {10, 0, 5}) {
    std::vector<unsigned char> d(n);
    for (int i = 0; i < n; ++i) d[i] = static_cast<unsigned char>(i);
    lcm::LogEvent ev;
    ev.eventnum = 0;
    ev.timestamp = 1000 * n;
    ev.channel = "C";
    ev.datalen = n;
    ev.data = d.data();
    EXPECT_EQ(log.writeEvent(&ev), 0);
  }
  return path;
}

std::vector<char> bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void put(const std::string& path, const std::vector<char>& b) {
  std::ofstream(path, std::ios::binary).write(b.data(), static_cast<std::streamsize>(b.size()));
}

constexpr long kHeader = 28;  // sync, number, timestamp, two lengths

TEST(LogScan, WholeLogIsThreeNumberedEvents) {
  const LogScan s = scan_log(write_log("whole"));
  EXPECT_EQ(s.problem, "");
  ASSERT_EQ(s.events.size(), 3u);
  EXPECT_EQ(s.size, 3 * (kHeader + 1) + 10 + 0 + 5);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(s.events[i].eventnum, i);
  EXPECT_EQ(s.events[2].timestamp_us, 5000);
  EXPECT_EQ(s.events[0].data.size(), 10u);
  EXPECT_EQ(s.events[0].data[9], 9);
}

TEST(LogScan, CutAnywhereInsideTheLastEventIsTruncated) {
  const std::vector<char> b = bytes(write_log("cut"));
  const long last = 2 * (kHeader + 1) + 10;  // where the third event starts
  for (long cut = last + 1; cut < static_cast<long>(b.size()); ++cut) {
    put(temp_path("cut_n"), std::vector<char>(b.begin(), b.begin() + cut));
    const LogScan s = scan_log(temp_path("cut_n"));
    EXPECT_EQ(s.events.size(), 2u) << cut;
    EXPECT_EQ(s.problem.rfind("truncated:", 0), 0u) << cut << ": " << s.problem;
  }
}

TEST(LogScan, TwoLogsInOneFileAreMixed) {
  std::vector<char> b = bytes(write_log("twice"));
  const std::vector<char> again = b;
  b.insert(b.end(), again.begin(), again.end());
  put(temp_path("twice2"), b);
  const LogScan s = scan_log(temp_path("twice2"));
  EXPECT_EQ(s.events.size(), 3u);
  EXPECT_EQ(s.problem.rfind("mixed: a second log starts at byte " + std::to_string(again.size()), 0), 0u) << s.problem;
}

TEST(LogScan, ForeignBytesBetweenEventsAreCorrupt) {
  std::vector<char> b = bytes(write_log("junk"));
  b.insert(b.begin() + kHeader + 1 + 10, {'x', 'y'});
  put(temp_path("junk2"), b);
  const LogScan s = scan_log(temp_path("junk2"));
  EXPECT_EQ(s.events.size(), 1u);
  EXPECT_EQ(s.problem.rfind("corrupt: no event at byte " + std::to_string(kHeader + 1 + 10), 0), 0u) << s.problem;
}

// /dev/zero is endless: the scan gives up at its first header (no sync
// word) instead of reading it all (the previous scan read the whole file
// before looking at it, and never ended).
TEST(LogScan, DevZeroStopsAtTheFirstHeader) {
  const LogScan s = scan_log("/dev/zero");
  EXPECT_TRUE(s.events.empty());
  EXPECT_EQ(s.size, kHeader);
  EXPECT_EQ(s.problem.rfind("corrupt: no event at byte 0", 0), 0u) << s.problem;
}

// A data length of 2^31 - 1 in a file of a few bytes costs those bytes
// only: it is not believed before the bytes it claims are read.
TEST(LogScan, ALengthBeyondTheFileIsTruncatedWithoutAllocatingIt) {
  std::vector<char> b = bytes(write_log("huge"));
  const long last = 2 * (kHeader + 1) + 10;  // the last event, its data length at +24
  for (int i = 0; i < 4; ++i) b[last + 24 + i] = static_cast<char>(i == 0 ? 0x7F : 0xFF);
  put(temp_path("huge2"), b);
  const LogScan s = scan_log(temp_path("huge2"));
  EXPECT_EQ(s.events.size(), 2u);
  EXPECT_EQ(s.size, static_cast<std::int64_t>(b.size()));
  EXPECT_EQ(s.problem.rfind("truncated: the event at byte " + std::to_string(last), 0), 0u) << s.problem;
}

// A length field made larger runs over the next event: that is no cut.
TEST(LogScan, ALengthRunningOverTheNextEventIsCorrupt) {
  std::vector<char> b = bytes(write_log("longer"));
  b[kHeader - 2] = 1;  // the first event's data length (its last two bytes): 10 -> 268, beyond the file
  b[kHeader - 1] = 12;
  put(temp_path("longer2"), b);
  const LogScan s = scan_log(temp_path("longer2"));
  EXPECT_TRUE(s.events.empty());
  EXPECT_EQ(s.problem, "corrupt: the event at byte 0 claims " + std::to_string(kHeader + 1 + 256 + 12) +
                           " bytes, but another event starts at byte " + std::to_string(kHeader + 1 + 10) +
                           " (a changed length, or two logs spliced)");
}

// A Taylor step claiming 2^31 - 1 coefficients behind a valid fingerprint
// does not decode (lcm-gen's decoder would resize its vector first: 16 GB),
// nor does a message with bytes after it other than a MAC's.
TEST(LogScan, DecodeLoggedChecksCountsAndSize) {
  taylor_step_t step{};
  step.order = 1;
  step.n_vars = 1;
  step.n_coefficients = 2;
  step.coefficients = {1.0, 2.0};
  ScannedEvent e;
  e.data.resize(static_cast<std::size_t>(step.getEncodedSize()));
  ASSERT_EQ(step.encode(e.data.data(), 0, static_cast<int>(e.data.size())), static_cast<int>(e.data.size()));
  taylor_step_t got;
  EXPECT_TRUE(decode_logged(e, got));
  EXPECT_TRUE(step_consistent(got));
  ScannedEvent with_mac = e, with_junk = e, huge = e;
  with_mac.data.resize(e.data.size() + lockstep::kMacBytes);
  EXPECT_TRUE(decode_logged(with_mac, got));
  with_junk.data.push_back(0);
  EXPECT_FALSE(decode_logged(with_junk, got));
  // n_coefficients, before the array and the kind ("": its length and NUL, 5 bytes).
  const std::size_t count_at = e.data.size() - 5 - 2 * sizeof(double) - 4;
  huge.data[count_at] = 0x7F;
  EXPECT_FALSE(decode_logged(huge, got));
}

// Why the scan is not lcm::LogFile (log_scan.h): on the same log with 8
// junk bytes after its three whole events, liblcm 1.3.1's reader returns
// two (it drops an event whose next 4 bytes are not a sync word), the scan
// all three and where the 8 bytes (too few for a header) start. Should
// liblcm stop dropping it, this fails: then see whether LogFile behind a
// length pre-scan would do.
TEST(LogScan, KeepsTheLastWholeEventThatLcmLogFileDrops) {
  std::vector<char> b = bytes(write_log("tail"));
  const long whole = static_cast<long>(b.size());
  b.insert(b.end(), {'g', 'a', 'r', 'b', 'a', 'g', 'e', '!'});
  put(temp_path("tail2"), b);
  lcm::LogFile log(temp_path("tail2"), "r");
  ASSERT_TRUE(log.good());
  int read_by_lcm = 0;
  testing::internal::CaptureStderr();  // liblcm says "Invalid header after log data"
  while (log.readNextEvent() != nullptr) ++read_by_lcm;
  testing::internal::GetCapturedStderr();
  EXPECT_EQ(read_by_lcm, 2);
  const LogScan s = scan_log(temp_path("tail2"));
  EXPECT_EQ(s.events.size(), 3u);
  EXPECT_EQ(s.problem, "truncated: an event header cut at byte " + std::to_string(whole) + " (8 bytes left)");
}

}  // namespace
}  // namespace marsim::logger
