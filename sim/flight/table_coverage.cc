#include "sim/flight/table_coverage.h"

#include <algorithm>
#include <cstdio>

namespace marsim {

void TableCoverage::start(double top_m, double t_s, double h_m) {
  table_top_m = top_m;
  highest_m = h_m;
  above_s = 0.0;
  first_above_t_s = h_m > top_m ? t_s : NAN;
  last_t_s_ = t_s;
  last_h_m_ = h_m;
}

void TableCoverage::observe(double t_s, double h_m) {
  if (!has_table()) return;
  const double t0 = last_t_s_, h0 = last_h_m_, dt = t_s - t0, top = table_top_m;
  last_t_s_ = t_s;
  last_h_m_ = h_m;
  highest_m = std::max(highest_m, h_m);
  if (!(h0 > top) && !(h_m > top)) return;  // all of the step at or below the top
  if (h0 > top && h_m > top) {
    above_s += dt;
    return;
  }
  // The step crosses the top: the part above, the altitude linear in t.
  const double f_cross = (top - h0) / (h_m - h0);  // in [0, 1]: where it crosses
  if (h_m > top) {
    above_s += (1 - f_cross) * dt;
    if (std::isnan(first_above_t_s)) first_above_t_s = t0 + f_cross * dt;
  } else {
    above_s += f_cross * dt;
  }
}

std::string joined_tables(const std::vector<std::string>& tables) {
  std::string names;
  for (const auto& t : tables) names += (names.empty() ? "" : ", ") + t;
  return names;
}

std::string above_table_warning(const std::vector<std::string>& tables, const TableCoverage& c) {
  if (!c.exceeded()) return "";
  char b[400];
  std::snprintf(b, sizeof b,
                " ends at %.3f km, but the flight rose to %.3f km: %.3f s of it (from t = %.3f s; %.3f km of "
                "altitude, %.3f to %.3f km) flew above the table, in the model's isothermal extension of it "
                "(docs/model.md, Atmosphere); [atmosphere] above_table = error makes this an error",
                c.table_top_m * 1e-3, c.highest_m * 1e-3, c.above_s, c.first_above_t_s, c.span_above_m() * 1e-3,
                c.table_top_m * 1e-3, c.highest_m * 1e-3);
  return "the atmosphere table " + joined_tables(tables) + b;
}

}  // namespace marsim
