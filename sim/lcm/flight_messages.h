// The flight's state and summary as LCM messages (its Taylor steps and
// events: sim/model/lcm/telemetry_codec.h). Run id,
// frame and index are the lockstep clock's to set.
#pragma once

#include <string>

#include "marsim/run_summary_t.hpp"
#include "marsim/vehicle_state_t.hpp"
#include "sim/flight/sequencer.h"

namespace marsim::net {

// The vehicle at time t (derived outputs in the setup's own atmosphere).
vehicle_state_t to_message(double t_s, const State& x, const FlightSetup& setup, FlightPhase phase);
// The run's summary as typed fields, with summary.json's text beside them.
run_summary_t to_message(const FlightSetup& setup, const RunResult& run, const std::string& summary_json);

}  // namespace marsim::net
