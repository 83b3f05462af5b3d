#include "study/ended_by.h"

namespace marsim::study {

bool planned(const FlightSetup& setup, const std::string& ended_by) {
  for (EndedBy e : {EndedBy::kApoapsis, EndedBy::kAltitude, EndedBy::kTime, EndedBy::kImpact})
    if (ended_by == to_string(e)) return marsim::planned(setup.scenario.coast, e);
  return false;  // caps, stalls, non-finite states, the sweep's own ends
}

}  // namespace marsim::study
