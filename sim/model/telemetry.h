// A flight's telemetry as data: the polynomials of its steps and its events
// (taylor_step_t and event_t on the bus, sim/model/lcm). The flight
// sequencer makes them; trajectory.csv (logger/trajectory) is written
// from them, in marsim-solo and in the logger alike.
#pragma once

#include <string>
#include <vector>

#include "sim/model/flight_model.h"

namespace marsim {

// A step's polynomials (taylor_step_t): the TSI's Taylor series or a
// Runge-Kutta step's Hermite interpolant (kind: to_string(StepPolynomial)).
struct TaylorStepRecord {
  double t0_s = 0, h_s = 0;
  int order = 0;
  std::vector<double> coefficients;  // variable-major, kStateSize x (order + 1)
  std::string kind = "taylor";
};

struct FlightEvent {
  double t_s = 0;
  std::string kind;  // liftoff, section, staging, cutoff, burnout, impact, apoapsis, altitude, time,
                     // circularisation, or an off-plan end (sim/flight/ending.h: max_time, step_cap, ...)
  std::string detail;
  State x{};
};

}  // namespace marsim
