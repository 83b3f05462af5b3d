#include "study/sweep_file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "sim/scenario/scenario.h"

namespace marsim::study {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::vector<std::string> split_list(const std::string& text, const std::string& where) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    item = trim(item);
    if (item.empty()) throw ConfigError(where + ": empty item in list '" + text + "'");
    out.push_back(item);
  }
  if (out.empty()) throw ConfigError(where + ": empty list");
  return out;
}

double number(const std::string& text, const std::string& where, const std::string& what) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v))
    throw ConfigError(where + ": " + what + ": '" + text + "' is not a number");
  return v;
}

std::string shortest(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.15g", v);  // 0.30000000000000004 -> 0.3
  return buf;
}

struct Line {
  std::string key, value, where;
};

// The scenario's own value of `key` (with the sweep's [set]).
double scenario_value(const SweepSpec& sp, const std::string& key, const std::string& where, const std::string& why) {
  Ini ini = Ini::parse_file(sp.scenario_path);
  for (const auto& o : sp.sets) ini.set(o);
  const IniValue* v = ini.find(key.substr(0, key.find('.')), key.substr(key.find('.') + 1));
  if (!v) throw ConfigError(where + ": " + key + ": " + why + " need the key in the scenario " + sp.scenario_path);
  return number(v->text, v->origin, key);
}

void read_dispersions(const std::vector<Line>& lines, SweepSpec* sp) {
  for (const Line& l : lines) {
    const std::string ctx = l.where + ": [dispersions] " + l.key;
    if (l.key == "samples") {
      const double n = number(l.value, l.where, "[dispersions] samples");
      if (n < 1 || n != std::floor(n) || n > 1e7) throw ConfigError(ctx + ": must be a whole number from 1 to 1e7");
      sp->samples = static_cast<long>(n);
    } else if (l.key == "seed") {
      const double n = number(l.value, l.where, "[dispersions] seed");
      if (n < 0 || n != std::floor(n) || n > 9e15) throw ConfigError(ctx + ": must be a whole number >= 0");
      sp->seed = static_cast<std::uint64_t>(n);
    } else {
      if (l.key.find('.') == std::string::npos) throw ConfigError(ctx + ": expected a scenario key section.key");
      for (const Axis& a : sp->axes)
        if (a.key == l.key) throw ConfigError(ctx + ": also an axis (" + a.origin + "): disperse it or sweep it");
      sp->dispersions.push_back(
          parse_dispersion(l.key, l.value, scenario_value(*sp, l.key, l.where, "dispersions"), l.where));
    }
  }
  if (sp->dispersions.size() > 1000) throw ConfigError(sp->path + ": [dispersions]: at most 1000 keys");
  if (!sp->dispersions.empty() && sp->samples == 0)
    throw ConfigError(sp->path + ": [dispersions] samples: missing required key");
}

}  // namespace

std::vector<std::string> axis_values(const std::string& text, const std::string& where) {
  if (text.find(':') == std::string::npos) return split_list(text, where);
  std::vector<std::string> parts;
  std::stringstream ss(text);
  for (std::string p; std::getline(ss, p, ':');) parts.push_back(trim(p));
  if (parts.size() != 3) throw ConfigError(where + ": a range is 'first:last:step' or 'first:last:N/decade', found '" + text + "'");
  const double a = number(parts[0], where, "range start"), b = number(parts[1], where, "range end");
  std::vector<std::string> out;
  const auto slash = parts[2].find('/');
  if (slash != std::string::npos) {
    if (trim(parts[2].substr(slash + 1)) != "decade")
      throw ConfigError(where + ": logarithmic step is 'N/decade', found '" + parts[2] + "'");
    const double n = number(trim(parts[2].substr(0, slash)), where, "values per decade");
    if (!(a > 0 && b >= a && n >= 1 && n == std::floor(n)))
      throw ConfigError(where + ": logarithmic range needs 0 < first <= last and a whole N >= 1");
    const long count = std::lround(std::floor(std::log10(b / a) * n + 1e-9)) + 1;
    for (long i = 0; i < count; ++i) out.push_back(shortest(a * std::pow(10.0, static_cast<double>(i) / n)));
    return out;
  }
  const double step = number(parts[2], where, "range step");
  if (!(step > 0) || b < a) throw ConfigError(where + ": range needs first <= last and a step > 0");
  const double span = (b - a) / step;
  if (span > 1e6) throw ConfigError(where + ": range has more than a million values");
  const long count = static_cast<long>(std::floor(span + 1e-9)) + 1;
  // Snapped to a billionth of the step: -0.6 + 6 * 0.1 is 0, not 1.1e-16.
  const double q = step * 1e-9;
  for (long i = 0; i < count; ++i) out.push_back(shortest(std::round((a + static_cast<double>(i) * step) / q) * q));
  return out;
}

SweepSpec parse_sweep_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open sweep file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_sweep_string(ss.str(), path);
}

SweepSpec parse_sweep_string(const std::string& text, const std::string& name) {
  std::map<std::string, std::vector<Line>> sections;
  std::stringstream ss(text);
  std::string raw, section;
  int lineno = 0;
  while (std::getline(ss, raw)) {
    ++lineno;
    const std::string where = name + ":" + std::to_string(lineno);
    const auto hash = raw.find_first_of("#;");
    const std::string s = trim(hash == std::string::npos ? raw : raw.substr(0, hash));
    if (s.empty()) continue;
    if (s.front() == '[') {
      if (s.back() != ']') throw ConfigError(where + ": malformed section header '" + s + "'");
      section = trim(s.substr(1, s.size() - 2));
      if (section != "sweep" && section != "axes" && section != "set" && section != "dispersions")
        throw ConfigError(where + ": unknown section [" + section + "] (sweep, set, axes, dispersions)");
      if (sections.count(section)) throw ConfigError(where + ": duplicate section [" + section + "]");
      sections[section];
      continue;
    }
    const auto eq = s.find('=');
    if (eq == std::string::npos) throw ConfigError(where + ": expected 'key = value', found '" + s + "'");
    if (section.empty()) throw ConfigError(where + ": key outside any [section]");
    Line l{trim(s.substr(0, eq)), trim(s.substr(eq + 1)), where};
    if (l.key.empty() || l.value.empty()) throw ConfigError(where + ": empty key or value");
    for (const Line& o : sections[section])
      if (o.key == l.key) throw ConfigError(where + ": [" + section + "] " + l.key + ": duplicate key (first at " + o.where + ")");
    sections[section].push_back(l);
  }
  if (!sections.count("sweep")) throw ConfigError(name + ": no [sweep] section");

  SweepSpec sp;
  sp.path = name;
  bool have_scenario = false;
  std::string solve_key_where;
  for (const Line& l : sections["sweep"]) {
    const std::string ctx = l.where + ": [sweep] " + l.key;
    if (l.key == "scenario") {
      std::filesystem::path p(l.value);
      if (p.is_relative()) p = std::filesystem::path(name).parent_path() / p;
      sp.scenario_path = p.lexically_normal().string();
      if (!std::filesystem::exists(p)) throw ConfigError(ctx + ": no such scenario file " + sp.scenario_path);
      have_scenario = true;
    } else if (l.key == "mode") {
      if (l.value == "fixed") sp.mode = SweepMode::kFixed;
      else if (l.value == "solve") sp.mode = SweepMode::kSolve;
      else throw ConfigError(ctx + ": '" + l.value + "' is not one of fixed, solve");
    } else if (l.key == "solve_key") {
      if (l.value.find('.') == std::string::npos) throw ConfigError(ctx + ": expected section.key");
      sp.solve_key = l.value;
      solve_key_where = l.where;
    } else if (l.key == "target_apoapsis_km") {
      sp.target_apoapsis_km = number(l.value, l.where, "[sweep] target_apoapsis_km");
      if (!(sp.target_apoapsis_km > 0)) throw ConfigError(ctx + ": must be above the surface (> 0 km MOLA)");
    } else if (l.key == "methods") {
      static const std::set<std::string> known{"tsi", "rkf45", "rkf56", "rkf78", "dopri87", "rk4", "euler"};
      sp.methods = split_list(l.value, l.where);
      for (const auto& m : sp.methods)
        if (!known.count(m)) throw ConfigError(ctx + ": unknown method '" + m + "' (tsi, rkf45, rkf56, rkf78, dopri87, rk4, euler)");
    } else if (l.key == "tolerances") {
      sp.tolerances = axis_values(l.value, l.where);
      for (const auto& t : sp.tolerances)
        if (!(number(t, l.where, "[sweep] tolerances") > 0)) throw ConfigError(ctx + ": tolerances must be > 0");
    } else if (l.key == "hold") {
      if (l.value != "propellant") throw ConfigError(ctx + ": '" + l.value + "' is not propellant (the one quantity a sweep holds)");
      sp.hold_propellant = true;
    } else if (l.key == "heading") {
      if (l.value != "inclination") throw ConfigError(ctx + ": '" + l.value + "' is not inclination (the one rule the heading follows)");
      sp.heading_from_inclination = true;
    } else if (l.key == "reference") {
      if (l.value != "on" && l.value != "off") throw ConfigError(ctx + ": '" + l.value + "' is not one of on, off");
      sp.reference = l.value == "on";
    } else if (l.key == "reference_tolerance") {
      sp.reference_tolerance = number(l.value, l.where, "[sweep] reference_tolerance");
      if (!(sp.reference_tolerance > 0)) throw ConfigError(ctx + ": must be > 0");
    } else if (l.key == "case_wall_limit_s") {
      sp.case_wall_limit_s = number(l.value, l.where, "[sweep] case_wall_limit_s");
      if (!(sp.case_wall_limit_s >= 0)) throw ConfigError(ctx + ": must be >= 0 (0: none)");
    } else {
      throw ConfigError(ctx + ": unknown key (scenario, mode, solve_key, target_apoapsis_km, methods, tolerances, "
                        "reference, reference_tolerance, case_wall_limit_s, hold, heading)");
    }
  }
  if (!have_scenario) throw ConfigError(name + ": [sweep] scenario: missing required key");
  for (const Line& l : sections["set"]) sp.sets.push_back(l.key + "=" + l.value);
  for (const Line& l : sections["axes"]) {
    if (l.key.find('.') == std::string::npos || l.key.front() == '.' || l.key.back() == '.')
      throw ConfigError(l.where + ": [axes] " + l.key + ": expected a scenario key section.key");
    if (l.value.front() != '*') {
      sp.axes.push_back(Axis{l.key, axis_values(l.value, l.where), l.where});
      continue;
    }
    // "*f1, f2" or "*a:b:step": factors of the scenario's own value.
    const double x0 = scenario_value(sp, l.key, l.where, "[axes] factors (*)");
    Axis a{l.key, {}, l.where};
    for (const auto& f : axis_values(trim(l.value.substr(1)), l.where))
      a.values.push_back(shortest(x0 * number(f, l.where, "factor")));
    sp.axes.push_back(a);
  }
  read_dispersions(sections["dispersions"], &sp);
  // A solve starts from the scenario's value of its key (burn.eps_deg has
  // a default); an axis may give it instead.
  if (sp.mode == SweepMode::kSolve && sp.solve_key != "burn.eps_deg" &&
      std::none_of(sp.axes.begin(), sp.axes.end(), [&](const Axis& a) { return a.key == sp.solve_key; }))
    scenario_value(sp, sp.solve_key, solve_key_where, "[sweep] solve_key: a solve starts from its value and would");
  if (sp.hold_propellant) {
    const Scenario base = load_scenario(sp.scenario_path, sp.sets);
    sp.held_propellant_kg = base.burn.duration_s * base.vehicle.mass_flow_kg_s();
  }
  return sp;
}

namespace {

std::vector<std::string> thinned(const std::vector<std::string>& v, int n) {
  if (n <= 0 || static_cast<int>(v.size()) <= n) return v;
  std::vector<std::string> out;
  if (n == 1) return {v.front()};
  const std::size_t last = v.size() - 1;
  for (int k = 0; k < n; ++k) out.push_back(v[(last * static_cast<std::size_t>(k) + (n - 1) / 2) / (n - 1)]);
  return out;
}

}  // namespace

void thin(SweepSpec* sp, int n) {
  for (Axis& a : sp->axes) a.values = thinned(a.values, n);
  sp->tolerances = thinned(sp->tolerances, n);
  if (n > 0 && sp->samples > n) sp->samples = n;
}

}  // namespace marsim::study
