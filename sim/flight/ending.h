// How a flight ended (summary.json "ended_by"), and whether that was its
// plan (docs/model.md, Phases): a flight always ends, and says why.
#pragma once

#include "sim/scenario/scenario.h"

namespace marsim {

enum class EndedBy {
  kApoapsis,           // the coast reached the inertial apoapsis
  kAltitude,           // the coast crossed [coast] until = altitude_km
  kTime,               // [coast] until = time_s or duration_s
  kImpact,             // the altitude fell below the surface
  kMaxTime,            // [coast] max_time_s, the escape guard, came first
  kStepCap,            // [integrator] max_steps accepted steps
  kWallCap,            // [integrator] max_wall_s of computing time
  kStalled,            // 10,000 steps in a row shorter than 1e-8 s: the flight does not advance
  kNonFinite,          // a state component or derivative became inf or NaN
  kIntegratorFailure,  // the integrator gave up (step size underflow)
  kAboveTable,         // rose above the atmosphere table's top under [atmosphere] above_table = error
  kTargetUnreachable,  // the guidance found its target out of reach in flight (FrameCommand)
  // A guided ascent (single stage) whose burn the guidance did not end: the
  // propellant ran out first, or [burn] duration_s, the burn cap, came
  // first. The coast is flown to its end (coast_end says where), but the
  // target was out of the vehicle's reach: not the plan.
  kPropellantExhausted,
  kBurnLimit,
};

const char* to_string(EndedBy e);

// Whether a flight that ended so did what its scenario asked.
bool planned(const CoastSpec& coast, EndedBy e);

}  // namespace marsim
