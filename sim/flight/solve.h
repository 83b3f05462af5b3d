// Targeting: the value of one scenario input (the constant thrust elevation
// eps_T, or any number, such as a guidance target) that makes a whole
// simulated ascent reach a target apoapsis altitude, by a bracketing root
// finder (TOMS 748) over whole simulations.
#pragma once

#include <functional>
#include <stdexcept>

#include "sim/flight/setup.h"
#include "sim/flight/run.h"

namespace marsim {

struct SolveResult {
  double value = 0.0;      // the solved input
  double apoapsis_km = 0.0;
  int simulations = 0;
  RunResult run;  // the flight at the solution
};

// Apoapsis altitude [km MOLA] a flight reached: -1e9 when the vehicle came
// down, +1e9 when it never turned (escape: the time limit), NaN when the
// flight ended otherwise (a cap, a stall, a non-finite state).
double apoapsis_km(const FlightSetup& setup, const RunResult& r);

// No solution: what the trials did ("every trial impacts", or a count of
// each ending), in what().
struct SolveFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Told of each trial as it ends: its number (from 1), input and apoapsis [km].
using SolveTrace = std::function<void(int trial, double x, double apoapsis_km)>;

// Finds x near x0 with apoapsis(fly(x)) = target_km. `step0` is the first
// bracketing step; at most 81 bracketing trials and 200 root-finding ones.
// Throws SolveFailure without a bracket in [lo, hi], or when a trial inside
// the bracket ends without an apoapsis.
SolveResult solve_for_apoapsis(const std::function<RunResult(double)>& fly,
                               const std::function<double(const RunResult&)>& apoapsis, double x0,
                               double step0, double lo, double hi, double target_km,
                               const SolveTrace& trace = {});

// The thrust elevation (fixed-angle flights).
double apoapsis_for_eps(const FlightSetup& base, double eps_deg, RunResult* run = nullptr);
// Each trial is flown by `fly` (run_flight when empty), e.g. with the
// guidance computer in the loop or under a wall-clock limit.
using FlySetup = std::function<RunResult(const FlightSetup&)>;
SolveResult solve_eps_for_apoapsis(const FlightSetup& base, double target_km, const SolveTrace& trace = {},
                                   const FlySetup& fly = {});

}  // namespace marsim
