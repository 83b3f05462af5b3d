#include "sim/flight/summary.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "sim/isa/isa.h"
#include "sim/model/reference_frames.h"
#include "sim/text/json_text.h"
#include "sim/propagators/rk_propagator.h"

namespace marsim {

namespace {

using Json = nlohmann::ordered_json;

Json number(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

Json point(const PhaseEnd<double>& p, const FlightSetup& s) {
  const Derived d = derive(p.t, p.x, s.scenario.planet, s.model.atmosphere);
  Json j;
  j["t_s"] = number(p.t);
  j["r_I_m"] = {number(p.x[0]), number(p.x[1]), number(p.x[2])};
  j["v_I_m_s"] = {number(p.x[3]), number(p.x[4]), number(p.x[5])};
  j["mass_kg"] = number(p.x[6]);
  j["altitude_km"] = number(d.altitude_km);
  j["latitude_deg"] = number(d.latitude_deg);
  j["longitude_deg"] = number(d.longitude_deg);
  j["flight_path_deg"] = number(d.flight_path_deg);
  j["inclination_deg"] = number(inclination_deg(p.x));
  j["inertial_speed_m_s"] = number(d.inertial_speed_m_s);
  j["radial_speed_m_s"] = number(d.radial_speed_m_s);
  j["horizontal_speed_m_s"] = number(d.horizontal_speed_m_s);
  return j;
}

}  // namespace

// The propellant burnt in the ascent: lift-off mass less the mass at the
// end of the burn less the dry mass of the stages dropped on the way.
double dropped_dry_kg(const FlightSetup& s, const FlightResult<double>& f) {
  double kg = 0;
  for (int k = 0; k < f.stages_separated; ++k) kg += s.scenario.stages[k].dry_kg;
  return kg;
}

double ascent_propellant_kg(const FlightSetup& s, const FlightResult<double>& f) {
  const PhaseEnd<double>& end = f.ended_in_burn ? f.coast_end : f.burnout;
  return s.scenario.vehicle.mass_kg - end.x[6] - dropped_dry_kg(s, f);
}

void write_summary_json(std::ostream& o, const FlightSetup& s, const RunResult& run,
                        const SummaryOptions& opt) {
  const auto& f = run.flight;
  const auto& sc = s.scenario;
  Json j;
  j["schema"] = "marsim.summary.v2";
  j["scenario"] = sc.name;
  Json ig;
  ig["method"] = run.method;
  if (is_fixed_step_method(run.method)) {
    ig["fixed_step_s"] = number(sc.integrator.fixed_step_s);
  } else {
    ig["tolerance"] = number(run.tolerance);
  }
  // The instruction set the propagators ran in (auto resolved, sim/isa/isa.h).
  ig["isa"] = isa::name(isa::resolve(sc.integrator.isa));
  j["integrator"] = ig;
  j["ended_by"] = to_string(f.ended_by);
  j["planned"] = planned(sc.coast, f.ended_by);
  if (!f.end_detail.empty()) j["end_detail"] = f.end_detail;
  // The burn-out only when the burn ended; the end point named by what
  // ended the flight.
  if (!f.ended_in_burn) j["burnout"] = point(f.burnout, s);
  const char* end_name = f.ended_by == EndedBy::kImpact              ? "impact"
                         : !planned(sc.coast, f.ended_by)             ? "end"
                         : sc.coast.until == CoastUntil::kApoapsis   ? "apoapsis"
                                                                     : "coast_end";
  j[end_name] = point(f.coast_end, s);
  const Kepler k = kepler(f.ended_in_burn ? f.coast_end.x : f.burnout.x, sc.planet);
  j["orbit_at_burnout"] = {{"periapsis_km", number(k.periapsis_alt_km)},
                           {"apoapsis_km", number(k.apoapsis_alt_km)},
                           {"inclination_deg", number(k.i_deg)}};
  if (f.circularised)
    j["circularisation"] = {{"dv_m_s", number(f.circularisation.dv_m_s)},
                            {"propellant_kg", number(f.circularisation.propellant_kg)},
                            {"plane_change_deg", number(f.circularisation.plane_change_deg)},
                            {"mass_after_kg", number(f.circularisation.mass_after_kg)}};
  else
    j["circularisation"] = nullptr;
  j["ascent_propellant_kg"] = number(ascent_propellant_kg(s, f));
  // The flight against its atmosphere table's top (null: no table).
  const TableCoverage& c = f.above_table;
  if (c.has_table())
    j["above_table"] = {{"table_top_km", number(c.table_top_m * 1e-3)},
                        {"highest_km", number(c.highest_m * 1e-3)},
                        {"time_above_s", number(c.above_s)},
                        {"span_above_km", number(c.span_above_m() * 1e-3)},
                        {"first_above_t_s", number(c.first_above_t_s)},
                        {"drag_dv_above_m_s", number(c.drag_dv_above_m_s)}};
  else
    j["above_table"] = nullptr;
  if (!f.stages.empty()) {
    Json st = Json::array();
    for (const auto& x : f.stages)
      st.push_back({{"dv_m_s", number(x.dv_m_s)}, {"t_burn_s", number(x.t_burn_s)},
                    {"t_end_s", number(x.t_separation_s)}});
    j["stages"] = st;
  }
  j["stats"] = {{"steps", f.stats.steps},
                {"rejected", f.stats.rejected},
                {"rhs_evals", f.stats.rhs_evals},
                {"event_steps", f.stats.event_steps},
                {"wall_s", opt.wall_time ? number(run.wall_s) : Json(nullptr)}};
  o << json_text(j) << "\n";
}

}  // namespace marsim
