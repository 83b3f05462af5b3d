// The flight's state, Taylor steps and events as LCM messages. Run id,
// frame and index are the lockstep clock's to set.
#pragma once

#include <string>

#include "marsim/event_t.hpp"
#include "marsim/run_summary_t.hpp"
#include "marsim/taylor_step_t.hpp"
#include "marsim/vehicle_state_t.hpp"
#include "sim/flight/sequencer.h"

namespace marsim::net {

// The vehicle at time t (derived outputs in the setup's own atmosphere).
vehicle_state_t to_message(double t_s, const State& x, const FlightSetup& setup, FlightPhase phase);
taylor_step_t to_message(const TaylorStepRecord& step);
event_t to_message(const FlightEvent& event);
// And back (the logger's trajectory.csv).
TaylorStepRecord from_message(const taylor_step_t& step);
FlightEvent from_message(const event_t& event);
// The run's summary as typed fields, with summary.json's text beside them.
run_summary_t to_message(const FlightSetup& setup, const RunResult& run, const std::string& summary_json);

}  // namespace marsim::net
