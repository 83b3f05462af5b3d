// Targeting: the constant thrust elevation eps_T that makes a whole
// simulated ascent reach a target apoapsis altitude, by a bracketing root
// finder (TOMS 748) over whole simulations.
#pragma once

#include "sim/flight.h"
#include "sim/run.h"

namespace marsim {

struct SolveResult {
  double eps_deg = 0.0;
  double apoapsis_km = 0.0;
  int simulations = 0;
  RunResult run;  // the flight at the solution
};

// Apoapsis altitude [km MOLA] of the flight with thrust elevation eps_deg;
// -1e9 when the vehicle comes down during the burn, +1e9 when it escapes.
double apoapsis_for_eps(const FlightSetup& base, double eps_deg, RunResult* run = nullptr);

// Throws std::runtime_error when no bracket is found in [-10, 10] deg.
SolveResult solve_eps_for_apoapsis(const FlightSetup& base, double target_km);

}  // namespace marsim
