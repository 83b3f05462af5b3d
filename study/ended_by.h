// How a case ended, as one word for the sweep's `ended_by` column: the
// flight's own ended_by (sim/flight/ending.h; target_unreachable when the
// guidance gave its target up in flight), or what the sweep adds:
// "wall_limit" (the case's wall-clock cap), "no_solution" (solve mode),
// "error" (an exception). A guided ascent whose burn the guidance did not
// end is the flight's own propellant_exhausted or burn_limit (sim/flight).
#pragma once

#include <string>

#include "sim/flight/setup.h"

namespace marsim::study {

// Whether ended_by is the end the scenario planned ([coast] until).
bool planned(const FlightSetup& setup, const std::string& ended_by);

}  // namespace marsim::study
