#include "lockstep/clock.h"

#include <cstdio>
#include <map>
#include <set>

#include "lockstep/abort.h"
#include "marsim/abort_t.hpp"
#include "marsim/frame_ack_t.hpp"
#include "marsim/frame_tick_t.hpp"
#include "marsim/run_summary_t.hpp"

namespace marsim::lockstep {
namespace {

constexpr int kExitAbort = 3;

// Who answers a frame, and with what: guidance a command, the atmosphere
// server a model, the logger an acknowledgement (it holds frame k-1).
const std::vector<std::string> kParticipants{"guidance", "atmosphere", "logger"};

// What the clock has heard.
struct Inbox {
  std::map<std::string, double> last_heard;    // now_s() of each participant's last message
  std::set<std::string> ready;                 // acknowledged the handshake
  std::map<std::string, std::int64_t> acked;   // highest frame each acknowledged
  std::map<std::int64_t, guidance_command_t> commands;
  std::map<std::int64_t, atmosphere_model_t> atmospheres;
  std::string abort_reason;

  bool has_acked(const std::string& p, std::int64_t k) const {
    auto it = acked.find(p);
    return it != acked.end() && it->second >= k;
  }
  // Whether participant p still owes an answer to frame k.
  bool waiting_for(const std::string& p, std::int64_t k, bool final) const {
    if (final || p == "logger") return !has_acked(p, k);
    if (p == "guidance") return !commands.count(k);
    return !atmospheres.count(k);
  }
  bool answered(std::int64_t k, bool final) const {
    for (const auto& p : kParticipants)
      if (waiting_for(p, k, final)) return false;
    return true;
  }
};

void subscribe(Node& node, Inbox& in) {
  node.subscribe<frame_ack_t>(kAck, [&in](const frame_ack_t& a, const lcm::ReceiveBuffer&) {
    in.last_heard[a.participant] = now_s();
    if (a.frame < 0) in.ready.insert(a.participant);
    auto it = in.acked.find(a.participant);
    if (it == in.acked.end()) in.acked.emplace(a.participant, a.frame);
    else it->second = std::max(it->second, a.frame);
  });
  node.subscribe<guidance_command_t>(kCommand, [&in](const guidance_command_t& c, const lcm::ReceiveBuffer&) {
    in.last_heard["guidance"] = now_s();
    in.commands.emplace(c.frame, c);
  });
  node.subscribe<atmosphere_model_t>(kAtmosphere, [&in](const atmosphere_model_t& m, const lcm::ReceiveBuffer&) {
    in.last_heard["atmosphere"] = now_s();
    in.atmospheres.emplace(m.frame, m);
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
  subscribe(node, in);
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
    bool first = true;
    while (!in.answered(k, final)) {
      if (!first) {  // a resend: everything the logger may have missed
        for (const auto& m : prev_telemetry) node.publish(kTaylor, m);
        for (const auto& m : prev_events) node.publish(kEvent, m);
      }
      if (final) node.publish(kSummary, summary_msg);
      node.publish(kTick, tick);
      first = false;
      node.wait_until(now_s() + opt.resend_s, [&] { return in.answered(k, final); });
      if (!in.abort_reason.empty()) return abort_run(node, in.abort_reason);
      const double now = now_s();
      for (const auto& p : kParticipants) {
        if (in.waiting_for(p, k, final) && now - std::max(in.last_heard[p], frame_start) > opt.timeout_s) {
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
    work.integrate(frame_time(k + 1, opt.period_s), in.commands.at(k), in.atmospheres.at(k), &telemetry,
                   &events);
    in.commands.erase(k);
    in.atmospheres.erase(k);
    for (size_t i = 0; i < telemetry.size(); ++i) {
      telemetry[i].run_id = run_id;
      telemetry[i].frame = k;
      telemetry[i].index = static_cast<int32_t>(i);
      node.publish(kTaylor, telemetry[i]);
    }
    for (size_t i = 0; i < events.size(); ++i) {
      events[i].run_id = run_id;
      events[i].frame = k;
      events[i].index = static_cast<int32_t>(i);
      node.publish(kEvent, events[i]);
    }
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
