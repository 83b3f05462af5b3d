// A flight flown as run_flight / run_framed fly it, with each frame's Taylor
// steps and events handed to a sink as they are made: what the distributed
// integrator publishes, for marsim-solo's trajectory.csv.
#pragma once

#include <functional>
#include <vector>

#include "sim/flight/sequencer.h"

namespace marsim {

using FrameSink = std::function<void(double t_start_s, const State& x_start,
                                     const std::vector<TaylorStepRecord>& steps,
                                     const std::vector<FlightEvent>& events)>;

// period_s <= 0: one unframed frame (guidance unused), as run_flight;
// otherwise frames of period_s under `guidance`, as run_framed.
RunResult run_recorded(const FlightSetup& setup, double period_s, const GuidanceFunction& guidance,
                       const FrameSink& sink, StepObserver<double>* observer = nullptr);

}  // namespace marsim
