// A whole lockstep run in one process for the protocol's unit tests: a
// clock and its participants on threads over one MemoryBus. The work is a
// counter: it ends after a number of frames, records the answers it was
// handed, and publishes a few opaque telemetry messages a frame. The
// participants are an "answerer" (a frame_ack_t of its own on TEST_ANSWER,
// status = 10 * frame) and an "acker" (acknowledgements only).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "lockstep/clock.h"
#include "lockstep/memory_bus.h"
#include "lockstep/participant.h"
#include "marsim/abort_t.hpp"
#include "marsim/frame_ack_t.hpp"

namespace marsim::lockstep::test {

inline const char* const kAnswerChannel = "TEST_ANSWER";
inline constexpr std::int64_t kRunId = 42;

// A frame whose work takes long: frame `frame` works for `work_s` of wall
// time, telling the clock it works (working()) every 10 ms when `beats`.
struct LongFrame {
  std::int64_t frame = -1;  // none
  double work_s = 0;
  bool beats = true;
};

class CountingWork : public ClockWork {
 public:
  explicit CountingWork(std::int64_t frames, LongFrame long_frame = {}) : frames_(frames), long_(long_frame) {}
  bool ended() const override { return done_ >= frames_; }
  double t_s() const override { return static_cast<double>(done_) * 2.0; }
  TickState state() const override {
    TickState s{};
    s.t_s = t_s();
    return s;
  }
  void integrate(std::int64_t run_id, std::int64_t frame, double, const Answers& answers, FrameOutput* out,
                 const std::function<void()>& working) override {
    if (frame == long_.frame) {
      const double until = now_s() + long_.work_s;
      while (now_s() < until) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        if (long_.beats) working();
      }
    }
    frame_ack_t a;
    if (!decode_message(answers.at("answerer").data(), answers.at("answerer").size(), &a)) a.status = -1;
    statuses.push_back(a.status);
    answer_frames.push_back(a.frame);
    for (int i = 0; i < 3; ++i) out->telemetry.push_back(step(run_id, frame, i));
    out->events.push_back(step(run_id, frame, 99));
    ++done_;
  }
  Bytes summary(std::int64_t run_id) const override { return step(run_id, done_, -2); }

  std::vector<int> statuses;             // the answerer's status, by frame flown
  std::vector<std::int64_t> answer_frames;

 private:
  static Bytes step(std::int64_t run_id, std::int64_t frame, int index) {
    frame_ack_t m;
    m.run_id = run_id;
    m.frame = frame;
    m.participant = "step";
    m.status = index;
    return encode_message(m);
  }
  std::int64_t frames_;
  LongFrame long_;
  std::int64_t done_ = 0;
};

struct RunSetup {
  std::int64_t frames = 5;
  ClockOptions clock;
  ParticipantOptions participant;
  double acker_start_delay_s = 0.0;               // a late joiner
  std::function<bool(std::int64_t)> acker_answers = [](std::int64_t) { return true; };  // by frame
  std::function<std::string(std::int64_t)> answerer_failure = [](std::int64_t) { return std::string(); };
  std::optional<Key> key;
  LongFrame long_frame;
  double acker_final_work_s = 0.0;  // the acker works this long before acknowledging the final tick
  RunSetup() {
    clock.resend_s = 0.005;
    clock.timeout_s = 1.0;
    clock.handshake_min_s = 1.0;
    participant.timeout_s = 1.5;
    participant.linger_s = 0.05;
    participant.join_timeout_s = 0.0;  // the start-up waits the timeout alone (participant_test: the join)
  }
};

struct RunResult {
  int clock_rc = -1, answerer_rc = -1, acker_rc = -1;
  ClockReport report;
  std::vector<int> statuses;
  std::vector<std::int64_t> answer_frames;
  std::vector<std::string> aborts;  // "participant: reason" heard by a bystander
  long clock_out_of_window = 0, clock_malformed = 0, clock_unauthenticated = 0, clock_foreign = 0;
  long answerer_out_of_window = 0;
};

inline NodeOptions node_options(const std::string& name, const std::optional<Key>& key) {
  NodeOptions o;
  o.name = name;
  o.run_id = kRunId;
  o.key = key;
  return o;
}

inline int run_answerer(MemoryBus& bus, const RunSetup& s, long* out_of_window) {
  MemoryNode node(bus, node_options("answerer", s.key));
  AnswerCache<frame_ack_t> cache;
  std::int64_t newest = -1;
  const int rc = run_participant(
      node, s.participant,
      [&](const frame_tick_t& t, bool fresh) {
        newest = std::max(newest, t.frame);
        answer_tick<frame_ack_t>(node, kAnswerChannel, cache, t, fresh, [&] {
          frame_ack_t a;
          a.run_id = kRunId;
          a.frame = t.frame;
          a.participant = "answerer";
          a.status = static_cast<int>(10 * t.frame);
          return a;
        });
      },
      [] { return true; }, [&] { return s.answerer_failure(newest); });
  *out_of_window = node.out_of_window();
  return rc;
}

inline int run_acker(MemoryBus& bus, const RunSetup& s) {
  if (s.acker_start_delay_s > 0) std::this_thread::sleep_for(std::chrono::duration<double>(s.acker_start_delay_s));
  MemoryNode node(bus, node_options("acker", s.key));
  bool at_tick = false, worked = false;
  return run_participant(
      node, s.participant,
      [&](const frame_tick_t& t, bool) {
        at_tick = t.is_final;
        if (!t.is_final && s.acker_answers(t.frame)) send_ack(node, t.frame);
      },
      // Like the logger: not ready when the final tick comes, then ready
      // after writing its files, a long write hearing nothing meanwhile.
      [&] {
        if (s.acker_final_work_s <= 0 || worked) return true;
        if (at_tick) {
          at_tick = false;
          return false;
        }
        std::this_thread::sleep_for(std::chrono::duration<double>(s.acker_final_work_s));
        worked = true;
        return true;
      });
}

// Runs clock, answerer and acker to their ends; `during(bus)` runs on the
// calling thread meanwhile (injections).
inline RunResult run_protocol(MemoryBus& bus, const RunSetup& s,
                              const std::function<void(MemoryBus&)>& during = nullptr) {
  RunResult r;
  MemoryNode bystander(bus, node_options("bystander", s.key));
  std::mutex aborts_mutex;
  bystander.subscribe<abort_t>(kAbort, [&](const abort_t& a, const lcm::ReceiveBuffer&) {
    std::lock_guard<std::mutex> lock(aborts_mutex);
    r.aborts.push_back(a.participant + ": " + a.reason);
  });
  std::thread answerer([&] { r.answerer_rc = run_answerer(bus, s, &r.answerer_out_of_window); });
  std::thread acker([&] { r.acker_rc = run_acker(bus, s); });
  std::thread clock([&] {
    MemoryNode node(bus, node_options("integrator", s.key));
    CountingWork work(s.frames, s.long_frame);
    const std::vector<Participant> ps{answering<frame_ack_t>("answerer", kAnswerChannel), acknowledging("acker")};
    r.clock_rc = run_clock(node, s.clock, ps, work, &r.report);
    r.statuses = work.statuses;
    r.answer_frames = work.answer_frames;
    r.clock_out_of_window = node.out_of_window();
    r.clock_malformed = node.malformed();
    r.clock_unauthenticated = node.unauthenticated();
    r.clock_foreign = node.foreign();
  });
  if (during) during(bus);
  clock.join();
  answerer.join();
  acker.join();
  bystander.wait_until(now_s() + 0.01, [] { return false; });
  return r;
}

// The answers a whole run of `frames` frames flies: 10 * k for frame k.
inline std::vector<int> expected_statuses(std::int64_t frames) {
  std::vector<int> v;
  for (std::int64_t k = 0; k < frames; ++k) v.push_back(static_cast<int>(10 * k));
  return v;
}

// A fault function drawing from one seeded generator (the bus calls it
// one call at a time).
inline MemoryBus::Fault random_fault(std::uint64_t seed, std::function<MemoryBus::Delivery(double u)> pick) {
  auto rng = std::make_shared<std::mt19937_64>(seed);
  return [rng, pick](const MemoryBus::Packet&, const std::string&) {
    return pick(std::uniform_real_distribution<double>(0.0, 1.0)(*rng));
  };
}

}  // namespace marsim::lockstep::test
