// The clock's side of the lockstep protocol (docs/lockstep.md): the
// start-up handshake, then per frame a tick resent until guidance,
// atmosphere server and logger have answered, the frame's integration, and
// its telemetry and events published; last, the final tick with the run
// summary. Knows messages and frames, no physics: what happens inside a
// frame is the ClockWork's.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lockstep/node.h"
#include "marsim/atmosphere_model_t.hpp"
#include "marsim/event_t.hpp"
#include "marsim/guidance_command_t.hpp"
#include "marsim/run_summary_t.hpp"
#include "marsim/taylor_step_t.hpp"
#include "marsim/vehicle_state_t.hpp"

namespace marsim::lockstep {

// What the clock drives: the integrator's flight.
class ClockWork {
 public:
  virtual ~ClockWork() = default;
  virtual bool ended() const = 0;
  // Simulation time of the current state [s].
  virtual double t_s() const = 0;
  // The current state (run id and frame are the clock's to set).
  virtual vehicle_state_t state() const = 0;
  // Integrates the frame [t_s(), t_next_s) under the frame's answers;
  // appends what it publishes (run id, frame and index are the clock's).
  virtual void integrate(double t_next_s, const guidance_command_t& command,
                         const atmosphere_model_t& atmosphere, std::vector<taylor_step_t>* telemetry,
                         std::vector<event_t>* events) = 0;
  // The run summary (typed fields and the JSON text), once ended; run id is
  // the clock's to set.
  virtual run_summary_t summary() const = 0;
  // Whether an atmosphere answer can be flown (a well-formed message may
  // still describe no atmosphere); one that cannot is ignored.
  virtual bool accepts(const atmosphere_model_t& atmosphere) const {
    (void)atmosphere;
    return true;
  }
};

struct ClockOptions {
  double period_s = 2.0;    // frame period [s]
  double rate = 0.0;        // pace frames at this multiple of real time (0: as fast as possible)
  double resend_s = 0.02;   // resend an unanswered tick after this long [s]
  double timeout_s = 5.0;   // abort when a participant is silent this long [s]
};

struct ClockReport {
  std::int64_t frames = 0;
  double wall_s = 0.0;
};

// Start of frame k: k times the period (no accumulated rounding).
inline double frame_time(std::int64_t k, double period_s) { return static_cast<double>(k) * period_s; }

// Runs the whole protocol. Returns 0 when the run ended and every
// participant acknowledged the final tick, 3 after an abort (published,
// with the reason on stderr).
int run_clock(Node& node, const ClockOptions& opt, ClockWork& work, ClockReport* report = nullptr);

}  // namespace marsim::lockstep
