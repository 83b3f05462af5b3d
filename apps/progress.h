// The distributed run's status line (marsim-integrator --progress): the
// simulation time, phase, altitude, speed, frames per second and the wall
// time left at the pace so far, on stdout. "tty": one line rewritten in
// place a few times a second; "lines": a line every 5 s of wall time.
#pragma once

#include <chrono>
#include <string>

#include "sim/flight/sequencer.h"

namespace marsim {

class Progress {
 public:
  Progress(const std::string& mode, const FlightSetup& setup);  // mode: tty, lines or none
  void frame(double t_s, const State& x, FlightPhase phase);
  void done();  // ends the tty line

 private:
  using Clock = std::chrono::steady_clock;
  double left_sim_s(double t_s, const State& x, FlightPhase phase) const;
  bool tty_ = false, on_ = false, printed_ = false;
  const FlightSetup& setup_;
  Clock::time_point start_, last_;
  long frames_ = 0;
};

}  // namespace marsim
