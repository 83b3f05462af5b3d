// trajectory.csv: one layout for marsim-solo and the distributed run's
// logger (docs/trajectory.md). Rows are sampled from the integrator's dense
// output (the step polynomials) every sample_s seconds of simulation
// time, plus one row at every event (liftoff, section, staging, burnout,
// apoapsis, ...). Both writers are fed the same frames (Taylor steps and
// events), so the same flight gives the same bytes.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "sim/model/telemetry.h"

namespace marsim {

class TrajectoryCsv {
 public:
  // sample_s > 0: a row every sample_s [s] from the step polynomials;
  // sample_s == 0: a row at every step's end (the exact per-step states).
  TrajectoryCsv(std::FILE* f, const Planet& planet, const atmosphere::Profile* atm, double sample_s);
  // The header and the launch row.
  void start(const State& x0);
  // One frame: its steps' polynomials (in order; Taylor series, or a
  // Runge-Kutta step's Hermite interpolant) and its events. A frame without
  // steps gives a row for its start state `x_start` at t_start_s, then its
  // events.
  void frame(double t_start_s, const State& x_start, const std::vector<TaylorStepRecord>& steps,
             const std::vector<FlightEvent>& events);

 private:
  struct Row {
    double t_s;
    State x;
    const char* phase;
    std::string event;
  };
  void write(const Row& r);
  std::FILE* f_;
  const Planet& planet_;
  const atmosphere::Profile* atm_;
  double sample_s_;
  long next_sample_ = 1;  // the next sample index: t = next_sample_ * sample_s
  const char* phase_ = "burn";
};

}  // namespace marsim
