// What guidance, atmosphere server and logger share: answering the
// integrator's ticks, the start-up handshake, exiting at the end or on an
// abort, and giving up when the integrator falls silent.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "lockstep/answer_cache.h"
#include "lockstep/node.h"
#include "marsim/frame_tick_t.hpp"

namespace marsim::lockstep {

// How far behind its newest frame a participant still takes a tick (a late
// copy of a resend). Ahead, only the next frame can be real: the clock ticks
// k+1 only after every participant answered k. Ticks outside
// [newest - kTickWindow, newest + 1] are counted and ignored, never answered
// or stored. Smaller than the answer cache, so every tick taken that is not
// new finds its answer there.
inline constexpr std::int64_t kTickWindow = 16;

// Whether a tick of frame `frame` is inside the window after `newest` (-1
// before frame 0).
inline bool tick_in_window(std::int64_t frame, std::int64_t newest) {
  return frame >= 0 && frame >= newest - kTickWindow && frame <= newest + 1;
}

struct ParticipantOptions {
  double timeout_s = 5.0;  // give up when no tick arrives for this long
  double linger_s = 0.5;   // after the final tick, keep answering resends this long
  // Before the first tick of the run (the handshake's included) the wait is
  // max(timeout_s, this): the integrator may start later, on another host.
  double join_timeout_s = 10.0;
};

// Runs the participant's loop: on_tick(tick, fresh) for every tick of the
// run inside the window (fresh: first time this frame is seen), acks the
// handshake and the final tick itself; at the end reports on stderr what
// the node ignored. Returns the exit code: 0 at the end of the run,
// exit_code::kExitLost (4, lockstep/exit_codes.h) on an abort or a silent integrator.
// failure(): a reason to abort the run (empty: all is well), polled.
int run_participant(Node& node, const ParticipantOptions& opt,
                    const std::function<void(const frame_tick_t&, bool fresh)>& on_tick,
                    const std::function<bool()>& ready_to_ack_final = [] { return true; },
                    const std::function<std::string()>& failure = [] { return std::string(); });

void send_ack(Node& node, std::int64_t frame, int status = 0);

// A participant's answer to a tick on `channel`: made once per frame by
// make() and kept in `cache`, so a resent tick gets the same answer. On a
// resent tick (not fresh) the previous frame's answer goes out again first
// when resend_previous (the logger may lack it). The final tick wants none.
template <class Msg>
void answer_tick(Node& node, const std::string& channel, AnswerCache<Msg>& cache,
                 const frame_tick_t& tick, bool fresh, const std::function<Msg()>& make,
                 bool resend_previous = true) {
  if (!fresh && resend_previous)
    if (const Msg* prev = cache.find(tick.frame - 1)) node.publish(channel, *prev);
  if (tick.is_final) return;
  node.publish(channel, cache.answer(tick.frame, make));
}

}  // namespace marsim::lockstep
