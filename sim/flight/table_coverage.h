// How much of a flight lies above the top of its atmosphere table, where
// the profile is no longer the table but its isothermal hydrostatic
// extension (docs/model.md, Atmosphere; docs/scenarios.md, above_table).
// Fed every step end of the flight; the time above the top is summed
// step by step, the altitude taken as linear across a step (the steps of a
// flight end on the table's top, a section bound, unless rk_knots = ignore).
// The drag the flight met up there (its speed lost to drag, by the
// trapezoid rule over the step ends) says whether that matters: the
// warning is given only when it is more than kNegligibleDragAboveTable_m_s.
#pragma once

#include <cmath>
#include <string>
#include <vector>

namespace marsim {

// Speed lost to drag above the table's top below which the extension is
// not worth a warning [m/s]: near a 390 km apoapsis, about 4 r / v = 4.5 km
// of apoapsis per m/s at burn-out, this is about 0.5 m of apoapsis (the
// summary prints it to 1 m) even if the real atmosphere up there were ten
// times the isothermal extension's density.
inline constexpr double kNegligibleDragAboveTable_m_s = 1e-5;

struct TableCoverage {
  double table_top_m = NAN;      // the table's top [m over the reference radius]; NaN: no table
  double highest_m = -HUGE_VAL;  // the highest step end of the flight [m]
  double above_s = 0.0;          // time spent above the top [s]
  double first_above_t_s = NAN;  // when the flight first rose above it [s]; NaN: never
  double drag_dv_above_m_s = 0.0;  // speed lost to drag above the top [m/s], trapezoid over step ends

  // The flight starts at (t_s, h_m) under a table whose top is top_m, with
  // drag acceleration drag_m_s2 [m/s^2] (read only when it starts above).
  void start(double top_m, double t_s, double h_m, double drag_m_s2 = 0.0);
  // The next step end; a no-op before start() (no table). The drag is
  // read only where needs_drag(h_m) says so (0 may be passed elsewhere).
  void observe(double t_s, double h_m, double drag_m_s2 = 0.0);
  // Whether the step ending at altitude h_m has a part above the top, so
  // observe() needs its end's drag; and, on a crossing from below, the drag
  // at its start too (set_start_drag, before observe).
  bool needs_drag(double h_m) const { return has_table() && (h_m > table_top_m || last_h_m_ > table_top_m); }
  bool crossing_up(double h_m) const { return has_table() && h_m > table_top_m && !(last_h_m_ > table_top_m); }
  void set_start_drag(double drag_m_s2) { last_drag_m_s2_ = drag_m_s2; }

  bool has_table() const { return !std::isnan(table_top_m); }
  // Whether some of the flight was above the table's top.
  bool exceeded() const { return has_table() && highest_m > table_top_m; }
  // Whether that cost more than a negligible drag (the warning's test).
  bool matters() const { return exceeded() && drag_dv_above_m_s > kNegligibleDragAboveTable_m_s; }
  // The altitude span above the top [m]: highest less top, 0 when covered.
  double span_above_m() const { return exceeded() ? highest_m - table_top_m : 0.0; }

 private:
  double last_t_s_ = 0.0, last_h_m_ = 0.0, last_drag_m_s2_ = 0.0;
};

// The warning for a flight that rose above its table and met more than a
// negligible drag there (empty otherwise): the table file(s), the top, the highest altitude, how long and over
// what span the flight was above, the drag it met, and what the model does
// there.
std::string above_table_warning(const std::vector<std::string>& tables, const TableCoverage& c);

// The table files as the messages name them: "a.txt, b.txt".
std::string joined_tables(const std::vector<std::string>& tables);

}  // namespace marsim
