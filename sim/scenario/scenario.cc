#include "sim/scenario/scenario.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>

#include "sim/constants/constants.h"
#include "sim/isa/isa.h"
#include "sim/propagators/methods.h"
#include "sim/scenario/data_path.h"
#include "sim/scenario/section_reader.h"

namespace marsim {
namespace {

// A number as messages show it ("%g").
std::string g(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", x);
  return b;
}

Planet read_planet(Ini& ini) {
  SectionReader rd(ini, "planet");
  Planet p;
  // Bounds: the Sun's mu is 1.3e20 m^3/s^2 and its radius 7e8 m.
  p.mu_m3_s2 = rd.number("mu_m3_s2", p.mu_m3_s2, {0, 1e21, false, "0: no gravity"});
  p.radius_m = rd.number("radius_m", p.radius_m, {1e3, 1e9});
  p.omega_rad_s = rd.number("omega_rad_s", p.omega_rad_s, {-1e-2, 1e-2});
  return p;
}

// Stages: "stage_propellant_kg = a, b" and "stage_dry_kg = c, d".
std::vector<double> stage_masses(SectionReader& rd, const std::string& key) {
  std::vector<double> out;
  for (const std::string& item : rd.list(key)) {
    const double x = rd.parse_number(*rd.raw(key), key, &item);
    if (!(x > 0 && x <= 1e10)) rd.fail(*rd.raw(key), key, "every stage's mass must be > 0 and at most 1e10");
    out.push_back(x);
  }
  return out;
}

void read_vehicle(Ini& ini, Scenario& sc) {
  SectionReader rd(ini, "vehicle");
  auto& veh = sc.vehicle;
  // Bounds far beyond any engine (the F-1 gave 6.8e6 N; ion engines
  // reach 1e4 s), so that no product of them overflows.
  veh.thrust_N = rd.required("thrust_N", {0, 1e10, true});
  veh.isp_s = rd.required("isp_s", {0, 1e5, true});
  const auto stage_prop = stage_masses(rd, "stage_propellant_kg"), stage_dry = stage_masses(rd, "stage_dry_kg");
  if (stage_prop.size() != stage_dry.size()) rd.bad("stage_dry_kg", "must list as many stages as stage_propellant_kg");
  double stacked = 0;
  for (size_t i = 0; i < stage_prop.size(); ++i) {
    sc.stages.push_back({stage_prop[i], stage_dry[i]});
    stacked += stage_prop[i] + stage_dry[i];
  }
  if (!sc.stages.empty() && !rd.has("mass_kg")) {
    veh.mass_kg = stacked;
  } else {
    veh.mass_kg = rd.required("mass_kg", {0, 1e10, true});
    if (!sc.stages.empty() && std::abs(veh.mass_kg - stacked) > 1e-9 * stacked)
      rd.bad("mass_kg", "is not the sum of the stages' masses (" + std::to_string(stacked) + " kg)");
  }
  veh.dry_mass_kg = rd.number("dry_mass_kg", sc.stages.empty() ? 0.0 : sc.stages.back().dry_kg);
  if (veh.dry_mass_kg < 0 || veh.dry_mass_kg >= veh.mass_kg) rd.bad("dry_mass_kg", "must be >= 0 and below mass_kg");
  veh.reference_area_m2 = rd.number("reference_area_m2", veh.reference_area_m2, {0, 1e4});
  veh.drag = rd.flag("drag", true);
}

// The launch site; the ground speed's lower bound depends on the thrust
// direction mode and is checked in validate().
LaunchSite read_launch(Ini& ini) {
  SectionReader rd(ini, "launch");
  LaunchSite l;
  l.latitude_deg = rd.required("latitude_deg", {-90, 90});
  l.longitude_deg = rd.required("longitude_deg", {-360, 360});
  l.altitude_km = rd.required("altitude_km", {-20, 1e5});
  l.ground_speed_m_s = rd.required("ground_speed_m_s");
  l.flight_path_deg = rd.required("flight_path_deg", {-90, 90});
  l.heading_deg = rd.required("heading_deg", {-360, 360});
  return l;
}

BurnSpec read_burn(Ini& ini) {
  SectionReader rd(ini, "burn");
  BurnSpec b;
  b.duration_s = rd.required("duration_s", {0, 1e6});
  b.mode = rd.choice("mode", ThrustMode::kGimbal, {{"gimbal", ThrustMode::kGimbal}, {"attitude", ThrustMode::kAttitude}});
  b.pitch_deg = rd.number("pitch_deg", 90.0, {-90, 90});
  b.azimuth_deg = rd.number("azimuth_deg", 90.0, {-360, 360});
  b.eps_deg = rd.number("eps_deg", 0.0, {-90, 90});
  b.psi_deg = rd.number("psi_deg", 0.0, {-180, 180});
  return b;
}

// until = apoapsis | impact | altitude_km=<km> | time_s=<s> | duration_s=<s>
CoastSpec read_coast(Ini& ini) {
  SectionReader rd(ini, "coast");
  CoastSpec c;
  if (IniValue* v = rd.raw("until")) {
    const std::string& u = v->text;
    const auto eq = u.find('=');
    const std::string kind = u.substr(0, eq), value = eq == std::string::npos ? "" : u.substr(eq + 1);
    if (u == "apoapsis") {
      c.until = CoastUntil::kApoapsis;
    } else if (u == "impact") {  // a ballistic flight: coming down is the plan
      c.until = CoastUntil::kImpact;
    } else if (eq != std::string::npos && (kind == "altitude_km" || kind == "time_s" || kind == "duration_s")) {
      const double x = rd.parse_number(*v, "until", &value);
      if (kind == "altitude_km") {
        // The launch altitude's range: a stop no flight reaches is refused,
        // not turned silently into the time limit.
        if (!(x >= -20 && x <= 1e5)) rd.fail(*v, "until", "altitude_km must be in [-20, 1e5] km");
        c.until = CoastUntil::kAltitude;
        c.altitude_km = x;
      } else if (!(x > 0)) {
        rd.fail(*v, "until", kind + " must be > 0");
      } else if (kind == "time_s") {
        c.until = CoastUntil::kTime;
        c.time_s = x;
      } else {
        c.until = CoastUntil::kDuration;
        c.duration_s = x;
      }
    } else {
      rd.fail(*v, "until", in_quotes(u) + " is not one of apoapsis, impact, altitude_km=<km>, time_s=<s>, duration_s=<s>");
    }
  }
  c.max_time_s = rd.number("max_time_s", c.max_time_s, {0, 1e9, true});
  // A coast end after the give-up time is never reached.
  const double end_s = c.until == CoastUntil::kTime ? c.time_s : c.until == CoastUntil::kDuration ? c.duration_s : 0;
  if (end_s >= c.max_time_s)
    rd.fail(*rd.raw("until"), "until", "ends at or after max_time_s (" + g(c.max_time_s) +
                                           " s), where the coast gives up: raise max_time_s");
  return c;
}

TargetSpec read_target(Ini& ini) {
  SectionReader rd(ini, "target");
  TargetSpec t;
  t.apoapsis_km = rd.maybe("apoapsis_km", {0, 1e6, true, "above the surface, km MOLA"});
  t.inclination_deg = rd.maybe("inclination_deg", {0, 180});
  t.plane_change = rd.flag("plane_change", true);
  return t;
}

IntegratorSpec read_integrator(Ini& ini) {
  SectionReader rd(ini, "integrator");
  IntegratorSpec ig;
  ig.method = rd.name_of("method", ig.method, kMethods, [](const MethodInfo& m) { return m.name; });
  ig.tolerance = rd.number("tolerance", ig.tolerance, {1e-40, 1e-2});
  if (IniValue* v = rd.raw("order"); v && v->text != "auto") {
    const double k = rd.parse_number(*v, "order");
    if (k != std::floor(k) || k < 2 || k > 60) rd.fail(*v, "order", "must be 'auto' or a whole number from 2 to 60");
    ig.order = static_cast<int>(k);
    // The step control's error estimate at order p is its last two
    // coefficients, so a step is about tol^(1/(p-1)) of the problem's time
    // scale (order 2: tol itself, and order 3 at 1e-12 a millionth): below
    // the order where that is 1e-4 a flight takes 1e7 steps and more
    // (docs/model.md, "Validation rules").
    const int lowest = std::max(2, 1 + static_cast<int>(std::ceil(-std::log10(ig.tolerance) / 4 - 1e-9)));
    if (ig.method == "tsi" && ig.order < lowest)
      rd.fail(*v, "order", std::to_string(ig.order) + " at tolerance " + g(ig.tolerance) + " steps by about tolerance^(1/(order-1)) = " +
                               g(std::pow(ig.tolerance, 1.0 / (ig.order - 1))) + " of the flight's time scale: the lowest order "
                               "that works is " + std::to_string(lowest) + " (or 'auto')");
  }
  ig.step_rule = rd.choice("step_rule", ig.step_rule,
                           {{"jorba-zou", taylor::StepRule::kJorbaZou}, {"scott-martini", taylor::StepRule::kScottMartini}});
  ig.tsi_compiled = rd.choice("tsi_engine", ig.tsi_compiled, {{"compiled", true}, {"interpreter", false}});
  ig.fixed_step_s = rd.number("fixed_step_s", ig.fixed_step_s, {0, 1e6, true});
  // auto, or an ISA this build compiled and this CPU runs (sim/isa/isa.h).
  if (IniValue* v = rd.raw("isa")) {
    try {
      isa::resolve(v->text);
    } catch (const std::invalid_argument& e) {
      rd.fail(*v, "isa", e.what());
    }
    ig.isa = v->text;
  }
  // stop: end steps on knots found after the crossing; predict: also cut
  // steps to end on the predicted knot; ignore: step through them.
  enum class Knots { kStop, kPredict, kIgnore };
  const Knots knots = rd.choice("rk_knots", ig.rk_stop_at_knots ? Knots::kStop : Knots::kIgnore,
                                {{"stop", Knots::kStop}, {"predict", Knots::kPredict}, {"ignore", Knots::kIgnore}});
  ig.rk_stop_at_knots = knots != Knots::kIgnore;
  ig.rk_predict_knots = knots == Knots::kPredict;
  ig.prephase_s = rd.number("prephase_s", ig.prephase_s, {0, 1e3});
  // Caps that end a flight that would not end (docs/model.md, Phases).
  const double max_steps = rd.number("max_steps", static_cast<double>(ig.max_steps), {1, 1e12});
  if (max_steps != std::floor(max_steps)) rd.fail(*rd.raw("max_steps"), "max_steps", "must be a whole number");
  ig.max_steps = static_cast<long>(max_steps);
  ig.max_wall_s = rd.number("max_wall_s", ig.max_wall_s, {0, 1e7, true});
  return ig;
}

// Table paths resolve beside the scenario, then in the data folders (data_path.h).
AtmosphereSpec read_atmosphere(Ini& ini, const std::string& scenario_path) {
  SectionReader rd(ini, "atmosphere");
  AtmosphereSpec a;
  a.enabled = rd.flag("enabled", true);
  for (const std::string& item : rd.list("table")) {
    std::vector<std::string> tried;
    const auto file = resolve_data_path(item, scenario_path, &tried);
    if (!file) {
      std::error_code ec;
      const std::filesystem::path beside = std::filesystem::path(item).is_absolute()
                                               ? std::filesystem::path(item)
                                               : std::filesystem::path(scenario_path).parent_path() / item;
      if (std::filesystem::is_directory(beside, ec))
        rd.fail(*rd.raw("table"), "table", "not a regular file: " + excerpt(beside.lexically_normal().string()));
      std::string where;
      for (const auto& t : tried) where += (where.empty() ? "" : ", ") + excerpt(t);
      rd.fail(*rd.raw("table"), "table", "no such file: " + excerpt(item) + " (looked for " + where + ")");
    }
    a.tables.push_back(*file);
  }
  if (!a.tables.empty()) a.table = a.tables.front();
  a.model = rd.choice<std::string>("model", a.model, {{"fit", "fit"}, {"spline", "spline"}});
  a.temperature_tol_K = rd.number("temperature_tol_K", a.temperature_tol_K, {0, 1e3, true});
  a.density_tol = rd.number("density_tol", a.density_tol, {0, 10, true});
  a.stride = rd.whole("stride", a.stride, 1, 1000);
  // Monte Carlo: the table's density dispersed by its own sigD (atmosphere/dispersion.h).
  a.density_dispersion = rd.number("density_dispersion", a.density_dispersion, {0, 10});
  a.density_correlation_km = rd.number("density_correlation_km", a.density_correlation_km, {0.1, 1e4});
  a.density_seed = rd.whole("density_seed", a.density_seed, 0, 2147483647);
  a.above_table_is_error = rd.choice<bool>("above_table", false, {{"warn", false}, {"error", true}});
  return a;
}

// profile = t_s angle angle; t_s angle angle; ... [s, deg, deg], the
// angles in the ranges of [burn]: eps_deg, psi_deg (gimbal) or pitch_deg,
// azimuth_deg (attitude).
std::vector<ProfilePoint> read_profile(SectionReader& rd, ThrustMode mode) {
  IniValue& v = rd.raw_required("profile");
  const bool gimbal = mode == ThrustMode::kGimbal;
  const char* names[] = {"t_s", gimbal ? "eps_deg" : "pitch_deg", gimbal ? "psi_deg" : "azimuth_deg"};
  const double lo[] = {0, -90, gimbal ? -180.0 : -360.0}, hi[] = {1e6, 90, gimbal ? 180.0 : 360.0};
  std::vector<ProfilePoint> out;
  std::stringstream items(v.text);
  std::string item;
  while (std::getline(items, item, ';')) {
    if (item.find_first_not_of(" \t") == std::string::npos) continue;
    std::istringstream is(item);
    std::string field[3], extra;
    if (!(is >> field[0] >> field[1] >> field[2]) || (is >> extra))
      rd.fail(v, "profile", in_quotes(item) + " is not 't_s elevation_deg azimuth_deg'");
    double x[3];
    for (int k = 0; k < 3; ++k) {
      x[k] = rd.parse_number(v, "profile", &field[k]);
      if (!(x[k] >= lo[k] && x[k] <= hi[k]))
        rd.fail(v, "profile", "row " + in_quotes(item) + ": " + names[k] + " " + excerpt(field[k]) + " must be in [" +
                                  g(lo[k]) + ", " + g(hi[k]) + "]");
    }
    const ProfilePoint p{x[0], x[1], x[2]};
    if (!out.empty() && !(p.t_s > out.back().t_s))
      rd.fail(v, "profile", "times must increase (" + std::to_string(p.t_s) + " s after " +
                                std::to_string(out.back().t_s) + " s)");
    out.push_back(p);
  }
  if (out.empty()) rd.fail(v, "profile", "is empty");
  return out;
}

GuidanceSpec read_guidance(Ini& ini) {
  SectionReader rd(ini, "guidance");
  GuidanceSpec g;
  g.mode = rd.choice("mode", g.mode,
                     {{"fixed", GuidanceMode::kFixed}, {"profile", GuidanceMode::kProfile}, {"ascent", GuidanceMode::kAscent}});
  if (g.mode == GuidanceMode::kProfile) {
    g.profile_mode = rd.choice("profile_mode", g.profile_mode,
                               {{"gimbal", ThrustMode::kGimbal}, {"attitude", ThrustMode::kAttitude}});
    g.profile = read_profile(rd, g.profile_mode);
  }
  if (g.mode == GuidanceMode::kAscent) {
    g.target_altitude_km = rd.required("target_altitude_km", {0, 1e5, true, "above the surface, km"});
    g.target_radial_speed_m_s = rd.required("target_radial_speed_m_s", {-1e4, 1e4});
    g.target_horizontal_speed_m_s = rd.required("target_horizontal_speed_m_s", {0, 1e5, true});
    g.t_go_initial_s = rd.number("t_go_initial_s", g.t_go_initial_s, {0, 1e6, true});
    g.k_b_m_s3 = rd.number("k_b_m_s3", g.k_b_m_s3, {0, 1e3});
    g.vertical_rise_s = rd.number("vertical_rise_s", g.vertical_rise_s, {0, 1e4});
    g.vertical_rise_speed_m_s = rd.number("vertical_rise_speed_m_s", g.vertical_rise_speed_m_s, {0, 1e4});
    g.pointing_error_pitch_deg = rd.number("pointing_error_pitch_deg", 0.0, {-10, 10});
    g.pointing_error_azimuth_deg = rd.number("pointing_error_azimuth_deg", 0.0, {-10, 10});
    g.cutoff_apoapsis_km = rd.maybe("cutoff_apoapsis_km", {0, 1e6, true, "must be above the surface (> 0 km)"});
  }
  g.attitude_dynamics = rd.flag("attitude_dynamics", false);
  // At least 0.01 s: a poll of 1e-9 s made a flight of 1e11 frames (it
  // never ended); staged vehicles fly in frames of this period too.
  g.period_s = rd.number("period_s", g.period_s, {0.01, 1e4, false, "s between polls"});
  return g;
}

ReportedFigures read_reported(Ini& ini) {
  SectionReader rd(ini, "reported");
  ReportedFigures r;
  if (IniValue* v = rd.raw("source")) r.source = v->text;
  r.propellant_kg = rd.maybe("propellant_kg");
  r.burnout_fpa_deg = rd.maybe("burnout_fpa_deg");
  r.circularisation_dv_m_s = rd.maybe("circularisation_dv_m_s");
  r.ascent_time_s = rd.maybe("ascent_time_s");
  r.eps_deg = rd.maybe("eps_deg");
  r.psi_deg = rd.maybe("psi_deg");
  return r;
}

// The burn asks for no more propellant than exists (docs/model.md,
// "Validation rules"): the mass flow times duration_s, against mass_kg -
// dry_mass_kg. With stages, or under closed-loop guidance, duration_s is an
// upper bound and exhaustion a cut-off by design; in fixed and profile
// guidance it is the cut-off and may not outlast the propellant by more than
// a rounding tolerance (1e-4 relative: figures of five digits). In every mode the mass may not reach
// zero (dry mass 0), and the thrust acceleration at burn-out stays below 1e5
// m/s^2 (1e4 g; with stages, on the last stage's dry mass).
void validate_propellant(Ini& ini, const Scenario& sc) {
  SectionReader burn(ini, "burn");
  const Vehicle& veh = sc.vehicle;
  const double mdot = veh.mass_flow_kg_s();
  const double needed_kg = sc.burn.duration_s * mdot;
  const double dry_kg = sc.stages.empty() ? veh.dry_mass_kg : sc.stages.back().dry_kg;
  const double available_kg = veh.mass_kg - dry_kg;
  const std::string asks = "s at " + g(mdot) + " kg/s burns " + g(needed_kg) + " kg";
  if (dry_kg <= 0 && needed_kg >= veh.mass_kg)
    burn.bad("duration_s", asks + ", the whole vehicle's " + g(veh.mass_kg) +
                               " kg (dry_mass_kg is 0: the mass would reach zero)");
  const bool upper_bound = !sc.stages.empty() || sc.guidance.mode == GuidanceMode::kAscent;
  if (!upper_bound && needed_kg > available_kg * (1 + 1e-4))
    burn.bad("duration_s", asks + ", more than the " + g(available_kg) + " kg of propellant (mass_kg - dry_mass_kg)");
  // With stages the lightest the vehicle gets is the last stage's dry mass.
  const double end_kg = sc.stages.empty() ? std::max(dry_kg, veh.mass_kg - needed_kg) : dry_kg;
  if (sc.burn.duration_s > 0 && veh.thrust_N / end_kg > 1e5)
    SectionReader(ini, "vehicle").bad("thrust_N", "N on the " + g(end_kg) + " kg left at burn-out is " +
                                                      g(veh.thrust_N / end_kg) + " m/s^2, above 1e5 m/s^2 (1e4 g)");
}

// What no single section can check.
void validate(Ini& ini, const Scenario& sc) {
  // The trajectory frame of gimbal angles needs a velocity direction; an
  // attitude-steered launch (closed-loop ascent included) may start at rest.
  SectionReader launch(ini, "launch");
  const bool attitude = sc.guidance.mode == GuidanceMode::kAscent || sc.burn.mode == ThrustMode::kAttitude ||
                        (sc.guidance.mode == GuidanceMode::kProfile && sc.guidance.profile_mode == ThrustMode::kAttitude);
  if (attitude)
    launch.check(sc.launch.ground_speed_m_s, "ground_speed_m_s", {0, 1e5});
  else
    launch.check(sc.launch.ground_speed_m_s, "ground_speed_m_s",
                 {0, 1e5, true, "gimbal angles need a velocity direction"});
  if (sc.guidance.mode == GuidanceMode::kAscent && sc.guidance.target_altitude_km <= sc.launch.altitude_km)
    SectionReader(ini, "guidance").bad("target_altitude_km", "must be above the launch altitude");
  if (sc.launch.altitude_km * 1e3 < -0.5 * sc.planet.radius_m)
    launch.bad("altitude_km", "is more than half the planet's radius below its surface");
  validate_propellant(ini, sc);
  // Closed-loop ascent flies into the target plane at once: its
  // inclination must pass over the launch site, |cos i| <= cos(latitude)
  // (the same test as guidance's target_plane_normal).
  if (sc.guidance.mode == GuidanceMode::kAscent && sc.target.inclination_deg) {
    const double b = std::cos(*sc.target.inclination_deg * kDegToRad) / std::cos(sc.launch.latitude_deg * kDegToRad);
    if (std::abs(b) > 1.0)
      SectionReader(ini, "target").bad("inclination_deg", "deg cannot be reached from latitude " +
                                                            g(sc.launch.latitude_deg) + " deg (the plane must pass over the launch site: " +
                                                            "|latitude| <= inclination <= 180 - |latitude|)");
  }
  if (sc.vehicle.drag && sc.atmosphere.enabled && sc.atmosphere.table.empty()) {
    // The [atmosphere] header's line, or else the drag key's, or the file.
    const IniValue* drag = ini.find("vehicle", "drag");
    const std::string where = ini.has_section("atmosphere") || !drag ? ini.where("atmosphere") : drag->origin;
    throw ConfigError(where + ": [atmosphere] table: missing required key (drag is on)");
  }
}

}  // namespace

const KeyTable& flight_scenario_keys() {
  static const KeyTable table{
      {"scenario", {"name", "problem"}},
      {"planet", {"mu_m3_s2", "radius_m", "omega_rad_s"}},
      {"vehicle", {"thrust_N", "isp_s", "mass_kg", "dry_mass_kg", "stage_propellant_kg", "stage_dry_kg",
                   "reference_area_m2", "drag"}},
      {"launch", {"latitude_deg", "longitude_deg", "altitude_km", "ground_speed_m_s", "flight_path_deg", "heading_deg"}},
      {"burn", {"duration_s", "mode", "eps_deg", "psi_deg", "pitch_deg", "azimuth_deg"}},
      {"coast", {"until", "max_time_s"}},
      {"target", {"apoapsis_km", "inclination_deg", "plane_change"}},
      {"integrator", {"method", "tolerance", "order", "step_rule", "tsi_engine", "fixed_step_s", "rk_knots",
                      "isa", "prephase_s", "max_steps", "max_wall_s"}},
      {"atmosphere", {"enabled", "table", "model", "temperature_tol_K", "density_tol", "stride",
                      "density_dispersion", "density_correlation_km", "density_seed", "above_table"}},
      {"guidance", {"mode", "period_s", "attitude_dynamics", "profile", "profile_mode", "target_altitude_km",
                    "target_radial_speed_m_s", "target_horizontal_speed_m_s", "t_go_initial_s", "k_b_m_s3",
                    "vertical_rise_s", "vertical_rise_speed_m_s", "pointing_error_pitch_deg",
                    "pointing_error_azimuth_deg", "cutoff_apoapsis_km"}},
      {"reported", {"source", "propellant_kg", "burnout_fpa_deg", "circularisation_dv_m_s", "ascent_time_s",
                    "eps_deg", "psi_deg"}},
  };
  return table;
}

Scenario parse_scenario(Ini& ini, const std::string& path) {
  std::set<std::string> known;
  for (const auto& [section, keys] : flight_scenario_keys()) known.insert(section);
  Scenario sc;
  sc.path = path;
  SectionReader head(ini, "scenario");
  if (IniValue* v = head.raw("problem"); v && v->text != "flight")
    head.fail(*v, "problem", in_quotes(v->text) + " is not a flight (marsim-solo runs decay and shm)");
  for (const std::string s : {"vehicle", "launch", "burn"})
    if (!ini.has_section(s)) throw ConfigError(path + ": missing required section [" + s + "]");
  if (IniValue* v = head.raw("name")) sc.name = v->text;
  if (sc.name.empty()) sc.name = std::filesystem::path(path).stem().string();

  sc.planet = read_planet(ini);
  read_vehicle(ini, sc);
  sc.launch = read_launch(ini);
  sc.burn = read_burn(ini);
  sc.coast = read_coast(ini);
  sc.target = read_target(ini);
  sc.integrator = read_integrator(ini);
  sc.atmosphere = read_atmosphere(ini, path);
  sc.guidance = read_guidance(ini);
  sc.reported = read_reported(ini);
  validate(ini, sc);
  ini.reject_unused(known);
  ini.check_asked_within(flight_scenario_keys());
  return sc;
}

ScenarioText ScenarioText::read(const std::string& path) {
  std::optional<std::string> text = read_file_bytes(path);
  if (!text) throw ConfigError(path + ": cannot open scenario file");
  ScenarioText t;
  t.path_ = path;
  t.bytes_ = std::make_shared<const std::string>(std::move(*text));
  t.ini_ = std::make_shared<const Ini>(Ini::parse_string(*t.bytes_, path));
  return t;
}

ScenarioText ScenarioText::with(const std::vector<std::string>& overrides) const {
  if (!ini_) throw std::logic_error("ScenarioText::with: no scenario read");
  if (overrides.empty()) return *this;
  Ini ini = *ini_;
  for (const auto& o : overrides) ini.set(o);
  ScenarioText t = *this;
  t.ini_ = std::make_shared<const Ini>(std::move(ini));
  return t;
}

Scenario ScenarioText::load(const std::vector<std::string>& overrides) const {
  if (!ini_) throw std::logic_error("ScenarioText::load: no scenario read");
  Ini ini = *ini_;
  for (const auto& o : overrides) ini.set(o);
  return parse_scenario(ini, path_);
}

const IniValue* ScenarioText::value(const std::string& section, const std::string& key) const {
  return ini_ ? ini_->peek(section, key) : nullptr;
}

Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides) {
  return ScenarioText::read(path).load(overrides);
}

}  // namespace marsim
