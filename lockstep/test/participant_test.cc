// A participant's start-up wait (docs/lockstep.md, "Across hosts"): before
// the first tick of the run it waits max(timeout, join timeout) for the
// integrator, which may start later on another host; once a tick (the
// handshake's included) has arrived, a silence of the timeout ends it.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <thread>
#include <utility>

#include "lockstep/channels.h"
#include "lockstep/exit_codes.h"
#include "protocol_harness.h"

namespace marsim::lockstep::test {
namespace {

// Runs a lone participant (no clock); returns its exit code and how long it ran [s].
std::pair<int, double> lone_participant(MemoryBus& bus, const ParticipantOptions& opt) {
  MemoryNode node(bus, node_options("guidance", std::nullopt));
  const double t0 = now_s();
  const int rc = run_participant(node, opt, [](const frame_tick_t&, bool) {});
  return {rc, now_s() - t0};
}

// A lone participant gives up after max(timeout, join timeout), not before.
void expect_gives_up_after(double timeout_s, double join_timeout_s) {
  MemoryBus bus;
  ParticipantOptions opt;
  opt.timeout_s = timeout_s;
  opt.join_timeout_s = join_timeout_s;
  const auto [rc, ran_s] = lone_participant(bus, opt);
  EXPECT_EQ(rc, exit_code::kExitLost);
  const double wait_s = std::max(timeout_s, join_timeout_s);
  EXPECT_GE(ran_s, wait_s);
  EXPECT_LT(ran_s, wait_s + 2.5);
}

TEST(Participant, WaitsTheJoinTimeoutForAnIntegratorThatHasNotStarted) { expect_gives_up_after(0.1, 0.6); }

TEST(Participant, WaitsTheTimeoutWhenItIsTheLonger) { expect_gives_up_after(0.5, 0.05); }

TEST(Participant, AfterTheHandshakeTheTimeoutAloneEndsASilence) {
  MemoryBus bus;
  ParticipantOptions opt;
  opt.timeout_s = 0.2;
  opt.join_timeout_s = 30.0;
  std::thread clock([&] {  // one handshake tick, then silence
    MemoryNode node(bus, node_options("integrator", std::nullopt));
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    frame_tick_t t{};
    t.run_id = kRunId;
    t.frame = -1;
    t.state.run_id = kRunId;
    t.state.frame = -1;
    node.publish(kTick, t);
  });
  const auto [rc, ran_s] = lone_participant(bus, opt);
  clock.join();
  EXPECT_EQ(rc, exit_code::kExitLost);
  EXPECT_GE(ran_s, 0.3);  // the tick at 0.1 s, then 0.2 s of silence
  EXPECT_LT(ran_s, 5.0);  // not the join timeout
}

}  // namespace
}  // namespace marsim::lockstep::test
