#include "sim/scenario.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>

namespace marsim {
namespace {

class Reader {
 public:
  explicit Reader(Ini& ini) : ini_(ini) {}

  [[noreturn]] void fail(const IniValue& v, const std::string& section, const std::string& key,
                         const std::string& what) const {
    throw ConfigError(v.origin + ": [" + section + "] " + key + ": " + what);
  }

  double number(const IniValue& v, const std::string& s, const std::string& k) const {
    const char* b = v.text.c_str();
    char* e = nullptr;
    errno = 0;
    const double x = std::strtod(b, &e);
    if (v.text.empty() || e == b || *e != '\0' || errno == ERANGE || !std::isfinite(x))
      fail(v, s, k, "'" + v.text + "' is not a number");
    return x;
  }

  double req(const std::string& s, const std::string& k) { return number(ini_.get(s, k), s, k); }
  double opt(const std::string& s, const std::string& k, double def) {
    IniValue* v = ini_.find(s, k);
    return v ? number(*v, s, k) : def;
  }
  std::optional<double> maybe(const std::string& s, const std::string& k) {
    IniValue* v = ini_.find(s, k);
    if (!v) return std::nullopt;
    return number(*v, s, k);
  }
  bool flag(const std::string& s, const std::string& k, bool def) {
    IniValue* v = ini_.find(s, k);
    if (!v) return def;
    if (v->text == "on" || v->text == "true" || v->text == "yes" || v->text == "1") return true;
    if (v->text == "off" || v->text == "false" || v->text == "no" || v->text == "0") return false;
    fail(*v, s, k, "'" + v->text + "' is not on/off");
  }
  // Checks lo <= x <= hi (open bounds when strict).
  void range(double x, const std::string& s, const std::string& k, double lo, double hi,
             bool strict_lo = false, const char* why = nullptr) {
    const bool ok = (strict_lo ? x > lo : x >= lo) && x <= hi;
    if (!ok)
      bad(s, k, why ? why : ("must be in " + std::string(strict_lo ? "(" : "[") + fmt(lo) + ", " +
                             fmt(hi) + "]"));
  }
  [[noreturn]] void bad(const std::string& s, const std::string& k, const std::string& what) {
    IniValue* v = ini_.find(s, k);
    if (v) fail(*v, s, k, v->text + " " + what);
    throw ConfigError(ini_.name() + ": [" + s + "] " + k + ": " + what);
  }
  IniValue* raw_opt(const std::string& s, const std::string& k) { return ini_.find(s, k); }
  IniValue& raw(const std::string& s, const std::string& k) { return ini_.get(s, k); }

 private:
  static std::string fmt(double x) {
    if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", x);
    return buf;
  }
  Ini& ini_;
};

constexpr double kInf = HUGE_VAL;

}  // namespace

Scenario parse_scenario(Ini& ini, const std::string& path) {
  static const std::set<std::string> known{"scenario", "planet", "vehicle", "launch", "burn",
                                           "coast", "target", "integrator", "atmosphere", "reported", "guidance"};
  Reader rd(ini);
  Scenario sc;
  sc.path = path;
  if (IniValue* v = rd.raw_opt("scenario", "problem"); v && v->text != "flight")
    rd.fail(*v, "scenario", "problem", "'" + v->text + "' is not a flight (marsim-solo runs decay and shm)");
  for (const std::string s : {"vehicle", "launch", "burn"})
    if (!ini.has_section(s)) throw ConfigError(path + ": missing required section [" + s + "]");

  if (IniValue* v = rd.raw_opt("scenario", "name")) sc.name = v->text;
  if (sc.name.empty()) sc.name = std::filesystem::path(path).stem().string();

  sc.planet.mu_m3_s2 = rd.opt("planet", "mu_m3_s2", sc.planet.mu_m3_s2);
  rd.range(sc.planet.mu_m3_s2, "planet", "mu_m3_s2", 0, kInf, false, "must be >= 0 (0: no gravity)");
  sc.planet.radius_m = rd.opt("planet", "radius_m", sc.planet.radius_m);
  rd.range(sc.planet.radius_m, "planet", "radius_m", 0, kInf, true);
  sc.planet.omega_rad_s = rd.opt("planet", "omega_rad_s", sc.planet.omega_rad_s);
  rd.range(sc.planet.omega_rad_s, "planet", "omega_rad_s", -1e-2, 1e-2);

  auto& veh = sc.vehicle;
  veh.thrust_N = rd.req("vehicle", "thrust_N");
  rd.range(veh.thrust_N, "vehicle", "thrust_N", 0, kInf, true, "must be > 0");
  veh.isp_s = rd.req("vehicle", "isp_s");
  rd.range(veh.isp_s, "vehicle", "isp_s", 0, kInf, true, "must be > 0");
  // Stages: "stage_propellant_kg = a, b" and "stage_dry_kg = c, d".
  auto list = [&](const std::string& key) {
    std::vector<double> out;
    IniValue* v = rd.raw_opt("vehicle", key);
    if (!v) return out;
    std::stringstream ss(v->text);
    std::string item;
    while (std::getline(ss, item, ',')) {
      IniValue one{item, v->origin, true};
      const auto b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
      one.text = b == std::string::npos ? "" : item.substr(b, e - b + 1);
      const double x = rd.number(one, "vehicle", key);
      if (!(x > 0)) rd.fail(*v, "vehicle", key, "every stage's mass must be > 0");
      out.push_back(x);
    }
    return out;
  };
  const auto stage_prop = list("stage_propellant_kg"), stage_dry = list("stage_dry_kg");
  if (stage_prop.size() != stage_dry.size())
    rd.bad("vehicle", "stage_dry_kg", "must list as many stages as stage_propellant_kg");
  double stacked = 0;
  for (size_t i = 0; i < stage_prop.size(); ++i) {
    sc.stages.push_back({stage_prop[i], stage_dry[i]});
    stacked += stage_prop[i] + stage_dry[i];
  }
  if (!sc.stages.empty() && !rd.raw_opt("vehicle", "mass_kg")) {
    veh.mass_kg = stacked;
  } else {
    veh.mass_kg = rd.req("vehicle", "mass_kg");
    rd.range(veh.mass_kg, "vehicle", "mass_kg", 0, kInf, true, "must be > 0");
    if (!sc.stages.empty() && std::abs(veh.mass_kg - stacked) > 1e-9 * stacked)
      rd.bad("vehicle", "mass_kg", "is not the sum of the stages' masses (" + std::to_string(stacked) + " kg)");
  }
  veh.dry_mass_kg = rd.opt("vehicle", "dry_mass_kg", sc.stages.empty() ? 0.0 : sc.stages.back().dry_kg);
  if (veh.dry_mass_kg < 0 || veh.dry_mass_kg >= veh.mass_kg)
    rd.bad("vehicle", "dry_mass_kg", "must be >= 0 and below mass_kg");
  veh.reference_area_m2 = rd.opt("vehicle", "reference_area_m2", veh.reference_area_m2);
  rd.range(veh.reference_area_m2, "vehicle", "reference_area_m2", 0, kInf, false, "must be >= 0");
  veh.drag = rd.flag("vehicle", "drag", true);

  auto& l = sc.launch;
  l.latitude_deg = rd.req("launch", "latitude_deg");
  rd.range(l.latitude_deg, "launch", "latitude_deg", -90, 90);
  l.longitude_deg = rd.req("launch", "longitude_deg");
  rd.range(l.longitude_deg, "launch", "longitude_deg", -360, 360);
  l.altitude_km = rd.req("launch", "altitude_km");
  rd.range(l.altitude_km, "launch", "altitude_km", -20, 1e5);
  // Guidance first: closed-loop ascent points the thrust in the local
  // vertical frame and may start at rest.
  auto& gd = sc.guidance;
  if (IniValue* v = rd.raw_opt("guidance", "mode")) {
    if (v->text == "fixed") gd.mode = GuidanceMode::kFixed;
    else if (v->text == "profile") gd.mode = GuidanceMode::kProfile;
    else if (v->text == "ascent") gd.mode = GuidanceMode::kAscent;
    else rd.fail(*v, "guidance", "mode", "'" + v->text + "' is not fixed, profile or ascent");
  }
  l.ground_speed_m_s = rd.req("launch", "ground_speed_m_s");
  const IniValue* burn_mode = ini.has("burn", "mode") ? &ini.get("burn", "mode") : nullptr;
  const IniValue* profile_mode = ini.has("guidance", "profile_mode") ? &ini.get("guidance", "profile_mode") : nullptr;
  if (gd.mode == GuidanceMode::kAscent || (burn_mode && burn_mode->text == "attitude") ||
      (profile_mode && profile_mode->text == "attitude"))
    rd.range(l.ground_speed_m_s, "launch", "ground_speed_m_s", 0, 1e5, false, "must be >= 0");
  else
    rd.range(l.ground_speed_m_s, "launch", "ground_speed_m_s", 0, 1e5, true,
             "must be > 0 (the trajectory frame needs a velocity direction)");
  l.flight_path_deg = rd.req("launch", "flight_path_deg");
  rd.range(l.flight_path_deg, "launch", "flight_path_deg", -90, 90);
  l.heading_deg = rd.req("launch", "heading_deg");
  rd.range(l.heading_deg, "launch", "heading_deg", -360, 360);

  sc.burn.duration_s = rd.req("burn", "duration_s");
  rd.range(sc.burn.duration_s, "burn", "duration_s", 0, 1e6, false, "must be >= 0");
  if (IniValue* v = rd.raw_opt("burn", "mode")) {
    if (v->text == "gimbal") sc.burn.mode = ThrustMode::kGimbal;
    else if (v->text == "attitude") sc.burn.mode = ThrustMode::kAttitude;
    else rd.fail(*v, "burn", "mode", "'" + v->text + "' is not gimbal or attitude");
  }
  sc.burn.pitch_deg = rd.opt("burn", "pitch_deg", 90.0);
  rd.range(sc.burn.pitch_deg, "burn", "pitch_deg", -90, 90);
  sc.burn.azimuth_deg = rd.opt("burn", "azimuth_deg", 90.0);
  rd.range(sc.burn.azimuth_deg, "burn", "azimuth_deg", -360, 360);
  sc.burn.eps_deg = rd.opt("burn", "eps_deg", 0.0);
  rd.range(sc.burn.eps_deg, "burn", "eps_deg", -90, 90);
  sc.burn.psi_deg = rd.opt("burn", "psi_deg", 0.0);
  rd.range(sc.burn.psi_deg, "burn", "psi_deg", -180, 180);

  if (IniValue* v = rd.raw_opt("coast", "until")) {
    const std::string& u = v->text;
    if (u == "apoapsis") {
      sc.coast.until = CoastUntil::kApoapsis;
    } else if (u.rfind("duration_s=", 0) == 0) {
      // read below
    } else if (u.rfind("altitude_km=", 0) == 0 || u.rfind("time_s=", 0) == 0) {
      const bool alt = u[0] == 'a';
      IniValue num{u.substr(u.find('=') + 1), v->origin, true};
      const double x = rd.number(num, "coast", "until");
      if (alt) {
        sc.coast.until = CoastUntil::kAltitude;
        sc.coast.altitude_km = x;
      } else {
        if (!(x > 0)) rd.fail(*v, "coast", "until", "time_s must be > 0");
        sc.coast.until = CoastUntil::kTime;
        sc.coast.time_s = x;
      }
    } else {
      rd.fail(*v, "coast", "until",
              "'" + u + "' is not one of apoapsis, altitude_km=<km>, time_s=<s>, duration_s=<s>");
    }
  }
  if (IniValue* v = rd.raw_opt("coast", "until"); v && v->text.rfind("duration_s=", 0) == 0) {
    IniValue num{v->text.substr(v->text.find('=') + 1), v->origin, true};
    const double x = rd.number(num, "coast", "until");
    if (!(x > 0)) rd.fail(*v, "coast", "until", "duration_s must be > 0");
    sc.coast.until = CoastUntil::kDuration;
    sc.coast.duration_s = x;
  }
  sc.coast.max_time_s = rd.opt("coast", "max_time_s", sc.coast.max_time_s);
  rd.range(sc.coast.max_time_s, "coast", "max_time_s", 0, 1e9, true);

  sc.target.apoapsis_km = rd.maybe("target", "apoapsis_km");
  if (sc.target.apoapsis_km) rd.range(*sc.target.apoapsis_km, "target", "apoapsis_km", 0, 1e6, true,
                                      "must be above the surface (> 0 km MOLA)");
  sc.target.inclination_deg = rd.maybe("target", "inclination_deg");
  if (sc.target.inclination_deg)
    rd.range(*sc.target.inclination_deg, "target", "inclination_deg", 0, 180);
  sc.target.plane_change = rd.flag("target", "plane_change", true);

  auto& ig = sc.integrator;
  if (IniValue* v = rd.raw_opt("integrator", "method")) {
    static const std::set<std::string> methods{"tsi", "rkf45", "rkf56", "rkf78",
                                               "dopri87", "rk4", "euler"};
    if (!methods.count(v->text))
      rd.fail(*v, "integrator", "method",
              "'" + v->text + "' is not one of tsi, rkf45, rkf56, rkf78, dopri87, rk4, euler");
    ig.method = v->text;
  }
  ig.tolerance = rd.opt("integrator", "tolerance", ig.tolerance);
  rd.range(ig.tolerance, "integrator", "tolerance", 1e-40, 1e-2, false);
  if (IniValue* v = rd.raw_opt("integrator", "order")) {
    if (v->text == "auto") {
      ig.order = 0;
    } else {
      const double k = rd.number(*v, "integrator", "order");
      if (k != std::floor(k) || k < 2 || k > 60)
        rd.fail(*v, "integrator", "order", "must be 'auto' or a whole number from 2 to 60");
      ig.order = static_cast<int>(k);
    }
  }
  if (IniValue* v = rd.raw_opt("integrator", "step_rule")) {
    if (v->text == "jorba-zou") ig.step_rule = taylor::StepRule::kJorbaZou;
    else if (v->text == "scott-martini") ig.step_rule = taylor::StepRule::kScottMartini;
    else rd.fail(*v, "integrator", "step_rule", "'" + v->text + "' is not jorba-zou or scott-martini");
  }
  if (IniValue* v = rd.raw_opt("integrator", "tsi_engine")) {
    if (v->text == "compiled") ig.tsi_compiled = true;
    else if (v->text == "interpreter") ig.tsi_compiled = false;
    else rd.fail(*v, "integrator", "tsi_engine", "'" + v->text + "' is not compiled or interpreter");
  }
  ig.fixed_step_s = rd.opt("integrator", "fixed_step_s", ig.fixed_step_s);
  rd.range(ig.fixed_step_s, "integrator", "fixed_step_s", 0, 1e6, true);
  if (IniValue* v = rd.raw_opt("integrator", "rk_knots")) {
    if (v->text == "stop") ig.rk_stop_at_knots = true;
    else if (v->text == "predict") ig.rk_stop_at_knots = ig.rk_predict_knots = true;
    else if (v->text == "ignore") ig.rk_stop_at_knots = false;
    else rd.fail(*v, "integrator", "rk_knots", "'" + v->text + "' is not stop, predict or ignore");
  }
  ig.prephase_s = rd.opt("integrator", "prephase_s", ig.prephase_s);
  rd.range(ig.prephase_s, "integrator", "prephase_s", 0, 1e3);

  sc.atmosphere.enabled = rd.flag("atmosphere", "enabled", true);
  if (IniValue* v = rd.raw_opt("atmosphere", "table")) {
    std::stringstream list(v->text);
    std::string item;
    while (std::getline(list, item, ',')) {
      const auto b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
      if (b == std::string::npos) rd.fail(*v, "atmosphere", "table", "an empty file name in the list");
      std::filesystem::path p(item.substr(b, e - b + 1));
      if (p.is_relative()) p = std::filesystem::path(path).parent_path() / p;
      const std::string file = p.lexically_normal().string();
      if (!std::filesystem::exists(file)) rd.fail(*v, "atmosphere", "table", "no such file: " + file);
      sc.atmosphere.tables.push_back(file);
    }
    if (!sc.atmosphere.tables.empty()) sc.atmosphere.table = sc.atmosphere.tables.front();
  }
  if (IniValue* v = rd.raw_opt("atmosphere", "model")) {
    if (v->text != "fit" && v->text != "spline")
      rd.fail(*v, "atmosphere", "model", "'" + v->text + "' is not fit or spline");
    sc.atmosphere.model = v->text;
  }
  sc.atmosphere.temperature_tol_K = rd.opt("atmosphere", "temperature_tol_K", sc.atmosphere.temperature_tol_K);
  rd.range(sc.atmosphere.temperature_tol_K, "atmosphere", "temperature_tol_K", 0, 1e3, true);
  sc.atmosphere.density_tol = rd.opt("atmosphere", "density_tol", sc.atmosphere.density_tol);
  rd.range(sc.atmosphere.density_tol, "atmosphere", "density_tol", 0, 10, true);
  const double stride = rd.opt("atmosphere", "stride", sc.atmosphere.stride);
  if (stride != std::floor(stride) || stride < 1 || stride > 1000)
    rd.bad("atmosphere", "stride", "must be a whole number from 1 to 1000");
  sc.atmosphere.stride = static_cast<int>(stride);
  if (sc.vehicle.drag && sc.atmosphere.enabled && sc.atmosphere.table.empty())
    throw ConfigError(path + ": [atmosphere] table: missing required key (drag is on)");

  if (gd.mode == GuidanceMode::kProfile) {
    IniValue& v = rd.raw("guidance", "profile");
    // "t eps psi; t eps psi; ..." [s, deg, deg]
    std::string text = v.text;
    size_t start = 0;
    while (start <= text.size()) {
      const size_t end = text.find(';', start);
      const std::string item = text.substr(start, end == std::string::npos ? std::string::npos : end - start);
      if (item.find_first_not_of(" \t") != std::string::npos) {
        std::istringstream is(item);
        ProfilePoint p{};
        std::string extra;
        if (!(is >> p.t_s >> p.eps_deg >> p.psi_deg) || (is >> extra))
          rd.fail(v, "guidance", "profile", "'" + item + "' is not 't_s eps_deg psi_deg'");
        if (!gd.profile.empty() && !(p.t_s > gd.profile.back().t_s))
          rd.fail(v, "guidance", "profile", "times must increase (" + std::to_string(p.t_s) +
                                                " s after " + std::to_string(gd.profile.back().t_s) + " s)");
        gd.profile.push_back(p);
      }
      if (end == std::string::npos) break;
      start = end + 1;
    }
    if (gd.profile.empty()) rd.fail(v, "guidance", "profile", "is empty");
    if (IniValue* m = rd.raw_opt("guidance", "profile_mode")) {
      if (m->text == "gimbal") gd.profile_mode = ThrustMode::kGimbal;
      else if (m->text == "attitude") gd.profile_mode = ThrustMode::kAttitude;
      else rd.fail(*m, "guidance", "profile_mode", "'" + m->text + "' is not gimbal or attitude");
    }
  }
  if (gd.mode == GuidanceMode::kAscent) {
    gd.target_altitude_km = rd.req("guidance", "target_altitude_km");
    rd.range(gd.target_altitude_km, "guidance", "target_altitude_km", 0, 1e5, true,
             "must be above the surface (> 0 km)");
    if (gd.target_altitude_km <= sc.launch.altitude_km)
      rd.bad("guidance", "target_altitude_km", "must be above the launch altitude");
    gd.target_radial_speed_m_s = rd.req("guidance", "target_radial_speed_m_s");
    rd.range(gd.target_radial_speed_m_s, "guidance", "target_radial_speed_m_s", -1e4, 1e4);
    gd.target_horizontal_speed_m_s = rd.req("guidance", "target_horizontal_speed_m_s");
    rd.range(gd.target_horizontal_speed_m_s, "guidance", "target_horizontal_speed_m_s", 0, 1e5, true);
    gd.t_go_initial_s = rd.opt("guidance", "t_go_initial_s", gd.t_go_initial_s);
    rd.range(gd.t_go_initial_s, "guidance", "t_go_initial_s", 0, 1e6, true);
    gd.k_b = rd.opt("guidance", "k_b_m_s3", gd.k_b);
    rd.range(gd.k_b, "guidance", "k_b_m_s3", 0, 1e3);
    gd.vertical_rise_s = rd.opt("guidance", "vertical_rise_s", gd.vertical_rise_s);
    rd.range(gd.vertical_rise_s, "guidance", "vertical_rise_s", 0, 1e4);
    gd.vertical_rise_speed_m_s = rd.opt("guidance", "vertical_rise_speed_m_s", gd.vertical_rise_speed_m_s);
    rd.range(gd.vertical_rise_speed_m_s, "guidance", "vertical_rise_speed_m_s", 0, 1e4);
  }
  gd.attitude_dynamics = rd.flag("guidance", "attitude_dynamics", false);
  gd.period_s = rd.opt("guidance", "period_s", gd.period_s);
  rd.range(gd.period_s, "guidance", "period_s", 0, 1e4, true);

  auto& rep = sc.reported;
  if (IniValue* v = rd.raw_opt("reported", "source")) rep.source = v->text;
  rep.propellant_kg = rd.maybe("reported", "propellant_kg");
  rep.burnout_fpa_deg = rd.maybe("reported", "burnout_fpa_deg");
  rep.circularisation_dv_m_s = rd.maybe("reported", "circularisation_dv_m_s");
  rep.ascent_time_s = rd.maybe("reported", "ascent_time_s");
  rep.eps_deg = rd.maybe("reported", "eps_deg");
  rep.psi_deg = rd.maybe("reported", "psi_deg");

  ini.reject_unused(known);
  return sc;
}

Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides) {
  Ini ini = Ini::parse_file(path);
  for (const auto& o : overrides) ini.set(o);
  return parse_scenario(ini, path);
}

}  // namespace marsim
