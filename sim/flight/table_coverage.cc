#include "sim/flight/table_coverage.h"

#include <algorithm>
#include <cstdio>

namespace marsim {

void TableCoverage::start(double top_m, double t_s, double h_m, double drag_m_s2) {
  table_top_m = top_m;
  highest_m = h_m;
  above_s = 0.0;
  drag_dv_above_m_s = 0.0;
  last_drag_m_s2_ = drag_m_s2;
  first_above_t_s = h_m > top_m ? t_s : NAN;
  last_t_s_ = t_s;
  last_h_m_ = h_m;
}

void TableCoverage::observe(double t_s, double h_m, double drag_m_s2) {
  if (!has_table()) return;
  const double t0 = last_t_s_, h0 = last_h_m_, a0 = last_drag_m_s2_, dt = t_s - t0, top = table_top_m;
  last_t_s_ = t_s;
  last_h_m_ = h_m;
  last_drag_m_s2_ = drag_m_s2;
  highest_m = std::max(highest_m, h_m);
  if (!(h0 > top) && !(h_m > top)) return;  // all of the step at or below the top
  if (h0 > top && h_m > top) {
    above_s += dt;
    drag_dv_above_m_s += 0.5 * (a0 + drag_m_s2) * dt;
    return;
  }
  // The step crosses the top: the part above, the altitude and the drag
  // linear in t.
  const double f_cross = (top - h0) / (h_m - h0);  // in [0, 1]: where it crosses
  const double a_cross = a0 + f_cross * (drag_m_s2 - a0);
  if (h_m > top) {
    above_s += (1 - f_cross) * dt;
    drag_dv_above_m_s += 0.5 * (a_cross + drag_m_s2) * (1 - f_cross) * dt;
    if (std::isnan(first_above_t_s)) first_above_t_s = t0 + f_cross * dt;
  } else {
    above_s += f_cross * dt;
    drag_dv_above_m_s += 0.5 * (a0 + a_cross) * f_cross * dt;
  }
}

std::string joined_tables(const std::vector<std::string>& tables) {
  std::string names;
  for (const auto& t : tables) names += (names.empty() ? "" : ", ") + t;
  return names;
}

std::string above_table_warning(const std::vector<std::string>& tables, const TableCoverage& c) {
  if (!c.matters()) return "";
  char b[480];
  std::snprintf(b, sizeof b,
                " ends at %.3f km, but the flight rose to %.3f km: %.3f s of it (from t = %.3f s; %.3f km of "
                "altitude, %.3f to %.3f km) flew above the table, in the model's isothermal extension of it "
                "(docs/model.md, Atmosphere), and lost %.3g m/s to drag there; [atmosphere] above_table = "
                "error makes this an error",
                c.table_top_m * 1e-3, c.highest_m * 1e-3, c.above_s, c.first_above_t_s, c.span_above_m() * 1e-3,
                c.table_top_m * 1e-3, c.highest_m * 1e-3, c.drag_dv_above_m_s);
  return "the atmosphere table " + joined_tables(tables) + b;
}

}  // namespace marsim
