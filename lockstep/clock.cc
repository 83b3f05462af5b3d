#include "lockstep/clock.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <optional>
#include <set>

#include "lockstep/abort.h"
#include "marsim/abort_t.hpp"
#include "marsim/frame_ack_t.hpp"
#include "marsim/frame_tick_t.hpp"
#include "marsim/run_summary_t.hpp"

namespace marsim::lockstep {
namespace {

constexpr int kExitAbort = 4;  // docs/exit-codes.md: a lost participant

// Who answers a frame, and with what: guidance a command, the atmosphere
// server a model, the logger an acknowledgement (it holds frame k-1).
const std::vector<std::string> kParticipants{"guidance", "atmosphere", "logger"};

// Answers this many frames behind the current one are late copies (a
// participant resends its previous answer with each resent tick): heard,
// not counted as ignored.
constexpr std::int64_t kLateFrames = 2;

// A frame's Taylor steps and events go out in bursts of at most kBurst
// messages, at least kBurstGap_s apart (the node's wait polls in whole
// milliseconds: 1-2 ms); the tick (and the summary) after the last burst
// make at most kBurst + 2 back to back, well under the queue. LCM's udpm provider keeps at most 30 (31)
// received messages a subscription has not handled yet and drops the rest,
// so a passive subscriber (lcm-logger, lcm-spy, the live view) that wakes
// up more slowly than a burst arrives loses its tail: lcm-logger captures
// of a Woolley run lost the liftoff event behind lift-off's 31 Taylor steps
// in frame 0 in 7 of 18 tries (0 of 17 with the pacing). Few frames have more than
// kBurst (one in the Woolley run). docs/lockstep.md.
constexpr int kBurst = 16;
constexpr double kBurstGap_s = 1e-3;

template <class M>
void publish_paced(Node& node, const char* channel, const std::vector<M>& msgs, int& sent) {
  for (const auto& m : msgs) {
    if (sent > 0 && sent % kBurst == 0) node.wait_until(now_s() + kBurstGap_s, [] { return false; });
    node.publish(channel, m);
    ++sent;
  }
}

// What the clock has heard. Only answers to the frame it is waiting on are
// taken: a participant answers frame k only after tick k, so a command,
// model or acknowledgement for any other frame is a late copy (behind) or
// not from the run at all (ahead); either way it is counted and ignored,
// never stored, and can not stand in for an answer still to come.
struct Inbox {
  Node* node = nullptr;
  std::int64_t current = -1;                   // the frame waited on (-1: the handshake)
  std::map<std::string, double> last_heard;    // now_s() of each participant's last message
  std::set<std::string> ready;                 // acknowledged the handshake
  std::set<std::string> acked;                 // acknowledged the current frame
  std::optional<guidance_command_t> command;   // the current frame's
  std::optional<atmosphere_model_t> atmosphere;
  std::string abort_reason;

  static bool participant(const std::string& p) {
    return std::find(kParticipants.begin(), kParticipants.end(), p) != kParticipants.end();
  }
  // A message for frame `frame` from a participant: heard (if not far off),
  // and whether it answers the current frame.
  bool take(const std::string& p, std::int64_t frame) {
    if (frame > current || frame < current - kLateFrames) {
      node->count_out_of_window();
      return false;
    }
    last_heard[p] = now_s();
    return frame == current;
  }
  void next_frame(std::int64_t k) {
    current = k;
    acked.clear();
    command.reset();
    atmosphere.reset();
  }
  // Whether participant p still owes an answer to the current frame.
  bool waiting_for(const std::string& p, bool final) const {
    if (final || p == "logger") return !acked.count(p);
    if (p == "guidance") return !command;
    return !atmosphere;
  }
  bool answered(bool final) const {
    for (const auto& p : kParticipants)
      if (waiting_for(p, final)) return false;
    return true;
  }
};

void subscribe(Node& node, Inbox& in, const ClockWork& work) {
  in.node = &node;
  node.subscribe<frame_ack_t>(kAck, [&in](const frame_ack_t& a, const lcm::ReceiveBuffer&) {
    if (!Inbox::participant(a.participant)) {
      in.node->count_out_of_window();
      return;
    }
    if (a.frame == -1) {  // ready: taken at any time (a late copy changes nothing)
      in.last_heard[a.participant] = now_s();
      in.ready.insert(a.participant);
      return;
    }
    if (in.take(a.participant, a.frame)) in.acked.insert(a.participant);
  });
  node.subscribe<guidance_command_t>(kCommand, [&in](const guidance_command_t& c, const lcm::ReceiveBuffer&) {
    if (in.take("guidance", c.frame) && !in.command) in.command = c;
  });
  node.subscribe<atmosphere_model_t>(kAtmosphere, [&in, &work](const atmosphere_model_t& m, const lcm::ReceiveBuffer&) {
    if (!in.take("atmosphere", m.frame) || in.atmosphere) return;
    // Decoded but unusable (sections not contiguous, degrees out of range):
    // counted as malformed and ignored, never flown.
    if (!work.accepts(m)) {
      in.node->count_malformed();
      return;
    }
    in.atmosphere = m;
  });
  const std::string me = node.options().name;
  node.subscribe<abort_t>(kAbort, [&in, me](const abort_t& a, const lcm::ReceiveBuffer&) {
    if (a.participant != me) in.abort_reason = a.participant + " aborted: " + a.reason;
  });
}

int abort_run(Node& node, const std::string& reason) {
  publish_abort(node, reason, "run " + std::to_string(node.options().run_id) + " aborted");
  return kExitAbort;
}

// Start-up: tick frame -1 until every participant is subscribed.
int handshake(Node& node, const ClockOptions& opt, ClockWork& work, Inbox& in) {
  frame_tick_t roll{};
  roll.run_id = node.options().run_id;
  roll.frame = -1;
  roll.period_s = opt.period_s;
  roll.state = work.state();
  roll.state.run_id = roll.run_id;
  roll.state.frame = -1;
  const double start = now_s();
  const double limit = std::max(opt.timeout_s, 10.0);
  while (in.ready.size() < kParticipants.size()) {
    node.publish(kTick, roll);
    node.wait_until(now_s() + 0.05, [&] { return in.ready.size() == kParticipants.size(); });
    if (!in.abort_reason.empty()) return abort_run(node, in.abort_reason);
    if (now_s() - start > limit) {
      std::string missing;
      for (const auto& p : kParticipants)
        if (!in.ready.count(p)) missing += (missing.empty() ? "" : ", ") + p;
      return abort_run(node, "start-up: no answer from " + missing + " within " + std::to_string(limit) + " s");
    }
  }
  return 0;
}

}  // namespace

int run_clock(Node& node, const ClockOptions& opt, ClockWork& work, ClockReport* report) {
  const std::int64_t run_id = node.options().run_id;
  Inbox in;
  subscribe(node, in, work);
  if (int rc = handshake(node, opt, work, in); rc != 0) return rc;

  std::vector<taylor_step_t> prev_telemetry;
  std::vector<event_t> prev_events;
  run_summary_t summary_msg{};
  summary_msg.run_id = run_id;
  const double wall_start = now_s();
  std::int64_t k = 0;
  for (;; ++k) {
    const bool final = work.ended();
    const double t_k = final ? work.t_s() : frame_time(k, opt.period_s);
    if (opt.rate > 0) {
      const double due = wall_start + t_k / opt.rate;
      while (now_s() < due) node.wait_until(due, [] { return false; });
    }
    frame_tick_t tick{};
    tick.run_id = run_id;
    tick.frame = k;
    tick.t_s = t_k;
    tick.period_s = opt.period_s;
    tick.prev_telemetry_count = static_cast<int32_t>(prev_telemetry.size());
    tick.prev_event_count = static_cast<int32_t>(prev_events.size());
    tick.is_final = final;
    tick.state = work.state();
    tick.state.run_id = run_id;
    tick.state.frame = k;
    if (final) {
      summary_msg = work.summary();
      summary_msg.run_id = run_id;
    }

    const double frame_start = now_s();
    for (const auto& p : kParticipants) in.last_heard.emplace(p, frame_start);
    in.next_frame(k);
    bool first = true;
    while (!in.answered(final)) {
      if (!first) {  // a resend: everything the logger may have missed
        int sent = 0;
        publish_paced(node, kTaylor, prev_telemetry, sent);
        publish_paced(node, kEvent, prev_events, sent);
      }
      if (final) node.publish(kSummary, summary_msg);
      node.publish(kTick, tick);
      first = false;
      node.wait_until(now_s() + opt.resend_s, [&] { return in.answered(final); });
      if (!in.abort_reason.empty()) return abort_run(node, in.abort_reason);
      const double now = now_s();
      for (const auto& p : kParticipants) {
        if (in.waiting_for(p, final) && now - std::max(in.last_heard[p], frame_start) > opt.timeout_s) {
          char why[160];
          std::snprintf(why, sizeof why, "no answer from %s for %.1f s (frame %lld, t = %.3f s)", p.c_str(),
                        opt.timeout_s, static_cast<long long>(k), t_k);
          return abort_run(node, why);
        }
      }
    }
    if (final) break;

    std::vector<taylor_step_t> telemetry;
    std::vector<event_t> events;
    work.integrate(frame_time(k + 1, opt.period_s), *in.command, *in.atmosphere, &telemetry, &events);
    for (size_t i = 0; i < telemetry.size(); ++i) {
      telemetry[i].run_id = run_id;
      telemetry[i].frame = k;
      telemetry[i].index = static_cast<int32_t>(i);
    }
    for (size_t i = 0; i < events.size(); ++i) {
      events[i].run_id = run_id;
      events[i].frame = k;
      events[i].index = static_cast<int32_t>(i);
    }
    int sent = 0;
    publish_paced(node, kTaylor, telemetry, sent);
    publish_paced(node, kEvent, events, sent);
    prev_telemetry = std::move(telemetry);
    prev_events = std::move(events);
  }
  if (report) {
    report->frames = k;
    report->wall_s = now_s() - wall_start;
  }
  return 0;
}

}  // namespace marsim::lockstep
