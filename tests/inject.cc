// marsim-inject: a hostile process on a run's bus, for the tests that what
// it sends is counted and ignored (docs/lockstep.md, "Threat model").
//   marsim-inject SECONDS [--lcm-url URL]
//       malformed messages on every channel for SECONDS: bytes with a wrong
//       fingerprint, well-formed messages cut short, and messages with a
//       valid fingerprint whose string length or array count is negative
//       (lcm-gen's decoders throw on those), and random bodies behind each
//       channel's own fingerprint, up to 70 kB
//   marsim-inject far-ticks RUN_ID [--lcm-url URL]
//       once the run is at frame 5: 100 ticks with the run's id, frames far
//       ahead (some final) and negative
//   marsim-inject each-kind RUN_ID [--lcm-url URL]
//       once the run is at frame 5: one forged message of each kind with the
//       run's id for a frame far ahead (tick, ack, command, atmosphere,
//       Taylor step, event), a summary, an abort of another run, an ack
//       from no participant, a query whose height is not a number
//   marsim-inject engine-off RUN_ID [N] [--lcm-url URL]
//       follows the run and sends N (20) engine-off commands with its id,
//       each for the frame about to be ticked, from the first frame on,
//       until N are sent or the run ended
//   marsim-inject bad-atmosphere RUN_ID [N] [--lcm-url URL]
//       likewise N (20) atmosphere models that decode but cannot be flown
//       (sections that do not meet, a degree beyond any fit's)
// None has a key: in a keyed run all of it is unauthenticated.
#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "marsim/version.h"
#include "lockstep/node.h"
#include "marsim/abort_t.hpp"
#include "marsim/atmosphere_query_t.hpp"
#include "marsim/atmosphere_model_t.hpp"
#include "marsim/frame_ack_t.hpp"
#include "marsim/frame_tick_t.hpp"
#include "marsim/guidance_command_t.hpp"
#include "marsim/event_t.hpp"
#include "marsim/run_summary_t.hpp"
#include "marsim/taylor_step_t.hpp"

namespace {

template <class Msg>
std::vector<unsigned char> encoded(const Msg& m) {
  std::vector<unsigned char> b(m.getEncodedSize());
  m.encode(b.data(), 0, static_cast<int>(b.size()));
  return b;
}

// Overwrites the big-endian int32 at `offset` (after the 8-byte fingerprint).
void put_int32(std::vector<unsigned char>& b, size_t offset, std::int32_t v) {
  const auto u = static_cast<std::uint32_t>(v);
  for (int i = 0; i < 4; ++i) b[offset + i] = static_cast<unsigned char>(u >> (24 - 8 * i));
}

using Clock = std::chrono::steady_clock;
constexpr double kWaitForRunS = 30.0;

// Follows one run's ticks and Taylor steps on the bus (any process can
// decode them: a MAC does not hide anything).
struct Follower {
  lcm::LCM& lcm;
  std::int64_t run_id;
  bool have_tick = false;
  marsim::frame_tick_t tick{};
  std::function<void(const marsim::frame_tick_t&)> on_tick = [](const marsim::frame_tick_t&) {};
  std::function<void(const marsim::taylor_step_t&)> on_step = [](const marsim::taylor_step_t&) {};

  Follower(lcm::LCM& l, std::int64_t id) : lcm(l), run_id(id) {
    lcm.subscribeFunction(marsim::lockstep::kTick, &Follower::got_tick, this);
    lcm.subscribeFunction(marsim::lockstep::kTaylor, &Follower::got_step, this);
  }
  static void got_tick(const lcm::ReceiveBuffer* rb, const std::string&, Follower* f) {
    marsim::frame_tick_t t;
    if (t.decode(rb->data, 0, rb->data_size) < 0 || t.run_id != f->run_id) return;
    f->tick = t;
    f->have_tick = true;
    f->on_tick(t);
  }
  static void got_step(const lcm::ReceiveBuffer* rb, const std::string&, Follower* f) {
    marsim::taylor_step_t s;
    try {
      if (s.decode(rb->data, 0, rb->data_size) < 0 || s.run_id != f->run_id) return;
    } catch (const std::exception&) {
      return;
    }
    f->on_step(s);
  }
  // Handles messages until done() or the deadline; whether done().
  bool run_until(const std::function<bool()>& done, double seconds) {
    const auto end = Clock::now() + std::chrono::duration<double>(seconds);
    while (!done() && Clock::now() < end) lcm.handleTimeout(50);
    return done();
  }
};

template <class Msg>
void send(lcm::LCM& lcm, const char* channel, const Msg& m) {
  lcm.publish(channel, &m);
  std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

int far_ticks(lcm::LCM& lcm, std::int64_t run_id) {
  Follower f(lcm, run_id);
  if (!f.run_until([&] { return f.have_tick && f.tick.frame >= 5; }, kWaitForRunS)) {
    std::fprintf(stderr, "marsim-inject: saw no tick of run %lld\n", static_cast<long long>(run_id));
    return 1;
  }
  const std::int64_t k = f.tick.frame;
  int sent = 0;
  for (int i = 0; i < 100; ++i) {
    marsim::frame_tick_t t = f.tick;
    t.frame = i < 60 ? k + 1000 + i : i < 70 ? std::numeric_limits<std::int64_t>::max() - i
                                              : i < 80 ? std::numeric_limits<std::int64_t>::min() + i
                                                       : -2 - i;
    t.state.frame = t.frame;
    t.t_s = static_cast<double>(t.frame) * t.period_s;
    t.is_final = i % 10 == 0;
    t.prev_telemetry_count = 1000 + i;
    send(lcm, marsim::lockstep::kTick, t);
    ++sent;
  }
  std::printf("marsim-inject: %d forged ticks sent at frame %lld\n", sent, static_cast<long long>(k));
  return 0;
}

int each_kind(lcm::LCM& lcm, std::int64_t run_id) {
  Follower f(lcm, run_id);
  if (!f.run_until([&] { return f.have_tick && f.tick.frame >= 5; }, kWaitForRunS)) {
    std::fprintf(stderr, "marsim-inject: saw no tick of run %lld\n", static_cast<long long>(run_id));
    return 1;
  }
  namespace ls = marsim::lockstep;
  const std::int64_t far = f.tick.frame + 1000;
  marsim::frame_tick_t t = f.tick;
  t.frame = t.state.frame = far;
  send(lcm, ls::kTick, t);
  marsim::frame_ack_t a{};
  a.run_id = run_id;
  a.frame = far;
  a.participant = "logger";
  send(lcm, ls::kAck, a);
  a.frame = f.tick.frame;
  a.participant = "intruder";
  send(lcm, ls::kAck, a);
  marsim::guidance_command_t c{};
  c.run_id = run_id;
  c.frame = far;
  c.engine_on = false;
  c.cutoff_t_s = -1;
  send(lcm, ls::kCommand, c);
  marsim::atmosphere_model_t m{};
  m.run_id = run_id;
  m.frame = far;
  send(lcm, ls::kAtmosphere, m);
  marsim::taylor_step_t s{};
  s.run_id = run_id;
  s.frame = far;
  send(lcm, ls::kTaylor, s);
  marsim::event_t e{};
  e.run_id = run_id;
  e.frame = far;
  e.kind = "impact";
  send(lcm, ls::kEvent, e);
  marsim::run_summary_t sum{};
  sum.run_id = run_id;
  sum.summary_json = "{\"forged\": true}\n";
  send(lcm, ls::kSummary, sum);
  marsim::abort_t ab{};
  ab.run_id = run_id + 1;
  ab.participant = "intruder";
  ab.reason = "forged abort of another run";
  send(lcm, ls::kAbort, ab);
  marsim::atmosphere_query_t q{};
  q.request_id = 1;
  q.height_km = std::nan("");
  send(lcm, ls::kAtmQuery, q);
  std::printf("marsim-inject: one forged message of each kind sent at frame %lld\n",
              static_cast<long long>(f.tick.frame));
  return 0;
}

// An atmosphere that decodes but cannot be flown: two sections that do not
// meet, the second's degree beyond any fit's.
marsim::atmosphere_model_t unusable_atmosphere(std::int64_t run_id, std::int64_t frame) {
  marsim::atmosphere_model_t m{};
  m.run_id = run_id;
  m.frame = frame;
  m.mu_m3_s2 = 4.28e13;
  m.radius_m = 3.396e6;
  m.gas_constant_J_kgK = 191.8;
  m.gamma = 1.3;
  m.n_sections = 2;
  m.h_lo_m = {0.0, 5e4};
  m.h_hi_m = {1e4, 4e4};
  m.t_mid_m = {5e3, 4.5e4};
  m.t_half_m = {5e3, 5e3};
  m.t_degree = {0, 99};
  m.ln_rho_mid_m = m.t_mid_m;
  m.ln_rho_half_m = m.t_half_m;
  m.ln_rho_degree = {0, 0};
  m.n_coefficients = 4;
  m.coefficients = {200.0, -4.0, 200.0, -6.0};
  return m;
}

// engine-off: forged commands; bad-atmosphere: forged unusable atmospheres,
// each for the frame about to be ticked.
int follow_and_forge(lcm::LCM& lcm, std::int64_t run_id, int n, bool atmosphere) {
  Follower f(lcm, run_id);
  int sent = 0;
  auto forge = [&](std::int64_t frame) {
    if (sent >= n || !f.have_tick || f.tick.is_final) return;
    if (atmosphere) {
      const marsim::atmosphere_model_t m = unusable_atmosphere(run_id, frame);
      lcm.publish(marsim::lockstep::kAtmosphere, &m);
      ++sent;
      return;
    }
    marsim::guidance_command_t c{};
    c.run_id = run_id;
    c.frame = frame;
    c.t_s = static_cast<double>(frame) * f.tick.period_s;
    c.engine_on = false;
    c.cutoff_t_s = -1;
    c.throttle = 1;
    lcm.publish(marsim::lockstep::kCommand, &c);
    ++sent;
  };
  // The first Taylor step of frame j comes just before tick j+1: a command
  // for j+1 sent then is queued at the clock before guidance can answer.
  f.on_step = [&](const marsim::taylor_step_t& s) {
    if (s.index == 0) forge(s.frame + 1);
  };
  f.on_tick = [&](const marsim::frame_tick_t& t) {
    if (t.frame >= 0) forge(t.frame);
  };
  // An unkeyed run may end (the engine off, the vehicle falls) before all n.
  f.run_until([&] { return sent >= n || (f.have_tick && f.tick.is_final); }, kWaitForRunS);
  std::printf("marsim-inject: %d forged %s sent%s\n", sent,
              atmosphere ? "unusable atmospheres" : "engine-off commands", sent < n ? " (the run ended first)" : "");
  return sent > 0 ? 0 : 1;
}

// The malformed messages of the flood: a valid command cut short, with a
// wrong fingerprint, noise; valid fingerprints with hostile counts.
struct Malformed {
  std::vector<unsigned char> ok, wrong_fingerprint, noise;
  std::vector<unsigned char> abort_empty_string, taylor_negative, atmosphere_negative;
};

Malformed malformed_messages() {
  Malformed mm;
  // A valid command, then its truncated and corrupted versions.
  marsim::guidance_command_t c{};
  c.run_id = 7;
  mm.ok.resize(c.getEncodedSize());
  c.encode(mm.ok.data(), 0, static_cast<int>(mm.ok.size()));
  mm.wrong_fingerprint = mm.ok;
  mm.wrong_fingerprint[0] ^= 0xff;
  mm.noise.resize(64);
  for (size_t i = 0; i < mm.noise.size(); ++i) mm.noise[i] = static_cast<unsigned char>(i * 37 + 11);
  // Valid fingerprints, hostile counts: an abort whose participant string
  // has length 0, a Taylor step with n_coefficients = -1, an atmosphere
  // with n_sections = -1 (offsets from the .lcm field order).
  marsim::abort_t a{};
  a.run_id = 7;
  mm.abort_empty_string = encoded(a);
  put_int32(mm.abort_empty_string, 8 + 8, 0);
  marsim::taylor_step_t ts{};
  mm.taylor_negative = encoded(ts);
  put_int32(mm.taylor_negative, 8 + 8 + 8 + 4 + 8 + 8 + 4 + 4, -1);
  marsim::atmosphere_model_t am{};
  mm.atmosphere_negative = encoded(am);
  put_int32(mm.atmosphere_negative, 8 + 8 * 3 + 8 * 2 + 1 + 8 * 4, -1);
  return mm;
}

// Malformed messages on every channel for `seconds`, in rounds 20 ms apart.
int flood_malformed(lcm::LCM& lcm, double seconds) {
  const Malformed mm = malformed_messages();
  const struct {
    const char* channel;
    const std::vector<unsigned char>* bytes;
  } hostile[] = {{marsim::lockstep::kAbort, &mm.abort_empty_string},
                 {marsim::lockstep::kTaylor, &mm.taylor_negative},
                 {marsim::lockstep::kAtmosphere, &mm.atmosphere_negative}};
  const char* channels[] = {marsim::lockstep::kTick, marsim::lockstep::kAck, marsim::lockstep::kCommand,
                            marsim::lockstep::kAtmosphere, marsim::lockstep::kTaylor, marsim::lockstep::kEvent,
                            marsim::lockstep::kSummary, marsim::lockstep::kAbort};
  // Random bodies behind each channel's own fingerprint (the first 8 bytes
  // of its type), of random lengths up to 2 kB, and every tenth round one of
  // 70 kB (fragmented by udpm): they ended in liblcm's ringbuffer assertion.
  const std::pair<const char*, std::vector<unsigned char>> typed[] = {
      {marsim::lockstep::kTick, encoded(marsim::frame_tick_t{})},
      {marsim::lockstep::kAck, encoded(marsim::frame_ack_t{})},
      {marsim::lockstep::kCommand, encoded(marsim::guidance_command_t{})},
      {marsim::lockstep::kAtmosphere, encoded(marsim::atmosphere_model_t{})},
      {marsim::lockstep::kTaylor, encoded(marsim::taylor_step_t{})},
      {marsim::lockstep::kEvent, encoded(marsim::event_t{})},
      {marsim::lockstep::kSummary, encoded(marsim::run_summary_t{})},
      {marsim::lockstep::kAbort, encoded(marsim::abort_t{})}};
  std::mt19937_64 rng(20261213);
  auto random_body = [&](const std::vector<unsigned char>& of, size_t n) {
    std::vector<unsigned char> b(of.begin(), of.begin() + 8);
    for (size_t i = 0; i < n; ++i) b.push_back(static_cast<unsigned char>(rng()));
    return b;
  };
  long sent = 0, round = 0;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    for (const auto& [ch, of] : typed) {
      const auto body = random_body(of, ++round % 10 == 0 ? 70000 : rng() % 2048);
      lcm.publish(ch, body.data(), static_cast<unsigned>(body.size()));
      ++sent;
    }
    for (const char* ch : channels) {
      lcm.publish(ch, mm.ok.data(), static_cast<unsigned>(mm.ok.size() / 2));  // truncated
      lcm.publish(ch, mm.wrong_fingerprint.data(), static_cast<unsigned>(mm.wrong_fingerprint.size()));
      lcm.publish(ch, mm.noise.data(), static_cast<unsigned>(mm.noise.size()));
      sent += 3;
    }
    for (const auto& h : hostile) {
      lcm.publish(h.channel, h.bytes->data(), static_cast<unsigned>(h.bytes->size()));
      ++sent;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::printf("marsim-inject: %ld malformed messages sent\n", sent);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (marsim::answer_version(argc, argv, "marsim-inject")) return 0;
  if (marsim::answer_help(argc, argv,
                          "usage: marsim-inject SECONDS [--lcm-url URL]\n"
                          "       marsim-inject far-ticks RUN_ID [--lcm-url URL]\n"
                          "       marsim-inject each-kind RUN_ID [--lcm-url URL]\n"
                          "       marsim-inject engine-off RUN_ID [N] [--lcm-url URL]\n"
                          "       marsim-inject bad-atmosphere RUN_ID [N] [--lcm-url URL]\n"
                          "  a hostile process on a run's bus (see the comment at the top of tests/inject.cc)\n"))
    return 0;
  std::vector<std::string> pos;
  std::string url;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--lcm-url") && i + 1 < argc) url = argv[++i];
    else pos.push_back(argv[i]);
  }
  lcm::LCM lcm(url);
  if (!lcm.good()) return 1;
  const std::string mode = pos.empty() ? "3" : pos[0];
  if (mode == "far-ticks" || mode == "each-kind" || mode == "engine-off" || mode == "bad-atmosphere") {
    if (pos.size() < 2) {
      std::fprintf(stderr, "marsim-inject: %s needs the run id\n", mode.c_str());
      return 2;
    }
    const std::int64_t run_id = std::strtoll(pos[1].c_str(), nullptr, 10);
    if (mode == "far-ticks") return far_ticks(lcm, run_id);
    if (mode == "each-kind") return each_kind(lcm, run_id);
    return follow_and_forge(lcm, run_id, pos.size() > 2 ? std::atoi(pos[2].c_str()) : 20, mode == "bad-atmosphere");
  }
  return flood_malformed(lcm, std::atof(mode.c_str()));
}
