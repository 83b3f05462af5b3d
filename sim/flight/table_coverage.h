// How much of a flight lies above the top of its atmosphere table, where
// the profile is no longer the table but its isothermal hydrostatic
// extension (docs/model.md, Atmosphere; docs/scenarios.md, above_table).
// Fed every step end of the flight; the time above the top is summed
// step by step, the altitude taken as linear across a step (the steps of a
// flight end on the table's top, a section bound, unless rk_knots = ignore).
#pragma once

#include <cmath>
#include <string>
#include <vector>

namespace marsim {

struct TableCoverage {
  double table_top_m = NAN;      // the table's top [m over the reference radius]; NaN: no table
  double highest_m = -HUGE_VAL;  // the highest step end of the flight [m]
  double above_s = 0.0;          // time spent above the top [s]
  double first_above_t_s = NAN;  // when the flight first rose above it [s]; NaN: never

  // The flight starts at (t_s, h_m) under a table whose top is top_m.
  void start(double top_m, double t_s, double h_m);
  // The next step end; a no-op before start() (no table).
  void observe(double t_s, double h_m);

  bool has_table() const { return !std::isnan(table_top_m); }
  // Whether some of the flight was above the table's top.
  bool exceeded() const { return has_table() && highest_m > table_top_m; }
  // The altitude span above the top [m]: highest less top, 0 when covered.
  double span_above_m() const { return exceeded() ? highest_m - table_top_m : 0.0; }

 private:
  double last_t_s_ = 0.0, last_h_m_ = 0.0;
};

// The warning for a flight that rose above its table (empty when it did
// not): the table file(s), the top, the highest altitude, how long and over
// what span the flight was above, and what the model does there.
std::string above_table_warning(const std::vector<std::string>& tables, const TableCoverage& c);

// The table files as the messages name them: "a.txt, b.txt".
std::string joined_tables(const std::vector<std::string>& tables);

}  // namespace marsim
