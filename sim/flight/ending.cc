#include "sim/flight/ending.h"

namespace marsim {

const char* to_string(EndedBy e) {
  switch (e) {
    case EndedBy::kApoapsis: return "apoapsis";
    case EndedBy::kAltitude: return "altitude";
    case EndedBy::kTime: return "time";
    case EndedBy::kImpact: return "impact";
    case EndedBy::kMaxTime: return "max_time";
    case EndedBy::kStepCap: return "step_cap";
    case EndedBy::kWallCap: return "wall_cap";
    case EndedBy::kStalled: return "stalled";
    case EndedBy::kNonFinite: return "non_finite";
    case EndedBy::kIntegratorFailure: return "integrator_failure";
    case EndedBy::kAboveTable: return "above_table";
    case EndedBy::kTargetUnreachable: return "target_unreachable";
    case EndedBy::kPropellantExhausted: return "propellant_exhausted";
    case EndedBy::kBurnLimit: return "burn_limit";
  }
  return "?";
}

bool planned(const CoastSpec& coast, EndedBy e) {
  switch (coast.until) {
    case CoastUntil::kApoapsis: return e == EndedBy::kApoapsis;
    case CoastUntil::kAltitude: return e == EndedBy::kAltitude;
    case CoastUntil::kTime:
    case CoastUntil::kDuration: return e == EndedBy::kTime;
    case CoastUntil::kImpact: return e == EndedBy::kImpact;
  }
  return false;
}

}  // namespace marsim
