#include "sim/flight/setup.h"

#include <cmath>
#include <stdexcept>

#include "sim/model/reference_frames.h"
#include "sim/scenario/atmosphere_setup.h"

namespace marsim {

FlightSetup prepare_flight(const Scenario& sc, AtmosphereCache* cache) {
  FlightSetup f;
  f.scenario = sc;
  f.model.planet = sc.planet;
  f.model.vehicle = sc.vehicle;
  const FlightAtmosphere atm = prepare_atmosphere(sc, cache);
  f.grid = atm.grid;
  f.atmosphere = atm.at_launch;
  f.model.atmosphere = f.atmosphere.get();
  f.x0 = launch_state(sc.launch, sc.planet, sc.vehicle.mass_kg);
  f.burn_command.engine_on = true;
  f.burn_command.mode = sc.burn.mode;
  f.burn_command.pitch_rad = sc.burn.pitch_deg * kDegToRad;
  f.burn_command.azimuth_rad = sc.burn.azimuth_deg * kDegToRad;
  f.burn_command.eps_rad = sc.burn.eps_deg * kDegToRad;
  f.burn_command.psi_rad = sc.burn.psi_deg * kDegToRad;
  const double mdot = sc.vehicle.mass_flow_kg_s();
  const double t_exhaust = (sc.vehicle.mass_kg - sc.vehicle.dry_mass_kg) / mdot;
  f.burn_end_s = std::min(sc.burn.duration_s, t_exhaust);

  StopRequest& cs = f.coast_stop;
  cs.t_end_s = sc.coast.max_time_s;
  cs.impact_altitude_m = sc.launch.altitude_km * 1e3 - 1.0;
  switch (sc.coast.until) {
    case CoastUntil::kApoapsis: cs.at_apoapsis = true; break;
    case CoastUntil::kAltitude: {
      cs.at_altitude = true;
      cs.altitude_m = sc.coast.altitude_km * 1e3;
      cs.altitude_direction = 0;
      break;
    }
    case CoastUntil::kTime: cs.t_end_s = sc.coast.time_s; break;
    case CoastUntil::kDuration: break;  // set at burn-out (coast_stop_after)
    case CoastUntil::kImpact: break;    // the impact stop below, always armed
  }
  return f;
}

StopRequest coast_stop_after(const FlightSetup& setup, double t_burnout) {
  StopRequest s = setup.coast_stop;
  if (setup.scenario.coast.until == CoastUntil::kDuration)
    s.t_end_s = std::min(s.t_end_s, t_burnout + setup.scenario.coast.duration_s);
  return s;
}

Circularisation circularise(const FlightSetup& setup, const State& x) {
  const auto& sc = setup.scenario;
  const Vec3<double> r_I{x[0], x[1], x[2]}, v_I{x[3], x[4], x[5]};
  const double rn = norm(r_I);
  const double v_r = dot(v_I, r_I) / rn;
  const double v_h = norm(v_I - r_I * (v_r / rn));
  const double v2 = std::sqrt(sc.planet.mu_m3_s2 / rn);
  Circularisation c;
  if (sc.target.inclination_deg && sc.target.plane_change)
    c.plane_change_deg = *sc.target.inclination_deg - inclination_deg(x);
  const double di = c.plane_change_deg * kDegToRad;
  // |v_target - v_I| with v_target horizontal, turned by di from v_I's plane.
  c.dv_m_s = std::sqrt(std::max(0.0, v_r * v_r + v_h * v_h + v2 * v2 - 2.0 * v_h * v2 * std::cos(di)));
  c.propellant_kg = x[6] * (1.0 - std::exp(-c.dv_m_s / (kG0_m_s2 * sc.vehicle.isp_s)));
  c.mass_after_kg = x[6] - c.propellant_kg;
  return c;
}

}  // namespace marsim
