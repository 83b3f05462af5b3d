// The logger's frame assembly: whatever order and however often messages
// arrive, each frame is written once, complete, in the canonical order.
#include "logger/frame_log.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace marsim::logger {
namespace {

frame_tick_t tick(std::int64_t k, int prev_steps, int prev_events) {
  frame_tick_t t{};
  t.frame = k;
  t.t_s = 2.0 * k;
  t.prev_telemetry_count = prev_steps;
  t.prev_event_count = prev_events;
  return t;
}

RawMessage msg(const std::string& name, double t) { return {name, {1, 2, 3}, t}; }

struct Recorded {
  std::vector<std::string> channels;
  std::vector<std::int64_t> rows;
};

TEST(FrameLog, WritesEachFrameOnceCompleteAndInCanonicalOrder) {
  Recorded rec;
  FrameLog log([&](const RawMessage& m) { rec.channels.push_back(m.channel); },
               [&](const frame_tick_t& t) { rec.rows.push_back(t.frame); });
  // Frame 0 has two Taylor steps and one event between them; its messages
  // arrive backwards, some twice.
  log.add_event(0, 0, msg("E0", 0.5));
  log.add_taylor_step(0, 1, msg("T1", 1.0));
  log.add_taylor_step(0, 1, msg("T1", 1.0));
  log.add_atmosphere(0, msg("A", 0));
  log.add_tick(tick(0, 0, 0));
  log.add_command(0, msg("C", 0));
  EXPECT_EQ(log.flush_ready(), 0);  // frame 1's tick (with frame 0's counts) not here yet
  log.add_tick(tick(1, 2, 1));
  EXPECT_EQ(log.flush_ready(), 0);  // one Taylor step still missing
  log.add_taylor_step(0, 0, msg("T0", 0.0));
  EXPECT_EQ(log.flush_ready(), 1);
  EXPECT_EQ(log.written(), 0);
  const std::vector<std::string> want{"MARSIM_TICK", "C", "A", "T0", "E0", "T1"};
  EXPECT_EQ(rec.channels, want);
  EXPECT_EQ(rec.rows, std::vector<std::int64_t>{0});
  // Resends of a written frame change nothing.
  log.add_command(0, msg("C", 0));
  log.add_taylor_step(0, 0, msg("T0", 0.0));
  log.add_tick(tick(0, 0, 0));
  EXPECT_EQ(log.flush_ready(), 0);
  EXPECT_EQ(rec.channels.size(), want.size());
  // The last frame: its tick, then the summary.
  log.add_command(1, msg("C", 2));
  log.add_atmosphere(1, msg("A", 2));
  frame_tick_t last = tick(2, 0, 0);
  last.is_final = true;
  log.add_tick(last);
  EXPECT_EQ(log.flush_ready(), 1);
  run_summary_t s{};
  s.summary_json = "{}";
  log.finish(2, s);
  const std::vector<std::string> tail(rec.channels.end() - 5, rec.channels.end());
  EXPECT_EQ(tail, (std::vector<std::string>{"MARSIM_TICK", "C", "A", "MARSIM_TICK", "MARSIM_SUMMARY"}));
  EXPECT_EQ(rec.rows, (std::vector<std::int64_t>{0, 1, 2}));
}

// Forged messages with the run's id (docs/lockstep.md, "Threat model"):
// for a frame far ahead they are refused and not stored; a Taylor step or
// event with an index the next tick does not count can neither hold the
// frame back (the logger's deadlock) nor get into the log.
TEST(FrameLog, RefusesFarFramesAndIgnoresUncountedIndices) {
  Recorded rec;
  FrameLog log([&](const RawMessage& m) { rec.channels.push_back(m.channel); },
               [&](const frame_tick_t& t) { rec.rows.push_back(t.frame); });
  const std::int64_t far = -1 + FrameLog::kFrameWindow + 1;  // past the window after written() = -1
  EXPECT_FALSE(log.add_tick(tick(far, 0, 0)));
  EXPECT_FALSE(log.add_command(far, msg("C", 0)));
  EXPECT_FALSE(log.add_atmosphere(far, msg("A", 0)));
  EXPECT_FALSE(log.add_taylor_step(far, 0, msg("T", 0)));
  EXPECT_FALSE(log.add_event(far, 0, msg("E", 0)));
  EXPECT_FALSE(log.add_taylor_step(0, -1, msg("T", 0)));
  EXPECT_TRUE(log.add_tick(tick(far - 1, 0, 0)));  // inside: stored
  // Frame 0 with one real step and a forged step and event beyond the counts.
  log.add_tick(tick(0, 0, 0));
  log.add_command(0, msg("C", 0));
  log.add_atmosphere(0, msg("A", 0));
  log.add_taylor_step(0, 0, msg("T0", 0.0));
  log.add_taylor_step(0, 5, msg("FORGED", 0.1));
  log.add_event(0, 0, msg("FORGED", 0.2));
  log.add_tick(tick(1, 1, 0));
  EXPECT_EQ(log.flush_ready(), 1);
  EXPECT_EQ(rec.channels, (std::vector<std::string>{"MARSIM_TICK", "C", "A", "T0"}));
}

}  // namespace
}  // namespace marsim::logger
