// Launch conversion and derived outputs (docs/model.md, Launch conditions and
// Derived outputs). Pure functions on double states.
#pragma once

#include "atmosphere/profile.h"
#include "sim/model/flight_model.h"

namespace marsim {

// Launch conditions (docs/model.md, Launch conditions).
struct LaunchSite {
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;  // rotating frame
  double altitude_km = 0.0;    // km MOLA
  double ground_speed_m_s = 0.0;
  double flight_path_deg = 0.0;  // above the horizontal
  double heading_deg = 0.0;      // from north, clockwise
};


// r0, v0 in I at t = 0 (I aligned with R) from the launch site; mass m0.
State launch_state(const LaunchSite& site, const Planet& planet, double mass_kg);

// Ground-relative velocity V_G = v - Omega x r, in I.
Vec3<double> ground_velocity(const State& x, const Planet& planet);

struct Derived {
  double altitude_km;      // |r| - R, km MOLA
  double latitude_deg;     // geocentric
  double longitude_deg;    // rotating frame, (-180, 180]
  double ground_speed_m_s;
  double inertial_speed_m_s;
  double flight_path_deg;  // of V_G above the local horizontal
  double heading_deg;      // of V_G from north, clockwise, [0, 360)
  double radial_speed_m_s;      // v . r/|r| (inertial)
  double horizontal_speed_m_s;  // |v - radial part| (inertial)
  double mach;                  // 0 without an atmosphere
  double dynamic_pressure_Pa;   // 0.5 rho |V_G|^2
};

Derived derive(double t, const State& x, const Planet& planet, const atmosphere::Profile* atm);

struct Kepler {
  double a_m, e, i_deg, raan_deg, argp_deg, true_anomaly_deg;
  double periapsis_alt_km, apoapsis_alt_km;  // over the reference radius
};
Kepler kepler(const State& x, const Planet& planet);

double inclination_deg(const State& x);

}  // namespace marsim
