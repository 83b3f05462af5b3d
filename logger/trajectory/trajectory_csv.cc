#include "logger/trajectory/trajectory_csv.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "sim/model/reference_frames.h"
#include "sim/taylor/series.h"
#include "sim/text/number_text.h"

namespace marsim {

TrajectoryCsv::TrajectoryCsv(std::FILE* f, const Planet& planet, const atmosphere::Profile* atm, double sample_s)
    : f_(f), planet_(planet), atm_(atm), sample_s_(sample_s) {}

void TrajectoryCsv::start(const State& x0) {
  std::fprintf(f_,
               "t_s,x_I_m,y_I_m,z_I_m,vx_I_m_s,vy_I_m_s,vz_I_m_s,mass_kg,altitude_km,latitude_deg,"
               "longitude_deg,ground_speed_m_s,inertial_speed_m_s,flight_path_deg,heading_deg,"
               "mach,dynamic_pressure_Pa,phase,event\n");
  write(Row{0.0, x0, phase_, "launch"});
}

void TrajectoryCsv::frame(double t_start_s, const State& x_start, const std::vector<TaylorStepRecord>& steps,
                          const std::vector<FlightEvent>& events) {
  std::vector<Row> rows;
  if (steps.empty() && rows.empty() && t_start_s > 0) rows.push_back(Row{t_start_s, x_start, nullptr, ""});
  for (const TaylorStepRecord& s : steps) {
    const int n = s.order + 1;
    auto at = [&](double tau) {
      State x{};
      for (int i = 0; i < kStateSize; ++i) x[i] = taylor::eval_poly(s.coefficients.data() + i * n, s.order, tau);
      return x;
    };
    if (sample_s_ <= 0) {
      rows.push_back(Row{s.t0_s + s.h_s, at(s.h_s), nullptr, ""});
      continue;
    }
    // Each sample time once: from the first step that reaches it.
    for (;;) {
      const double t = static_cast<double>(next_sample_) * sample_s_;
      if (t >= s.t0_s + s.h_s) break;
      if (t >= s.t0_s) rows.push_back(Row{t, at(t - s.t0_s), nullptr, ""});
      ++next_sample_;
    }
  }
  for (const FlightEvent& e : events) rows.push_back(Row{e.t_s, e.x, nullptr, e.kind});
  // In time order; at equal times the samples first, then the events as they came.
  std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) {
    if (a.t_s != b.t_s) return a.t_s < b.t_s;
    return a.event.empty() && !b.event.empty();
  });
  for (Row& r : rows) {
    // The phase from this row on: the burn ends at burn-out (or cut-off).
    if (r.event == "burnout" || r.event == "cutoff") phase_ = "coast";
    r.phase = phase_;
    write(r);
  }
}

void TrajectoryCsv::write(const Row& r) {
  const Derived d = derive(r.t_s, r.x, planet_, atm_);
  // The state to 17 significant digits (it reads back), the derived columns to 12 (sim/text).
  std::string line = significant_text(r.t_s, 17);
  for (double v : r.x) line += "," + significant_text(v, 17);
  for (double v : {d.altitude_km, d.latitude_deg, d.longitude_deg, d.ground_speed_m_s, d.inertial_speed_m_s,
                   d.flight_path_deg, d.heading_deg, d.mach, d.dynamic_pressure_Pa})
    line += "," + significant_text(v, 12);
  line += std::string(",") + r.phase + "," + r.event + "\n";
  std::fputs(line.c_str(), f_);
}

}  // namespace marsim
