// The cases of a sweep: every point of the axes' grid (the first axis
// varies slowest) flown with every method and tolerance (tolerances
// fastest). Case i is a pure function of the sweep file and i.
#pragma once

#include <string>
#include <vector>

#include "study/sweep_file.h"

namespace marsim::study {

struct Case {
  long index = 0;
  long point = 0;                    // the grid point (shared by its methods and tolerances)
  std::vector<std::string> values;   // one per axis
  long sample = -1;                  // [dispersions]: the draw (fastest of a point's axes)
  std::vector<std::string> draws;    // one per dispersed key
  std::string method, tolerance;     // "" = the scenario's
};

long num_points(const SweepSpec& sp);
long num_cases(const SweepSpec& sp);
Case case_at(const SweepSpec& sp, long index);

// heading = inclination: the case's target inclination is below its launch
// latitude, where no plane through the site has it (the row says so).
struct Unreachable : ConfigError {
  using ConfigError::ConfigError;
};

// The overrides case c flies with: [set], its axis values, method, tolerance.
std::vector<std::string> case_sets(const SweepSpec& sp, const Case& c);

// Reads the scenario with every [set] line and every axis value (each
// alone), so a wrong key or value fails before the sweep starts, with the
// sweep file's line. Throws ConfigError.
void check_sweep(const SweepSpec& sp);

}  // namespace marsim::study
