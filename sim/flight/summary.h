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

// Lift-off mass less the mass at burn-out less the dry mass of the stages
// dropped on the way [kg].
double ascent_propellant_kg(const FlightSetup& setup, const FlightResult<double>& f);

std::string fmt17(double x);  // shortest round-trip form ("%.17g")

}  // namespace marsim
