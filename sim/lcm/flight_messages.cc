#include "sim/lcm/flight_messages.h"

#include <cmath>

#include "sim/flight/ending.h"
#include "sim/flight/summary.h"
#include "sim/model/reference_frames.h"

namespace marsim::net {
namespace {

// Position and velocity of a state into a message's r_I, v_I.
void put_r_v(const State& x, double* r_I, double* v_I) {
  for (int i = 0; i < 3; ++i) {
    r_I[i] = x[i];
    v_I[i] = x[i + 3];
  }
}

}  // namespace

vehicle_state_t to_message(double t_s, const State& x, const FlightSetup& s, FlightPhase phase) {
  const Derived d = derive(t_s, x, s.scenario.planet, s.model.atmosphere);
  vehicle_state_t m{};
  m.t_s = t_s;
  put_r_v(x, m.r_I, m.v_I);
  m.mass_kg = x[6];
  m.altitude_km = d.altitude_km;
  m.latitude_deg = d.latitude_deg;
  m.longitude_deg = d.longitude_deg;
  m.ground_speed_m_s = d.ground_speed_m_s;
  m.inertial_speed_m_s = d.inertial_speed_m_s;
  m.flight_path_deg = d.flight_path_deg;
  m.heading_deg = d.heading_deg;
  m.mach = d.mach;
  m.dynamic_pressure_Pa = d.dynamic_pressure_Pa;
  m.phase = static_cast<int8_t>(phase);
  return m;
}

run_summary_t to_message(const FlightSetup& s, const RunResult& run, const std::string& summary_json) {
  const auto& f = run.flight;
  const Derived b = derive(f.burnout.t, f.burnout.x, s.scenario.planet, s.model.atmosphere);
  const Derived c = derive(f.coast_end.t, f.coast_end.x, s.scenario.planet, s.model.atmosphere);
  const Kepler k = kepler(f.burnout.x, s.scenario.planet);
  run_summary_t m{};
  m.scenario = s.scenario.name;
  m.integrator = run.method;
  m.burnout_t_s = f.burnout.t;
  m.burnout_altitude_km = b.altitude_km;
  m.burnout_flight_path_deg = b.flight_path_deg;
  m.burnout_inertial_speed_m_s = b.inertial_speed_m_s;
  m.burnout_mass_kg = f.burnout.x[6];
  m.burnout_ended_by = to_string(f.burnout.reason);
  m.coast_end_t_s = f.coast_end.t;
  m.coast_end_altitude_km = c.altitude_km;
  m.coast_ended_by = to_string(f.ended_by);
  m.planned = planned(s.scenario.coast, f.ended_by);
  m.apoapsis_altitude_km = f.ended_by == EndedBy::kApoapsis ? c.altitude_km : std::nan("");
  m.burnout_osculating_apoapsis_km = k.apoapsis_alt_km;
  m.burnout_osculating_periapsis_km = k.periapsis_alt_km;
  m.ascent_propellant_kg = ascent_propellant_kg(s, f);
  m.circularisation_dv_m_s = f.circularised ? f.circularisation.dv_m_s : std::nan("");
  m.circularisation_propellant_kg = f.circularised ? f.circularisation.propellant_kg : std::nan("");
  m.steps = f.stats.steps;
  m.summary_json = summary_json;
  return m;
}

}  // namespace marsim::net
