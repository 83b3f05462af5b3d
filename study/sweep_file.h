// A sweep file (docs/sweeps.md): a base scenario, the axes of a grid of
// cases, the integrators and tolerances to fly each with, and the mode
// (angles fixed, or re-solved for the target apoapsis). Every error names
// the sweep file and line.
#pragma once

#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "sim/scenario/ini.h"
#include "sim/scenario/scenario.h"
#include "study/dispersion.h"

namespace marsim::study {

// One axis of the grid: a scenario key and its values, as the text each
// case sets (`--set key=value`).
struct Axis {
  std::string key;  // "section.key", e.g. launch.flight_path_deg
  std::vector<std::string> values;
  std::string origin;  // file:line
};

enum class SweepMode { kFixed, kSolve };

// The largest sweep read: the case count is computed from the file's
// lines before any axis is expanded, and refused above these.
inline constexpr long kMaxAxisValues = 1000000;   // values of one axis, or tolerances
inline constexpr long kMaxCases = 10000000;       // cases of a sweep

struct SweepSpec {
  std::string path;           // the sweep file
  std::uint64_t text_fnv1a = 0;  // FNV-1a 64 of the sweep file's bytes (study/inputs.h)
  int thinned_to = 0;         // --thin N (0: not thinned)
  // file:line of each [sweep] key ("scenario", "methods", ...) and of each
  // section's header ("[sweep]", "[dispersions]"): what errors name.
  std::map<std::string, std::string> origins;
  std::string scenario_path;  // resolved against the sweep file's folder
  ScenarioText scenario;      // the scenario file, read once: every case is made from it
  SweepMode mode = SweepMode::kFixed;
  std::string solve_key = "burn.eps_deg";  // solve: the input re-solved
  double target_apoapsis_km = 0;           // solve: 0 = the scenario's [target]
  std::vector<std::string> methods;     // empty: the scenario's
  std::vector<std::string> tolerances;  // empty: the scenario's
  bool reference = false;               // error_vs_reference_m from the float128 reference
  double reference_tolerance = 1e-28;
  double case_wall_limit_s = 0;         // 0: none
  // hold = propellant: every case's burn time is the base scenario's
  // propellant over the case's own mass flow (thrust and Isp axes).
  bool hold_propellant = false;
  double held_propellant_kg = 0;  // hold = propellant: the base scenario's burn time x mass flow
  // heading = inclination: every case's launch.heading_deg is the
  // northbound azimuth to its target.inclination_deg from its latitude,
  // sin(az) = cos(i) / cos(phi), az = asin(...) in [-90, 90] (as 0-360).
  bool heading_from_inclination = false;
  // nominal = ... (study/nominal.h, docs/sweeps.md): the one case every
  // row's d_propellant_kg is measured against: a value of every axis (the
  // axis's own text), a method and a tolerance ("" when the sweep lists none).
  bool has_nominal = false;
  std::vector<std::string> nominal_values;
  std::string nominal_method, nominal_tolerance;
  double nominal_total_propellant_kg = NAN;  // fly_nominal: the nominal row's total_propellant_kg
  std::vector<std::string> sets;        // [set]: overrides of every case
  std::vector<std::string> set_origins; // file:line of each of sets
  std::vector<Axis> axes;               // [axes], in file order; first axis varies slowest
  // [dispersions]: `samples` Monte Carlo draws of every point (0: none).
  long samples = 0;
  std::uint64_t seed = 1;
  std::vector<Dispersion> dispersions;
  // --timing interleaved (not of the file): the rows end with the columns
  // cpu_s_min and cpu_s_spread (study/engine.h, run_interleaved).
  bool timing_columns = false;
};

// The text without its leading and trailing blanks (spaces, tabs, CR).
std::string trim(const std::string& s);

// Throws ConfigError naming file:line.
SweepSpec parse_sweep_file(const std::string& path);
SweepSpec parse_sweep_string(const std::string& text, const std::string& name);

// The values of an axis: "a:b:step" (a range, b included when reached),
// "a:b:N/decade" (N values a decade, logarithmic), or "v1, v2, ...". In a
// sweep file, a leading '*' makes them factors of the scenario's value.
// More than kMaxAxisValues is a ConfigError naming `where`.
std::vector<std::string> axis_values(const std::string& text, const std::string& where);
// How many values axis_values gives, computed without making them.
long axis_count(const std::string& text, const std::string& where);

// The line of a [sweep] key or section header ("[dispersions]"), or the
// file's name when it has none.
std::string origin_of(const SweepSpec& sp, const std::string& key);

// The scenario reader names an override "--set key=value"; the sweep's
// come from its lines (assignment -> file:line): each is named by its line
// instead. Returns the message unchanged when it names none.
std::string named_by_lines(std::string why, const std::vector<std::pair<std::string, std::string>>& assignments_at);

// Keeps n values of every axis and of the tolerances (the first, the last
// and evenly between, by index) and at most n samples: a quick look at a
// big sweep (--thin).
void thin(SweepSpec* sp, int n);

}  // namespace marsim::study
