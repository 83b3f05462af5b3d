#include "study/ended_by.h"

#include <cmath>

#include "sim/flight/solve.h"

namespace marsim::study {
namespace {

const char* planned_stop(const FlightSetup& s) {
  switch (s.scenario.coast.until) {
    case CoastUntil::kApoapsis: return "apoapsis";
    case CoastUntil::kAltitude: return "altitude";
    default: return "time";
  }
}

}  // namespace

std::string derive_ended_by(const FlightSetup& setup, const RunResult& run) {
  const auto& f = run.flight;
  for (double v : f.coast_end.x)
    if (!std::isfinite(v)) return "non_finite";
  for (double v : f.burnout.x)
    if (!std::isfinite(v)) return "non_finite";
  const double km = apoapsis_km(setup, run);
  if (km == -1e9) return "impact";  // solve.h's sentinel: the vehicle came down
  if (f.coast_end.reason == StopReason::kTime) {
    // A time stop is planned for [coast] until = time/duration; otherwise
    // the coast reached max_time_s without its stop.
    if (std::string(planned_stop(setup)) == "time") {
      const double t_cap = setup.scenario.coast.max_time_s;
      return f.coast_end.t >= t_cap ? "time_limit" : "time";
    }
    return "time_limit";
  }
  return to_string(f.coast_end.reason);
}

bool planned(const FlightSetup& setup, const std::string& ended_by) { return ended_by == planned_stop(setup); }

}  // namespace marsim::study
