#include "lockstep/participant.h"

#include <algorithm>
#include <cstdio>

#include "lockstep/abort.h"
#include "lockstep/exit_codes.h"
#include "marsim/abort_t.hpp"
#include "marsim/frame_ack_t.hpp"

namespace marsim::lockstep {

void send_ack(Node& node, std::int64_t frame, int status) {
  frame_ack_t a;
  a.run_id = node.options().run_id;
  a.frame = frame;
  a.participant = node.options().name;
  a.status = status;
  node.publish(kAck, a);
}

namespace {

int participant_loop(Node& node, const ParticipantOptions& opt,
                    const std::function<void(const frame_tick_t&, bool)>& on_tick,
                    const std::function<bool()>& ready_to_ack_final,
                    const std::function<std::string()>& failure) {
  const std::string& me = node.options().name;
  std::int64_t newest = -1;
  double last_tick = now_s();
  bool heard = false;  // a tick of the run (handshake or frame) arrived
  double final_seen = -1;
  std::string abort_reason;
  std::int64_t final_frame = -1;
  node.subscribe<abort_t>(kAbort, [&](const abort_t& a, const lcm::ReceiveBuffer&) {
    if (a.participant != me) abort_reason = a.participant + ": " + a.reason;
  });
  node.subscribe<frame_tick_t>(kTick, [&](const frame_tick_t& t, const lcm::ReceiveBuffer&) {
    if (t.frame == -1) {  // the handshake
      last_tick = now_s();
      heard = true;
      send_ack(node, -1);
      return;
    }
    // A forged or stray tick far from the run's frame is not the clock
    // speaking: it neither keeps us alive nor gets an answer.
    if (!tick_in_window(t.frame, newest)) {
      node.count_out_of_window();
      return;
    }
    last_tick = now_s();
    heard = true;
    const bool fresh = t.frame > newest;
    if (fresh) newest = t.frame;
    on_tick(t, fresh);
    if (t.is_final) {
      final_frame = t.frame;
      if (ready_to_ack_final()) {
        send_ack(node, t.frame);
        final_seen = now_s();
      }
    }
  });
  while (true) {
    node.wait_until(now_s() + 0.05, [&] { return !abort_reason.empty(); });
    if (!abort_reason.empty()) {
      std::fprintf(stderr, "marsim-%s: run aborted by %s\n", me.c_str(), abort_reason.c_str());
      return exit_code::kExitLost;
    }
    if (const std::string why = failure(); !why.empty()) {
      publish_abort(node, why, "ending the run");
      return exit_code::kExitLost;
    }
    if (final_seen >= 0 && now_s() - final_seen > opt.linger_s) return 0;
    if (final_frame >= 0 && final_seen < 0 && ready_to_ack_final()) {
      send_ack(node, final_frame);
      final_seen = now_s();
    }
    // Once the final tick is acknowledged the run is over for us: a logger
    // that took longer than the timeout to write a gigabyte gave up here,
    // just after its acknowledgement, and so aborted a whole run.
    const double limit = heard ? opt.timeout_s : std::max(opt.timeout_s, opt.join_timeout_s);
    if (final_seen < 0 && now_s() - last_tick > limit) {
      char why[120];
      std::snprintf(why, sizeof why, "no tick from the integrator for %.1f s", limit);
      publish_abort(node, why, "giving up");
      return exit_code::kExitLost;
    }
  }
}

}  // namespace

int run_participant(Node& node, const ParticipantOptions& opt,
                    const std::function<void(const frame_tick_t&, bool)>& on_tick,
                    const std::function<bool()>& ready_to_ack_final,
                    const std::function<std::string()>& failure) {
  const int rc = participant_loop(node, opt, on_tick, ready_to_ack_final, failure);
  // What it ignored, as the integrator reports it.
  if (node.ignored_any())
    std::fprintf(stderr, "marsim-%s: ignored messages: %s\n", node.options().name.c_str(),
                 node.ignored_report().c_str());
  return rc;
}

}  // namespace marsim::lockstep
