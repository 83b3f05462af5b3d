// How a case ended, as one word for the sweep's `ended_by` column. The
// lead is adding ended_by to FlightResult (sim/flight): until then it is
// derived here, in this one function, from the coast's StopReason and the
// apoapsis sentinels of sim/flight/solve.h; at the merge this becomes a
// read of the flight's own field.
#pragma once

#include <string>

#include "sim/flight/setup.h"
#include "sim/flight/run.h"

namespace marsim::study {

// "apoapsis", "altitude", "time" (the coast's planned stop: see planned()),
// "impact", "time_limit" (the coast ran to [coast] max_time_s without its
// stop: escape), "non_finite". The sweep adds "wall_limit" (the case's
// wall-clock cap), "no_solution" (solve mode) and "error" (an exception).
std::string derive_ended_by(const FlightSetup& setup, const RunResult& run);

// Whether ended_by is the end the scenario planned ([coast] until).
bool planned(const FlightSetup& setup, const std::string& ended_by);

}  // namespace marsim::study
