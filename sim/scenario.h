// A scenario file (INI): the vehicle, launch, burn, coast, target,
// integrator and atmosphere of one run. Every key is validated; every error
// names the file, line and key (ConfigError, exit code 2 in the tools).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim/flight_model.h"
#include "sim/ini.h"
#include "sim/taylor/step_control.h"

namespace marsim {

struct LaunchSite {
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;  // rotating frame
  double altitude_km = 0.0;    // km MOLA
  double ground_speed_m_s = 0.0;
  double flight_path_deg = 0.0;  // above the horizontal
  double heading_deg = 0.0;      // from north, clockwise
};

struct BurnSpec {
  double duration_s = 0.0;
  ThrustMode mode = ThrustMode::kGimbal;
  double eps_deg = 0.0;    // gimbal: constant thrust elevation
  double psi_deg = 0.0;    // gimbal: constant thrust azimuth
  double pitch_deg = 0.0;  // attitude: above the local horizontal
  double azimuth_deg = 0.0;  // attitude: from north, clockwise
};

// One stage of a multi-stage vehicle: it burns its propellant, then drops
// its dry mass (stage separation).
struct StageSpec {
  double propellant_kg = 0.0;
  double dry_kg = 0.0;
};

enum class CoastUntil { kApoapsis, kAltitude, kTime, kDuration };

struct CoastSpec {
  CoastUntil until = CoastUntil::kApoapsis;
  double altitude_km = 0.0;  // kAltitude
  double time_s = 0.0;       // kTime: coast end, seconds after lift-off
  double duration_s = 0.0;   // kDuration: coast length after burn-out
  double max_time_s = 1e5;   // give up (escape) after this time since lift-off
};

struct TargetSpec {
  std::optional<double> apoapsis_km;
  std::optional<double> inclination_deg;
  bool plane_change = true;  // circularisation turns the plane to the inclination
};

struct IntegratorSpec {
  std::string method = "tsi";  // tsi, rkf45, rkf56, rkf78, dopri87, rk4, euler
  double tolerance = 1e-12;
  int order = 0;  // TSI: 0 = from the tolerance
  taylor::StepRule step_rule = taylor::StepRule::kJorbaZou;
  double fixed_step_s = 0.1;  // rk4, euler
  double prephase_s = 0.0;    // TSI: first seconds by RKF78 at 1e-15 (thesis)
  bool rk_stop_at_knots = true;  // Runge-Kutta: end steps at C_D knots, section bounds
  bool rk_predict_knots = false;  // ... cutting steps to end on them (rk_knots = predict)
  bool tsi_compiled = true;  // TSI: generated kernels (tsi_engine = compiled) or the interpreter
};

struct AtmosphereSpec {
  std::string table;  // the first table's path, resolved against the scenario's folder
  std::vector<std::string> tables;  // every table ("a.txt, b.txt"): their columns form one grid
  std::string model = "fit";  // fit (piecewise least squares) or spline (stand-in)
  int stride = 10;    // spline: every stride-th table row is a knot
  double temperature_tol_K = 2.0;  // fit: largest deviation from the table
  double density_tol = 0.02;       // fit: largest deviation of ln rho
  bool enabled = true;
};

enum class GuidanceMode { kFixed, kProfile, kAscent };

// A row of a profile: gimbal angles (eps, psi) or, in attitude mode,
// pitch and azimuth [deg].
struct ProfilePoint {
  double t_s, eps_deg, psi_deg;
};

// [guidance]: how the thrust is pointed and when the engine stops
// (../shared/spec/guidance.md).
struct GuidanceSpec {
  GuidanceMode mode = GuidanceMode::kFixed;
  std::vector<ProfilePoint> profile;  // kProfile: increasing times
  ThrustMode profile_mode = ThrustMode::kGimbal;  // the table's angles: eps, psi or pitch, azimuth
  // kAscent: the target at cut-off, and the law's settings.
  double target_altitude_km = 0.0;    // above the reference radius
  double target_radial_speed_m_s = 0.0;
  double target_horizontal_speed_m_s = 0.0;
  double t_go_initial_s = 370.0;
  double k_b = 0.3048;                // [m/s^3]
  double vertical_rise_s = 10.0;
  double vertical_rise_speed_m_s = 12.19;
  double period_s = 2.0;              // the poll period
  // The vehicle turns to a commanded attitude with constant angular
  // acceleration over the poll (guidance.md, 7); off: it points at once.
  bool attitude_dynamics = false;
};

// Figures a publication reports for this case, to print beside ours.
struct ReportedFigures {
  std::string source;
  std::optional<double> propellant_kg, burnout_fpa_deg, circularisation_dv_m_s, ascent_time_s,
      eps_deg, psi_deg;
};

struct Scenario {
  std::string path;
  std::string name;
  Planet planet;
  Vehicle vehicle;
  std::vector<StageSpec> stages;  // empty: a single stage down to dry_mass_kg
  LaunchSite launch;
  BurnSpec burn;
  CoastSpec coast;
  TargetSpec target;
  IntegratorSpec integrator;
  AtmosphereSpec atmosphere;
  GuidanceSpec guidance;
  ReportedFigures reported;
};

// Reads, applies overrides ("section.key=value"), validates.
Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides = {});
Scenario parse_scenario(Ini& ini, const std::string& path);

}  // namespace marsim
