// A scenario file (INI): the vehicle, launch, burn, coast, target,
// integrator and atmosphere of one run. Every key is validated; every error
// names the file, line and key (ConfigError, exit code 2 in the tools).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/model/flight_model.h"
#include "sim/model/reference_frames.h"
#include "sim/scenario/ini.h"
#include "sim/propagators/make_propagator.h"

namespace marsim {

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

enum class CoastUntil { kApoapsis, kAltitude, kTime, kDuration, kImpact };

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

struct AtmosphereSpec {
  std::string table;  // the first table's path, resolved against the scenario's folder
  std::vector<std::string> tables;  // every table ("a.txt, b.txt"): their columns form one grid
  std::string model = "fit";  // fit (piecewise least squares) or spline (stand-in)
  int stride = 10;    // spline: every stride-th table row is a knot
  double temperature_tol_K = 2.0;  // fit: largest deviation from the table
  double density_tol = 0.02;       // fit: largest deviation of ln rho
  bool enabled = true;
  // Monte Carlo: the density times exp(dispersion sigD(h)/100 z(h)), z a
  // Gaussian process of correlation length density_correlation_km drawn by
  // density_seed (atmosphere/dispersion.h); 0: the table as it is.
  double density_dispersion = 0.0;       // [standard deviations of the table's sigD]
  double density_correlation_km = 10.0;  // [km]
  int density_seed = 1;
  // A flight that rises above the table's top (into the isothermal
  // extension, docs/model.md): warn (stderr, summary.json above_table) or
  // error (the flight ends there: ended_by above_table, exit 3).
  bool above_table_is_error = false;
};

enum class GuidanceMode { kFixed, kProfile, kAscent };

// A row of a profile [s, deg, deg]: in gimbal mode the thrust elevation
// eps_T and azimuth psi_T in the trajectory frame B; in attitude mode the
// pitch above the local horizontal and the azimuth from north.
struct ProfilePoint {
  double t_s, elevation_deg, azimuth_deg;
};

// [guidance]: how the thrust is pointed and when the engine stops
// (docs/guidance.md).
struct GuidanceSpec {
  GuidanceMode mode = GuidanceMode::kFixed;
  std::vector<ProfilePoint> profile;  // kProfile: increasing times
  ThrustMode profile_mode = ThrustMode::kGimbal;  // the table's angles: eps, psi or pitch, azimuth
  // kAscent: the target at cut-off, and the law's settings.
  double target_altitude_km = 0.0;    // above the reference radius
  double target_radial_speed_m_s = 0.0;
  double target_horizontal_speed_m_s = 0.0;
  double t_go_initial_s = 370.0;
  double k_b_m_s3 = 0.3048;           // the position term's limit: B in [-k_b tau, 0]
  double vertical_rise_s = 10.0;
  double vertical_rise_speed_m_s = 12.19;
  double period_s = 2.0;              // the poll period
  // The vehicle turns to a commanded attitude with constant angular
  // acceleration over the poll (docs/guidance.md, Attitude dynamics); off: it points at once.
  bool attitude_dynamics = false;
  // kAscent: a constant error of the vehicle's pointing, added to every
  // commanded pitch and azimuth (a misaligned IMU or thrust axis; Monte
  // Carlo dispersions) [deg].
  double pointing_error_pitch_deg = 0.0;
  double pointing_error_azimuth_deg = 0.0;
  // kAscent: cut the engine when the osculating apoapsis reaches this
  // altitude over the reference radius [km] (guidance/cutoff.h), not when
  // the law's time to go runs out; unset: the law's cut-off.
  std::optional<double> cutoff_apoapsis_km;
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

// Every key of a flight scenario, by section: what parse_scenario asks for
// (it refuses to ask outside it) and docs/scenarios.md documents.
const KeyTable& flight_scenario_keys();

// A scenario file read once: its text parsed into keys (not validated),
// from which scenarios are made with overrides applied in memory (a sweep's
// cases, a solve's trials) without reading the file again.
class ScenarioText {
 public:
  ScenarioText() = default;  // holds no scenario: load() throws std::logic_error
  // Reads and parses the file; throws ConfigError as Ini::parse_file does.
  static ScenarioText read(const std::string& path);
  const std::string& path() const { return path_; }
  // The file's bytes as read.
  const std::string& bytes() const { return *bytes_; }
  // This text with `overrides` ("section.key=value", as --set) applied
  // after those it holds; throws ConfigError for a malformed one.
  ScenarioText with(const std::vector<std::string>& overrides) const;
  // The validated scenario, with `overrides` applied after those it holds.
  Scenario load(const std::vector<std::string>& overrides = {}) const;
  // A key's text as the overrides leave it (not validated), or nullptr.
  const IniValue* value(const std::string& section, const std::string& key) const;

 private:
  std::string path_;
  std::shared_ptr<const std::string> bytes_;
  std::shared_ptr<const Ini> ini_;  // never asked: a copy is parsed
};

// Reads, applies overrides ("section.key=value"), validates.
Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides = {});
Scenario parse_scenario(Ini& ini, const std::string& path);

}  // namespace marsim
