// How a case ended, as one word for the sweep's `ended_by` column: the
// flight's own ended_by (sim/flight/ending.h; target_unreachable when the
// guidance gave its target up in flight), or what the sweep adds:
// "wall_limit" (the case's wall-clock cap), "no_solution" (solve mode),
// "error" (an exception), and for a guided ascent that did not reach its
// cut-off "propellant_exhausted" or "burn_limit".
#pragma once

#include <string>

#include "sim/flight/setup.h"
#include "sim/flight/run.h"

namespace marsim::study {

// Whether ended_by is the end the scenario planned ([coast] until).
bool planned(const FlightSetup& setup, const std::string& ended_by);

// The word for a flight under ascent guidance ([guidance] mode = ascent)
// whose burn the guidance did not end, though the coast ended as planned:
// "propellant_exhausted" (the propellant ran out first), "burn_limit" (the
// engine stopped at [burn] duration_s); else the flight's own ended_by.
// Either is a mission failure: the target was not reached.
std::string guided_ended_by(const FlightSetup& setup, const RunResult& run);

}  // namespace marsim::study
