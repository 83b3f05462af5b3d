// The run summary (schema "marsim.summary.v2", docs/summary.md); the
// trajectory CSV is trajectory_csv.h.
#pragma once

#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>

#include "sim/flight/setup.h"
#include "sim/flight/run.h"

namespace marsim {

struct SummaryOptions {
  bool wall_time = true;  // false: "wall_s": null, so runs compare byte for byte
};

void write_summary_json(std::ostream& out, const FlightSetup& setup, const RunResult& run,
                        const SummaryOptions& opt = {});

// The dry mass of the stages separated on the way [kg].
double dropped_dry_kg(const FlightSetup& setup, const FlightResult<double>& f);
// Lift-off mass less the mass at burn-out (or at the end, for a flight that
// ended in the burn) less the dropped dry mass [kg].
double ascent_propellant_kg(const FlightSetup& setup, const FlightResult<double>& f);

}  // namespace marsim
