// What marsim-solo prints on the console: a flight's summary, a comparison
// of two methods (thesis 6.3.6), a validation table against a
// publication's figures, and the errors against the float128 reference.
#pragma once

#include "sim/flight/run.h"
#include "sim/flight/solve.h"

namespace marsim {

void print_summary(const FlightSetup& s, const RunResult& r);
// On stderr, once after a flight: "PROGRAM: warning: ..." when the flight
// rose above its atmosphere table's top (table_coverage.h) and went on
// (above_table = warn); nothing otherwise.
void warn_above_table(const char* program, const FlightSetup& s, const RunResult& r);
void print_compare(const RunResult& a, const RunResult& b);
void print_validation(const FlightSetup& s, const SolveResult& sol);
void print_reference_errors(const RunResult& run, const FlightResult<quad>& ref);

}  // namespace marsim
