// A sweep's nominal (docs/sweeps.md, "The nominal"): the one case every
// row's d_propellant_kg is measured against, declared in the sweep file
//   nominal = scenario                       (the scenario's own value of every axis)
//   nominal = key=value, method=..., tolerance=...   (any axis not named: the scenario's)
// It must be on the grid: a value of every axis, one of the methods and
// tolerances the sweep lists. Errors name the sweep file's line.
#pragma once

#include <string>

#include "study/sweep_file.h"

namespace marsim::study {

// Fills sp's nominal_values, nominal_method and nominal_tolerance from the
// key's text; throws ConfigError naming `where` (file:line).
void resolve_nominal(const std::string& text, const std::string& where, SweepSpec* sp);

// The nominal's case index; -1 when the sweep declares none.
long nominal_case(const SweepSpec& sp);

}  // namespace marsim::study
