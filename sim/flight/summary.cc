#include "sim/flight/summary.h"

#include <cmath>

#include "sim/model/reference_frames.h"

namespace marsim {

std::string fmt17(double x) {
  if (!std::isfinite(x)) return "null";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

namespace {

std::string quote(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') { o += '\\'; o += c; }
    else if (static_cast<unsigned char>(c) < 0x20) { char b[8]; std::snprintf(b, sizeof b, "\\u%04x", c); o += b; }
    else o += c;
  }
  return o + "\"";
}

void point(std::ostream& o, const char* name, const PhaseEnd<double>& p, const FlightSetup& s,
           bool last) {
  const Derived d = derive(p.t, p.x, s.scenario.planet, s.model.atmosphere);
  o << "  " << quote(name) << ": {\n"
    << "    \"t\": " << fmt17(p.t) << ",\n"
    << "    \"r_I\": [" << fmt17(p.x[0]) << ", " << fmt17(p.x[1]) << ", " << fmt17(p.x[2]) << "],\n"
    << "    \"v_I\": [" << fmt17(p.x[3]) << ", " << fmt17(p.x[4]) << ", " << fmt17(p.x[5]) << "],\n"
    << "    \"mass\": " << fmt17(p.x[6]) << ",\n"
    << "    \"altitude_km\": " << fmt17(d.altitude_km) << ",\n"
    << "    \"flight_path_deg\": " << fmt17(d.flight_path_deg) << ",\n"
    << "    \"inclination_deg\": " << fmt17(inclination_deg(p.x)) << ",\n"
    << "    \"radial_speed\": " << fmt17(d.radial_speed_m_s) << ",\n"
    << "    \"horizontal_speed\": " << fmt17(d.horizontal_speed_m_s) << ",\n"
    << "    \"ended_by\": " << quote(to_string(p.reason)) << "\n"
    << "  }" << (last ? "\n" : ",\n");
}

}  // namespace

void write_summary_json(std::ostream& o, const FlightSetup& s, const RunResult& run,
                        const SummaryOptions& opt) {
  const auto& f = run.flight;
  const double m0 = s.scenario.vehicle.mass_kg;
  o << "{\n"
    << "  \"schema\": \"marsim.summary.v1\",\n"
    << "  \"scenario\": " << quote(s.scenario.name) << ",\n"
    << "  \"integrator\": " << quote(run.method) << ",\n"
    << "  \"tolerance\": " << fmt17(run.tolerance) << ",\n"
    << "  \"ended_by\": " << quote(to_string(f.ended_by)) << ",\n"
    << "  \"planned\": " << (planned(s.scenario.coast, f.ended_by) ? "true" : "false") << ",\n";
  if (!f.end_detail.empty()) o << "  \"end_detail\": " << quote(f.end_detail) << ",\n";
  // The burn-out only when the burn ended; the coast's end point named by
  // what ended the flight.
  if (!f.ended_in_burn) point(o, "burnout", f.burnout, s, false);
  const char* coast_name = f.ended_by == EndedBy::kImpact                 ? "impact"
                           : !planned(s.scenario.coast, f.ended_by)       ? "end"
                           : s.scenario.coast.until == CoastUntil::kApoapsis ? "apoapsis"
                                                                           : "coast_end";
  point(o, coast_name, f.coast_end, s, false);
  const Kepler k = kepler(f.ended_in_burn ? f.coast_end.x : f.burnout.x, s.scenario.planet);
  o << "  \"orbit\": {\"periapsis_km\": " << fmt17(k.periapsis_alt_km)
    << ", \"apoapsis_km\": " << fmt17(k.apoapsis_alt_km) << ", \"inclination_deg\": "
    << fmt17(k.i_deg) << "},\n";
  if (f.circularised)
    o << "  \"circularisation\": {\"dv\": " << fmt17(f.circularisation.dv_m_s)
      << ", \"propellant\": " << fmt17(f.circularisation.propellant_kg)
      << ", \"plane_change_deg\": " << fmt17(f.circularisation.plane_change_deg) << "},\n";
  else
    o << "  \"circularisation\": null,\n";
  o << "  \"ascent_propellant\": " << fmt17(m0 - (f.ended_in_burn ? f.coast_end.x[6] : f.burnout.x[6])) << ",\n";
  {
    const auto& x = f.coast_end.x;
    o << "  \"final\": {\"t\": " << fmt17(f.coast_end.t) << ", \"speed\": "
      << fmt17(std::sqrt(x[3] * x[3] + x[4] * x[4] + x[5] * x[5])) << "},\n";
  }
  if (!f.stages.empty()) {
    o << "  \"stages\": [";
    for (size_t i = 0; i < f.stages.size(); ++i)
      o << (i ? ", " : "") << "{\"dv\": " << fmt17(f.stages[i].dv_m_s) << ", \"t_burn\": "
        << fmt17(f.stages[i].t_burn_s) << "}";
    o << "],\n";
  }
  o << "  \"stats\": {\"steps\": " << f.stats.steps << ", \"rejected\": " << f.stats.rejected
    << ", \"rhs_evals\": " << f.stats.rhs_evals << ", \"event_steps\": " << f.stats.event_steps
    << ", \"wall_s\": " << (opt.wall_time ? fmt17(run.wall_s) : std::string("null")) << "}\n";
  o << "}\n";
}

CsvTrajectory::CsvTrajectory(std::FILE* f, const FlightSetup& setup) : f_(f), setup_(setup) {}

void CsvTrajectory::start(const State& x0) {
  std::fprintf(f_,
               "t_s,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,mass_kg,altitude_km,latitude_deg,"
               "longitude_deg,ground_speed_m_s,inertial_speed_m_s,flight_path_deg,heading_deg,"
               "mach,dynamic_pressure_Pa,phase\n");
  row(0.0, x0);
}

void CsvTrajectory::on_step(const double& t, const State& x) { row(t, x); }

// The phase of the step that ended at a row: burning while the mass falls.

void CsvTrajectory::row(double t, const State& x) {
  const Derived d = derive(t, x, setup_.scenario.planet, setup_.model.atmosphere);
  std::fprintf(f_, "%.17g", t);
  for (double v : x) std::fprintf(f_, ",%.17g", v);
  const char* phase = t == 0.0 ? "launch" : x[6] < last_mass_ ? "burn" : "coast";
  last_mass_ = x[6];
  std::fprintf(f_, ",%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%s\n", d.altitude_km,
               d.latitude_deg, d.longitude_deg, d.ground_speed_m_s, d.inertial_speed_m_s,
               d.flight_path_deg, d.heading_deg, d.mach, d.dynamic_pressure_Pa, phase);
}

}  // namespace marsim
