// A flight's telemetry (sim/model/telemetry.h) as LCM messages and back:
// the integrator sends its steps and events, the logger reads them into
// trajectory.csv. Run id, frame and index are the lockstep clock's to set.
#pragma once

#include "marsim/event_t.hpp"
#include "marsim/taylor_step_t.hpp"
#include "sim/model/telemetry.h"

namespace marsim::net {

taylor_step_t to_message(const TaylorStepRecord& step);
event_t to_message(const FlightEvent& event);
TaylorStepRecord from_message(const taylor_step_t& step);
FlightEvent from_message(const event_t& event);

}  // namespace marsim::net
