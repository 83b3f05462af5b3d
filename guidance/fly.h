// Flying a scenario as marsim-solo does, its guidance computer in the loop.
#pragma once

#include "sim/flight/run.h"

namespace marsim::guidance {

// Flies a scenario as marsim-solo does: in frames of `frames_s` (or of the
// guidance period when the guidance must be polled or the vehicle stages),
// else in one propagation per phase. Throws std::runtime_error when the
// guidance finds its target out of reach in flight.
RunResult fly_scenario(const FlightSetup& setup, double frames_s = 0.0,
                       StepObserver<double>* observer = nullptr);

}  // namespace marsim::guidance
