// The lockstep protocol end to end in one process: a clock and two
// participants (one answering with a message of its own, one only
// acknowledging) on threads over the in-memory bus, under loss,
// duplication, reordering, a late joiner, a silent participant, a long
// frame (the clock's heartbeat), an abort,
// and forged or out-of-window packets (docs/lockstep.md). Each run takes
// milliseconds; the timeouts are short.
#include <gtest/gtest.h>

#include "lockstep/exit_codes.h"
#include "protocol_harness.h"

namespace marsim::lockstep::test {
namespace {

void expect_whole(const RunResult& r, std::int64_t frames) {
  EXPECT_EQ(r.clock_rc, 0);
  EXPECT_EQ(r.answerer_rc, 0);
  EXPECT_EQ(r.acker_rc, 0);
  EXPECT_EQ(r.report.frames, frames);
  EXPECT_EQ(r.statuses, expected_statuses(frames));  // each frame flew its own answer
  for (std::int64_t k = 0; k < static_cast<std::int64_t>(r.answer_frames.size()); ++k)
    EXPECT_EQ(r.answer_frames[static_cast<std::size_t>(k)], k);
  EXPECT_TRUE(r.aborts.empty());
}

TEST(Clock, RunsEveryFrameToTheFinalTick) {
  MemoryBus bus;
  RunSetup s;
  s.frames = 20;
  const RunResult r = run_protocol(bus, s);
  expect_whole(r, 20);
  EXPECT_EQ(bus.published(kAbort), 0);
  // 3 telemetry messages and one event a frame, each sent at least once.
  EXPECT_GE(bus.published(kTaylor), 3 * 20);
  EXPECT_GE(bus.published(kEvent), 20);
  EXPECT_GE(bus.published(kSummary), 1);
}

TEST(Clock, SurvivesTheLossOfAFifthOfAllMessages) {
  MemoryBus bus;
  bus.set_fault(random_fault(7, [](double u) { return MemoryBus::Delivery{u < 0.2 ? 0 : 1, 0.0}; }));
  RunSetup s;
  s.frames = 20;
  expect_whole(run_protocol(bus, s), 20);
}

TEST(Clock, TakesEachAnswerOnceWhenEveryMessageArrivesTwice) {
  MemoryBus bus;
  bus.set_fault([](const MemoryBus::Packet&, const std::string&) { return MemoryBus::Delivery{2, 0.0}; });
  RunSetup s;
  s.frames = 10;
  expect_whole(run_protocol(bus, s), 10);
}

TEST(Clock, FliesTheRightAnswersWhenMessagesOvertakeEachOther) {
  MemoryBus bus;
  // A third of the messages arrive up to 15 ms late, after resends and
  // later frames' messages.
  bus.set_fault(random_fault(3, [](double u) { return MemoryBus::Delivery{1, u < 0.33 ? u * 0.045 : 0.0}; }));
  RunSetup s;
  s.frames = 15;
  expect_whole(run_protocol(bus, s), 15);
}

TEST(Clock, WaitsForAParticipantThatSubscribesAfterTheHandshakeBegan) {
  MemoryBus bus;
  RunSetup s;
  s.acker_start_delay_s = 0.2;  // four handshake ticks go unheard
  expect_whole(run_protocol(bus, s), 5);
  // The handshake tick went out again until the late one heard it: at least
  // one before it subscribed and one after, beside the run's 5 frame ticks
  // and the final one (with no late joiner one handshake tick can do).
  EXPECT_GE(bus.published(kTick), 2 + 5 + 1);
}

TEST(Clock, AbortsNamingASilentParticipantAfterItsTimeout) {
  MemoryBus bus;
  RunSetup s;
  s.frames = 10;
  s.clock.timeout_s = 0.2;
  s.acker_answers = [](std::int64_t frame) { return frame < 3; };
  const double t0 = now_s();
  const RunResult r = run_protocol(bus, s);
  EXPECT_EQ(r.clock_rc, exit_code::kExitAbort);
  EXPECT_EQ(r.answerer_rc, exit_code::kExitLost);
  EXPECT_EQ(r.acker_rc, exit_code::kExitLost);
  EXPECT_EQ(r.statuses, expected_statuses(3));  // frames 0-2 flown, then frame 3 waited on
  ASSERT_FALSE(r.aborts.empty());
  EXPECT_EQ(r.aborts.front(), "integrator: no answer from acker for 0.2 s (frame 3, t = 6.000 s)");
  EXPECT_LT(now_s() - t0, 1.0);
}

// A frame whose work takes three participant timeouts: the clock's
// heartbeat (the frame's tick again, every timeout / 4 at most) keeps the
// participants waiting, and the run is whole. The same frame without the
// heartbeat is a lost clock: the participants give up, naming it.
TEST(Clock, ALongFrameIsNotALostClock) {
  for (const bool beats : {true, false}) {
    MemoryBus bus;
    RunSetup s;
    s.frames = 4;
    s.clock.timeout_s = 0.4;
    s.participant.timeout_s = 0.4;
    s.long_frame = {1, 1.2, beats};
    const RunResult r = run_protocol(bus, s);
    if (beats) {
      expect_whole(r, 4);
      continue;
    }
    EXPECT_EQ(r.answerer_rc, exit_code::kExitLost);
    EXPECT_EQ(r.acker_rc, exit_code::kExitLost);
    EXPECT_EQ(r.clock_rc, exit_code::kExitAbort);
    ASSERT_FALSE(r.aborts.empty());
    EXPECT_NE(r.aborts.front().find("no tick from the integrator for 0.4 s"), std::string::npos) << r.aborts.front();
  }
}

// A participant whose last work before acknowledging the final tick (the
// logger writing a gigabyte) outlasts its own timeout: it acknowledges,
// lingers and exits 0. It gave up just after its acknowledgement, and
// its abort ended the run.
TEST(Clock, ALongFinalAcknowledgementIsNotALostClock) {
  MemoryBus bus;
  RunSetup s;
  s.frames = 3;
  s.participant.timeout_s = 0.3;
  s.acker_final_work_s = 0.6;
  const RunResult r = run_protocol(bus, s);
  expect_whole(r, 3);
}

TEST(Clock, AbortsWhenAParticipantNeverJoins) {
  MemoryBus bus;
  RunSetup s;
  s.clock.handshake_min_s = 0.2;
  s.clock.timeout_s = 0.1;
  s.acker_start_delay_s = 0.3;  // after the clock gave up
  s.participant.timeout_s = 0.3;
  const RunResult r = run_protocol(bus, s);
  EXPECT_EQ(r.clock_rc, exit_code::kExitAbort);
  ASSERT_FALSE(r.aborts.empty());
  EXPECT_EQ(r.aborts.front(), "integrator: start-up: no answer from acker within 0.2 s");
  EXPECT_TRUE(r.statuses.empty());
}

TEST(Clock, EndsTheRunOnAParticipantsAbort) {
  MemoryBus bus;
  RunSetup s;
  s.frames = 20;
  s.clock.rate = 100;  // 20 ms a frame: the participant's failure is polled every 50 ms
  s.answerer_failure = [](std::int64_t newest) { return newest >= 4 ? std::string("sensor lost") : std::string(); };
  const RunResult r = run_protocol(bus, s);
  EXPECT_EQ(r.answerer_rc, exit_code::kExitLost);
  EXPECT_EQ(r.clock_rc, exit_code::kExitAbort);
  EXPECT_EQ(r.acker_rc, exit_code::kExitLost);
  ASSERT_FALSE(r.aborts.empty());
  EXPECT_EQ(r.aborts.front(), "answerer: sensor lost");
  EXPECT_GE(r.statuses.size(), 4u);
  EXPECT_LT(r.statuses.size(), 20u);
}

frame_ack_t ack(std::int64_t run_id, std::int64_t frame, const std::string& who, int status) {
  frame_ack_t a;
  a.run_id = run_id;
  a.frame = frame;
  a.participant = who;
  a.status = status;
  return a;
}

// While the run goes: ticks far ahead, answers for frames far ahead (in
// advance of their ticks), another run's answers, an acknowledgement from a
// stranger, and noise; none of them changes what is flown.
void forge(MemoryBus& bus) {
  frame_tick_t far{};
  far.run_id = kRunId;
  far.frame = 1000;
  for (int i = 0; i < 50; ++i) {
    bus.inject(kTick, encode_message(far));
    for (std::int64_t k = 100; k < 105; ++k) bus.inject(kAnswerChannel, encode_message(ack(kRunId, k, "answerer", -7)));
    bus.inject(kAnswerChannel, encode_message(ack(kRunId + 1, i % 5, "answerer", -8)));
    bus.inject(kAck, encode_message(ack(kRunId, i % 5, "stranger", 0)));
    bus.inject(kAnswerChannel, Bytes{1, 2, 3, 4, 5});
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

TEST(Clock, IgnoresForgedAndOutOfWindowPackets) {
  MemoryBus bus;
  RunSetup s;
  s.frames = 20;
  s.clock.rate = 100;  // 20 ms a frame, while the forger sends
  const RunResult r = run_protocol(bus, s, forge);
  expect_whole(r, 20);
  EXPECT_GT(r.clock_malformed, 0);       // the noise
  EXPECT_GT(r.clock_foreign, 0);         // the other run
  EXPECT_GT(r.clock_out_of_window, 0);   // answers ahead, the stranger
  EXPECT_GT(r.answerer_out_of_window, 0);  // the tick of frame 1000
}

TEST(Clock, WithAKeyIgnoresEveryUnsignedPacket) {
  MemoryBus bus;
  RunSetup s;
  s.frames = 20;
  s.clock.rate = 100;
  s.key = Key{};
  for (std::size_t i = 0; i < s.key->size(); ++i) (*s.key)[i] = static_cast<unsigned char>(i * 7 + 1);
  // Forgeries in the frame the run is at, that would count without a key.
  auto forge_current = [](MemoryBus& b) {
    for (int i = 0; i < 100; ++i) {
      for (std::int64_t k = 0; k < 20; ++k) b.inject(kAnswerChannel, encode_message(ack(kRunId, k, "answerer", -9)));
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  };
  const RunResult r = run_protocol(bus, s, forge_current);
  expect_whole(r, 20);
  EXPECT_GT(r.clock_unauthenticated, 0);
}

}  // namespace
}  // namespace marsim::lockstep::test
