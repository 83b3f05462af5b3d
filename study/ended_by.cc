#include "study/ended_by.h"

#include <algorithm>

namespace marsim::study {

bool planned(const FlightSetup& setup, const std::string& ended_by) {
  for (EndedBy e : {EndedBy::kApoapsis, EndedBy::kAltitude, EndedBy::kTime, EndedBy::kImpact})
    if (ended_by == to_string(e)) return marsim::planned(setup.scenario.coast, e);
  return false;  // caps, stalls, non-finite states, the sweep's own ends
}

std::string guided_ended_by(const FlightSetup& setup, const RunResult& run) {
  const Scenario& sc = setup.scenario;
  const FlightResult<double>& f = run.flight;
  const std::string word = to_string(f.ended_by);
  if (sc.guidance.mode != GuidanceMode::kAscent || !sc.stages.empty() || f.ended_in_burn ||
      !planned(setup, word))
    return word;
  // As the sequencer tells exhaustion (sim/flight/sequencer.cc, fly_burn).
  const double dry = sc.vehicle.dry_mass_kg;
  if (f.burnout.x[6] <= dry + 1e-9 * std::max(1.0, dry)) return "propellant_exhausted";
  if (f.burnout.t >= sc.burn.duration_s) return "burn_limit";
  return word;
}

}  // namespace marsim::study
