// Flying a scenario as marsim-solo does, its guidance computer in the loop.
#pragma once

#include <string>
#include <vector>

#include "sim/scenario/atmosphere_cache.h"
#include "sim/flight/run.h"
#include "sim/flight/solve.h"
#include "sim/scenario/scenario.h"

namespace marsim::guidance {

// Flies a scenario as marsim-solo does: in frames of `frames_s` (or of the
// guidance period when the guidance must be polled or the vehicle stages),
// else in one propagation per phase; each frame's Taylor steps and events
// handed to `sink` when given (marsim-solo's trajectory.csv; the same
// results to the bit). A guidance that finds its target out of reach in
// flight ends it there: ended_by target_unreachable, not planned.
RunResult fly_scenario(const FlightSetup& setup, double frames_s = 0.0,
                       StepObserver<double>* observer = nullptr, const FrameSink* sink = nullptr);

// How a solve flies its trials.
struct SolveOptions {
  SolveTrace trace;                          // told of each trial as it ends
  StepObserver<double>* observer = nullptr;  // sees every trial's steps (a wall-clock limit, say)
  AtmosphereCache* atmosphere = nullptr;     // shared with the caller; the solve's own when null
  std::string asked_by = "--solve";          // who asked, for the error of a missing key
};

// Solves for any number of a scenario ("section.key", e.g. a guidance
// target) that makes the flight reach an apoapsis of target_km: each trial
// flies `scenario` (a file read once, its overrides applied) with the key
// set in memory, as fly_scenario does. Throws ConfigError when the
// scenario has no such key.
SolveResult solve_key_for_apoapsis(const ScenarioText& scenario, const std::string& section_key, double target_km,
                                   const SolveOptions& options = {});

}  // namespace marsim::guidance
