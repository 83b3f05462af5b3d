// Flying a prepared flight in one frame with no end: with the scenario's
// method, or as the float128 TSI reference.
#pragma once

#include "sim/flight/sequencer.h"

namespace marsim {

// The scenario's method, tolerance and TSI options ([integrator]).
// The flight as one frame, handed to `sink` when given.
RunResult run_flight(const FlightSetup& setup, StepObserver<double>* observer = nullptr,
                     const FrameSink* sink = nullptr);

// TSI in quad precision (float128) at `tolerance`: the accuracy reference;
// its Taylor steps (coefficients rounded to double) handed to `sink` when given.
FlightResult<quad> run_reference(const FlightSetup& setup, double tolerance = 1e-28,
                                 const FrameSink* sink = nullptr);

}  // namespace marsim
