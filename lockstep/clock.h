// The clock's side of the lockstep protocol (docs/lockstep.md): the
// start-up handshake, then per frame a tick resent until every participant
// has answered, the frame's work, and its telemetry and events published;
// last, the final tick with the run summary. Knows messages and frames, no
// physics and no flight message: the participants are the run's data
// (Participant), their answers and the frame's output opaque bytes, and
// what happens inside a frame is the ClockWork's.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "lockstep/channels.h"
#include "lockstep/node.h"
#include "marsim/frame_tick_t.hpp"

namespace marsim::lockstep {

// The state a tick carries (frame_tick_t's own field type).
using TickState = decltype(frame_tick_t::state);

// Who an answer says it is for.
struct AnswerHeader {
  std::int64_t run_id = 0;
  std::int64_t frame = 0;
};

// A process the clock waits on. One that answers every frame with a message
// of its own on `channel` (the clock hands those bytes to the ClockWork);
// one without a channel only acknowledges (frame_ack_t on MARSIM_ACK, named
// `name`). Every participant acknowledges the handshake and the final tick.
struct Participant {
  std::string name;
  std::string channel;  // empty: acknowledgements only
  // An answer's run id and frame from its bytes; false: it does not decode
  // (counted as malformed).
  std::function<bool(const Bytes&, AnswerHeader*)> read;
  // Whether a decoded answer can be used (a well-formed message may still
  // describe nothing usable); one that cannot is counted as malformed and
  // ignored. Empty: every answer can.
  std::function<bool(const Bytes&)> usable;

  bool answers() const { return !channel.empty(); }
};

// A participant that only acknowledges.
inline Participant acknowledging(const std::string& name) { return {name, "", nullptr, nullptr}; }

// A participant answering with lcm-gen messages Msg (with run_id and frame
// fields) on `channel`; `usable` judges a decoded one.
template <class Msg>
Participant answering(const std::string& name, const std::string& channel,
                      std::function<bool(const Msg&)> usable = nullptr) {
  Participant p{name, channel, nullptr, nullptr};
  p.read = [](const Bytes& b, AnswerHeader* h) {
    Msg m;
    if (!decode_message(b.data(), b.size(), &m)) return false;
    *h = {m.run_id, m.frame};
    return true;
  };
  if (usable)
    p.usable = [usable](const Bytes& b) {
      Msg m;
      return decode_message(b.data(), b.size(), &m) && usable(m);
    };
  return p;
}

// The answers of one frame, by participant name (those with a channel).
using Answers = std::map<std::string, Bytes>;

// What one frame publishes, encoded (run id, frame and index set): its
// telemetry and its events, counted in the next tick.
struct FrameOutput {
  std::vector<Bytes> telemetry;
  std::vector<Bytes> events;
};

// What the clock drives: the integrator's flight.
class ClockWork {
 public:
  virtual ~ClockWork() = default;
  virtual bool ended() const = 0;
  // Simulation time of the current state [s].
  virtual double t_s() const = 0;
  // The current state (run id and frame are the clock's to set).
  virtual TickState state() const = 0;
  // Integrates frame `frame` of run `run_id`, [t_s(), t_next_s), under the
  // frame's answers; appends what it publishes. While it works it calls
  // working() as often as it likes (every step, say): the clock then tells
  // the participants it is alive (its heartbeat, at most every
  // ClockOptions::heartbeat_s), so a long frame is not taken for a lost clock.
  virtual void integrate(std::int64_t run_id, std::int64_t frame, double t_next_s, const Answers& answers,
                         FrameOutput* out, const std::function<void()>& working) = 0;
  // The run summary, encoded with run id `run_id`, once ended.
  virtual Bytes summary(std::int64_t run_id) const = 0;
};

struct ClockOptions {
  double period_s = 2.0;    // frame period [s]
  double rate = 0.0;        // pace frames at this multiple of real time (0: as fast as possible)
  double resend_s = 0.02;   // resend an unanswered tick after this long [s]
  double timeout_s = 5.0;   // abort when a participant is silent this long [s]
  double handshake_min_s = 10.0;  // the start-up waits max(timeout_s, this) [s]
  // While a frame's work runs: resend the frame's tick (already answered)
  // at most this often, as the clock's sign of life [s]; min(this,
  // timeout_s / 4) is used, so a participant's timeout never runs out on a
  // working clock.
  double heartbeat_s = 0.5;
  // Where a frame's output and the summary go.
  std::string telemetry_channel = kTaylor;
  std::string event_channel = kEvent;
  std::string summary_channel = kSummary;
};

struct ClockReport {
  std::int64_t frames = 0;
  double wall_s = 0.0;
};

// Start of frame k: k times the period (no accumulated rounding).
inline double frame_time(std::int64_t k, double period_s) { return static_cast<double>(k) * period_s; }

// Runs the whole protocol with `participants` (names unique, channels
// their own). Returns 0 when the run ended and every participant
// acknowledged the final tick, exit_code::kExitAbort (4,
// lockstep/exit_codes.h) after an abort (published, with the reason on stderr).
int run_clock(Node& node, const ClockOptions& opt, const std::vector<Participant>& participants, ClockWork& work,
              ClockReport* report = nullptr);

}  // namespace marsim::lockstep
