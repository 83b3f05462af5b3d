#include "lockstep/clock.h"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <set>

#include "lockstep/abort.h"
#include "lockstep/exit_codes.h"
#include "marsim/abort_t.hpp"
#include "marsim/frame_ack_t.hpp"
#include "marsim/frame_tick_t.hpp"

namespace marsim::lockstep {
namespace {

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

// `beat`, the clock's heartbeat, between bursts: a frame of a million steps
// takes a minute to send, and the participants hear no tick meanwhile.
void publish_paced(Node& node, const std::string& channel, const std::vector<Bytes>& msgs, int& sent,
                   const std::function<void()>& beat) {
  for (const auto& m : msgs) {
    if (sent > 0 && sent % kBurst == 0) {
      node.wait_until(now_s() + kBurstGap_s, [] { return false; });
      beat();
    }
    node.publish_raw(channel, m.data(), m.size());
    ++sent;
  }
}

// The clock's sign of life while a frame's work runs: the frame's tick
// again (the participants have answered it; a resent tick is idempotent,
// docs/lockstep.md), at most every min(heartbeat_s, timeout_s / 4) of wall
// time. Called from the work's step loop, so only a clock that makes
// progress beats: one stuck inside a step falls silent and times out.
std::function<void()> heartbeat(Node& node, const ClockOptions& opt, const frame_tick_t& tick) {
  const double every_s = std::min(opt.heartbeat_s, opt.timeout_s / 4);
  auto last = std::make_shared<double>(now_s());
  return [&node, &tick, every_s, last] {
    const double now = now_s();
    if (now - *last < every_s) return;
    *last = now;
    node.publish(kTick, tick);
  };
}

// What the clock has heard. Only answers to the frame it is waiting on are
// taken: a participant answers frame k only after tick k, so an answer or
// acknowledgement for any other frame is a late copy (behind) or not from
// the run at all (ahead); either way it is counted and ignored, never
// stored, and can not stand in for an answer still to come.
struct Inbox {
  Node* node = nullptr;
  const std::vector<Participant>* participants = nullptr;
  std::int64_t current = -1;                   // the frame waited on (-1: the handshake)
  std::map<std::string, double> last_heard;    // now_s() of each participant's last message
  std::set<std::string> ready;                 // acknowledged the handshake
  std::set<std::string> acked;                 // acknowledged the current frame
  Answers answers;                             // the current frame's, by participant
  std::string abort_reason;

  bool participant(const std::string& name) const {
    return std::any_of(participants->begin(), participants->end(),
                       [&](const Participant& p) { return p.name == name; });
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
    answers.clear();
  }
  // Whether participant p still owes an answer to the current frame.
  bool waiting_for(const Participant& p, bool final) const {
    if (final || !p.answers()) return !acked.count(p.name);
    return !answers.count(p.name);
  }
  bool answered(bool final) const {
    for (const auto& p : *participants)
      if (waiting_for(p, final)) return false;
    return true;
  }
  // An answer's bytes from participant p, as its channel brought them.
  void answer(const Participant& p, const lcm::ReceiveBuffer& rb) {
    const auto* data = static_cast<const unsigned char*>(rb.data);
    Bytes bytes(data, data + rb.data_size);
    AnswerHeader h;
    if (!p.read(bytes, &h)) {
      node->count_malformed();
      return;
    }
    if (h.run_id != node->options().run_id) {
      node->count_foreign();
      return;
    }
    if (!take(p.name, h.frame) || answers.count(p.name)) return;
    // Decoded but unusable (an atmosphere whose sections are not
    // contiguous): counted as malformed and ignored, never flown.
    if (p.usable && !p.usable(bytes)) {
      node->count_malformed();
      return;
    }
    answers.emplace(p.name, std::move(bytes));
  }
};

void subscribe(Node& node, Inbox& in, const std::vector<Participant>& participants) {
  in.node = &node;
  in.participants = &participants;
  node.subscribe<frame_ack_t>(kAck, [&in](const frame_ack_t& a, const lcm::ReceiveBuffer&) {
    if (!in.participant(a.participant)) {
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
  for (const Participant& p : participants)
    if (p.answers()) node.subscribe_raw(p.channel, [&in, &p](const lcm::ReceiveBuffer& rb) { in.answer(p, rb); });
  const std::string me = node.options().name;
  node.subscribe<abort_t>(kAbort, [&in, me](const abort_t& a, const lcm::ReceiveBuffer&) {
    if (a.participant != me) in.abort_reason = a.participant + " aborted: " + a.reason;
  });
}

int abort_run(Node& node, const std::string& reason) {
  publish_abort(node, reason, "run " + std::to_string(node.options().run_id) + " aborted");
  return exit_code::kExitAbort;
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
  const double limit = std::max(opt.timeout_s, opt.handshake_min_s);
  const std::size_t all = in.participants->size();
  while (in.ready.size() < all) {
    node.publish(kTick, roll);
    node.wait_until(now_s() + 0.05, [&] { return in.ready.size() == all; });
    if (!in.abort_reason.empty()) return abort_run(node, in.abort_reason);
    if (now_s() - start > limit) {
      std::string missing;
      for (const auto& p : *in.participants)
        if (!in.ready.count(p.name)) missing += (missing.empty() ? "" : ", ") + p.name;
      char within[48];
      std::snprintf(within, sizeof within, " within %.1f s", limit);
      return abort_run(node, "start-up: no answer from " + missing + within);
    }
  }
  return 0;
}

frame_tick_t make_tick(std::int64_t run_id, std::int64_t k, double t_k, const ClockOptions& opt,
                       const FrameOutput& prev, bool final, const ClockWork& work) {
  frame_tick_t tick{};
  tick.run_id = run_id;
  tick.frame = k;
  tick.t_s = t_k;
  tick.period_s = opt.period_s;
  tick.prev_telemetry_count = static_cast<int32_t>(prev.telemetry.size());
  tick.prev_event_count = static_cast<int32_t>(prev.events.size());
  tick.is_final = final;
  tick.state = work.state();
  tick.state.run_id = run_id;
  tick.state.frame = k;
  return tick;
}

// Publishes `tick` (with the summary before a final one) until every
// participant has answered; each resend goes with the previous frame's
// output (the logger may have missed some). Returns 0, or the exit code of
// the abort.
int tick_until_answered(Node& node, const ClockOptions& opt, Inbox& in, const frame_tick_t& tick,
                        const FrameOutput& prev, const Bytes& summary) {
  const bool final = tick.is_final;
  const double frame_start = now_s();
  for (const auto& p : *in.participants) in.last_heard.emplace(p.name, frame_start);
  in.next_frame(tick.frame);
  const std::function<void()> beat = heartbeat(node, opt, tick);
  bool first = true;
  while (!in.answered(final)) {
    if (!first) {  // a resend: everything the logger may have missed
      int sent = 0;
      publish_paced(node, opt.telemetry_channel, prev.telemetry, sent, beat);
      publish_paced(node, opt.event_channel, prev.events, sent, beat);
    }
    if (final) node.publish_raw(opt.summary_channel, summary.data(), summary.size());
    node.publish(kTick, tick);
    first = false;
    node.wait_until(now_s() + opt.resend_s, [&] { return in.answered(final); });
    if (!in.abort_reason.empty()) return abort_run(node, in.abort_reason);
    const double now = now_s();
    for (const auto& p : *in.participants) {
      if (in.waiting_for(p, final) && now - std::max(in.last_heard[p.name], frame_start) > opt.timeout_s) {
        char why[160];
        std::snprintf(why, sizeof why, "no answer from %s for %.1f s (frame %lld, t = %.3f s)", p.name.c_str(),
                      opt.timeout_s, static_cast<long long>(tick.frame), tick.t_s);
        return abort_run(node, why);
      }
    }
  }
  return 0;
}

}  // namespace

int run_clock(Node& node, const ClockOptions& opt, const std::vector<Participant>& participants, ClockWork& work,
              ClockReport* report) {
  const std::int64_t run_id = node.options().run_id;
  Inbox in;
  subscribe(node, in, participants);
  if (int rc = handshake(node, opt, work, in); rc != 0) return rc;

  FrameOutput prev;
  Bytes summary;
  const double wall_start = now_s();
  std::int64_t k = 0;
  for (;; ++k) {
    const bool final = work.ended();
    const double t_k = final ? work.t_s() : frame_time(k, opt.period_s);
    if (opt.rate > 0) {
      const double due = wall_start + t_k / opt.rate;
      while (now_s() < due) node.wait_until(due, [] { return false; });
    }
    const frame_tick_t tick = make_tick(run_id, k, t_k, opt, prev, final, work);
    if (final) summary = work.summary(run_id);
    if (int rc = tick_until_answered(node, opt, in, tick, prev, summary); rc != 0) return rc;
    if (final) break;

    FrameOutput out;
    const std::function<void()> beat = heartbeat(node, opt, tick);
    work.integrate(run_id, k, frame_time(k + 1, opt.period_s), in.answers, &out, beat);
    int sent = 0;
    publish_paced(node, opt.telemetry_channel, out.telemetry, sent, beat);
    publish_paced(node, opt.event_channel, out.events, sent, beat);
    prev = std::move(out);
  }
  if (report) {
    report->frames = k;
    report->wall_s = now_s() - wall_start;
  }
  return 0;
}

}  // namespace marsim::lockstep
