#include "study/sweep_file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>

#include "sim/propagators/methods.h"
#include "sim/scenario/scenario.h"
#include "sim/text/number_text.h"
#include "study/inputs.h"
#include "study/nominal.h"

namespace marsim::study {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

namespace {

std::vector<std::string> split_list(const std::string& text, const std::string& where) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    item = trim(item);
    if (item.empty()) throw ConfigError(where + ": empty item in list '" + excerpt(text) + "'");
    out.push_back(item);
  }
  if (out.empty()) throw ConfigError(where + ": empty list");
  return out;
}

double number(const std::string& text, const std::string& where, const std::string& what) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v))
    throw ConfigError(where + ": " + what + ": '" + excerpt(text) + "' is not a number");
  return v;
}

std::string shortest(double v) {
  return significant_text(v, 15);  // %.15g's digits: 0.30000000000000004 -> 0.3
}

struct Line {
  std::string key, value, where;
};

// The scenario's own value of `key` (with the sweep's [set]).
double scenario_value(const SweepSpec& sp, const std::string& key, const std::string& where, const std::string& why) {
  const ScenarioText text = sp.scenario.with(sp.sets);
  const IniValue* v = text.value(key.substr(0, key.find('.')), key.substr(key.find('.') + 1));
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
  if (sp->dispersions.size() > 1000) throw ConfigError(origin_of(*sp, "[dispersions]") + ": [dispersions]: at most 1000 keys");
  if (!sp->dispersions.empty() && sp->samples == 0)
    throw ConfigError(origin_of(*sp, "[dispersions]") + ": [dispersions] samples: missing required key");
}

}  // namespace

namespace {

// A range's parts: "first:last:step" or "first:last:N/decade".
struct Range {
  double first = 0, last = 0, step = 0, per_decade = 0;  // per_decade > 0: logarithmic
  long count = 0;
};

std::string too_many(const std::string& where, double count) {
  char b[160];
  std::snprintf(b, sizeof b, ": the axis has %.4g values, more than the %ld an axis may have", count, kMaxAxisValues);
  return where + b;
}

Range parse_range(const std::string& text, const std::string& where) {
  std::vector<std::string> parts;
  std::stringstream ss(text);
  for (std::string p; std::getline(ss, p, ':');) parts.push_back(trim(p));
  if (parts.size() != 3) throw ConfigError(where + ": a range is 'first:last:step' or 'first:last:N/decade', found '" + excerpt(text) + "'");
  Range r;
  r.first = number(parts[0], where, "range start");
  r.last = number(parts[1], where, "range end");
  double count = 0;
  const auto slash = parts[2].find('/');
  if (slash != std::string::npos) {
    if (trim(parts[2].substr(slash + 1)) != "decade")
      throw ConfigError(where + ": logarithmic step is 'N/decade', found '" + excerpt(parts[2]) + "'");
    r.per_decade = number(trim(parts[2].substr(0, slash)), where, "values per decade");
    if (!(r.first > 0 && r.last >= r.first && r.per_decade >= 1 && r.per_decade == std::floor(r.per_decade)))
      throw ConfigError(where + ": logarithmic range needs 0 < first <= last and a whole N >= 1");
    count = std::floor(std::log10(r.last / r.first) * r.per_decade + 1e-9) + 1;
  } else {
    r.step = number(parts[2], where, "range step");
    if (!(r.step > 0) || r.last < r.first) throw ConfigError(where + ": range needs first <= last and a step > 0");
    if (!(r.step * 1e-9 > 0)) throw ConfigError(where + ": range step " + parts[2] + " is too small to snap values to");
    count = std::floor((r.last - r.first) / r.step + 1e-9) + 1;
  }
  if (!(count <= static_cast<double>(kMaxAxisValues))) throw ConfigError(too_many(where, count));
  r.count = static_cast<long>(count);
  return r;
}

}  // namespace

long axis_count(const std::string& text, const std::string& where) {
  if (text.find(':') != std::string::npos) return parse_range(text, where).count;
  const long items = static_cast<long>(std::count(text.begin(), text.end(), ',')) + 1;
  if (items > kMaxAxisValues) throw ConfigError(too_many(where, static_cast<double>(items)));
  return items;
}

std::vector<std::string> axis_values(const std::string& text, const std::string& where) {
  if (text.find(':') == std::string::npos) {
    axis_count(text, where);
    return split_list(text, where);
  }
  const Range r = parse_range(text, where);
  std::vector<std::string> out;
  out.reserve(static_cast<std::size_t>(r.count));
  if (r.per_decade > 0) {
    for (long i = 0; i < r.count; ++i) out.push_back(shortest(r.first * std::pow(10.0, static_cast<double>(i) / r.per_decade)));
    return out;
  }
  // Snapped to a billionth of the step: -0.6 + 6 * 0.1 is 0, not 1.1e-16.
  const double q = r.step * 1e-9;
  for (long i = 0; i < r.count; ++i) out.push_back(shortest(std::round((r.first + static_cast<double>(i) * r.step) / q) * q));
  return out;
}

std::string origin_of(const SweepSpec& sp, const std::string& key) {
  const auto it = sp.origins.find(key);
  return it == sp.origins.end() ? sp.path : it->second;
}

std::string named_by_lines(std::string why, const std::vector<std::pair<std::string, std::string>>& assignments_at) {
  for (const auto& [assignment, where] : assignments_at) {
    const std::string origin = "--set " + excerpt(assignment) + ":";
    for (auto at = why.find(origin); at != std::string::npos; at = why.find(origin, at + where.size()))
      why.replace(at, origin.size() - 1, where);
  }
  return why;
}

SweepSpec parse_sweep_file(const std::string& path) {
  const std::optional<std::string> text = read_file_bytes(path);
  if (!text) throw ConfigError(excerpt(path) + ": cannot open sweep file");
  return parse_sweep_string(*text, path);
}

namespace {

using Sections = std::map<std::string, std::vector<Line>>;

// The file through the scenarios' INI reader (sim/scenario/ini.h), its keys
// scenario keys ("section.key") and each section given once; every key's
// line in file order.
Sections read_sections(const std::string& text, const std::string& name, SweepSpec* sp) {
  const Ini ini = Ini::parse_string(text, name, IniSyntax{true, false});
  Sections sections;
  for (const std::string& section : ini.sections()) {
    if (section != "sweep" && section != "axes" && section != "set" && section != "dispersions")
      throw ConfigError(ini.where(section) + ": unknown section [" + excerpt(section) + "] (sweep, set, axes, dispersions)");
    sp->origins["[" + section + "]"] = ini.where(section);
    auto& lines = sections[section];
    for (const std::string& key : ini.keys(section)) {
      const IniValue& v = *ini.peek(section, key);
      if (v.text.empty()) throw ConfigError(v.origin + ": [" + section + "] " + key + ": empty value");
      lines.push_back(Line{key, v.text, v.origin});
    }
  }
  if (!sections.count("sweep")) throw ConfigError(name + ": no [sweep] section");
  return sections;
}

// The number of cases, from the lines alone (no axis expanded): refused
// above kMaxCases, naming the line that takes it there.
void check_case_count(Sections& sections) {
  double cases = 1;
  auto times = [&](double n, const Line& l, const std::string& what) {
    cases *= n;
    if (cases > static_cast<double>(kMaxCases)) {
      char b[200];
      std::snprintf(b, sizeof b, ": %s: the sweep would have %.4g cases, more than the %ld a sweep may have",
                    what.c_str(), cases, kMaxCases);
      throw ConfigError(l.where + b);
    }
  };
  for (const Line& l : sections["sweep"]) {
    if (l.key == "methods") times(static_cast<double>(std::count(l.value.begin(), l.value.end(), ',')) + 1, l, "[sweep] methods");
    if (l.key == "tolerances") times(static_cast<double>(axis_count(l.value, l.where)), l, "[sweep] tolerances");
  }
  for (const Line& l : sections["axes"])
    times(static_cast<double>(axis_count(trim(l.value.front() == '*' ? l.value.substr(1) : l.value), l.where)), l,
          "[axes] " + excerpt(l.key));
  for (const Line& l : sections["dispersions"]) {
    char* end = nullptr;
    const double n = std::strtod(l.value.c_str(), &end);
    if (l.key == "samples" && *end == '\0' && n >= 1) times(n, l, "[dispersions] samples");  // else refused when read
  }
}

void read_scenario_key(const Line& l, const std::string& name, SweepSpec* sp) {
  std::filesystem::path p(l.value);
  if (p.is_relative()) p = std::filesystem::path(name).parent_path() / p;
  sp->scenario_path = p.lexically_normal().string();
  std::error_code ec;
  const bool exists = std::filesystem::exists(p, ec);
  const std::string ctx = l.where + ": [sweep] scenario: ";
  if (ec) throw ConfigError(ctx + "cannot use " + excerpt(sp->scenario_path) + ": " + ec.message());
  if (!exists) throw ConfigError(ctx + "no such scenario file " + excerpt(sp->scenario_path));
  if (std::filesystem::is_directory(p, ec)) throw ConfigError(ctx + excerpt(sp->scenario_path) + " is a folder, not a scenario file");
  // The one reading of the scenario file: every case is made from it.
  try {
    sp->scenario = ScenarioText::read(sp->scenario_path);
  } catch (const ConfigError& e) {
    throw ConfigError(ctx + e.what());
  }
}

void read_sweep_key(const Line& l, const std::string& name, SweepSpec* sp) {
  const std::string ctx = l.where + ": [sweep] " + l.key;
  const std::string value = "'" + excerpt(l.value) + "'";
  if (l.key == "scenario") {
    read_scenario_key(l, name, sp);
  } else if (l.key == "mode") {
    if (l.value == "fixed") sp->mode = SweepMode::kFixed;
    else if (l.value == "solve") sp->mode = SweepMode::kSolve;
    else throw ConfigError(ctx + ": " + value + " is not one of fixed, solve");
  } else if (l.key == "solve_key") {
    if (l.value.find('.') == std::string::npos) throw ConfigError(ctx + ": expected section.key");
    sp->solve_key = l.value;
  } else if (l.key == "target_apoapsis_km") {
    sp->target_apoapsis_km = number(l.value, l.where, "[sweep] target_apoapsis_km");
    if (!(sp->target_apoapsis_km > 0)) throw ConfigError(ctx + ": must be above the surface (> 0 km MOLA)");
  } else if (l.key == "methods") {
    sp->methods = split_list(l.value, l.where);
    for (const auto& m : sp->methods)
      if (!find_method(m)) throw ConfigError(ctx + ": unknown method '" + excerpt(m) + "' (" + method_names() + ")");
  } else if (l.key == "tolerances") {
    sp->tolerances = axis_values(l.value, l.where);
    for (const auto& t : sp->tolerances)
      if (!(number(t, l.where, "[sweep] tolerances") > 0)) throw ConfigError(ctx + ": tolerances must be > 0");
  } else if (l.key == "hold") {
    if (l.value != "propellant") throw ConfigError(ctx + ": " + value + " is not propellant (the one quantity a sweep holds)");
    sp->hold_propellant = true;
  } else if (l.key == "heading") {
    if (l.value != "inclination") throw ConfigError(ctx + ": " + value + " is not inclination (the one rule the heading follows)");
    sp->heading_from_inclination = true;
  } else if (l.key == "reference") {
    if (l.value != "on" && l.value != "off") throw ConfigError(ctx + ": " + value + " is not one of on, off");
    sp->reference = l.value == "on";
  } else if (l.key == "reference_tolerance") {
    sp->reference_tolerance = number(l.value, l.where, "[sweep] reference_tolerance");
    if (!(sp->reference_tolerance > 0)) throw ConfigError(ctx + ": must be > 0");
  } else if (l.key == "nominal") {
    sp->has_nominal = true;  // resolved against the axes once they are read (study/nominal.h)
  } else if (l.key == "case_wall_limit_s") {
    sp->case_wall_limit_s = number(l.value, l.where, "[sweep] case_wall_limit_s");
    if (!(sp->case_wall_limit_s >= 0)) throw ConfigError(ctx + ": must be >= 0 (0: none)");
  } else {
    throw ConfigError(l.where + ": [sweep] " + excerpt(l.key) + ": unknown key (scenario, mode, solve_key, target_apoapsis_km, "
                      "methods, tolerances, reference, reference_tolerance, case_wall_limit_s, hold, heading, nominal)");
  }
  sp->origins[l.key] = l.where;
}

void read_axes(const std::vector<Line>& lines, SweepSpec* sp) {
  for (const Line& l : lines) {
    if (l.key.find('.') == std::string::npos || l.key.front() == '.' || l.key.back() == '.')
      throw ConfigError(l.where + ": [axes] " + excerpt(l.key) + ": expected a scenario key section.key");
    if (l.value.front() != '*') {
      sp->axes.push_back(Axis{l.key, axis_values(l.value, l.where), l.where});
      continue;
    }
    // "*f1, f2" or "*a:b:step": factors of the scenario's own value.
    const double x0 = scenario_value(*sp, l.key, l.where, "[axes] factors (*)");
    Axis a{l.key, {}, l.where};
    for (const auto& f : axis_values(trim(l.value.substr(1)), l.where))
      a.values.push_back(shortest(x0 * number(f, l.where, "factor")));
    sp->axes.push_back(a);
  }
}

// What needs the scenario read with [set]: a solve's start, the held propellant.
void read_from_scenario(SweepSpec* sp) {
  // A solve starts from the scenario's value of its key (burn.eps_deg has
  // a default); an axis may give it instead.
  if (sp->mode == SweepMode::kSolve && sp->solve_key != "burn.eps_deg" &&
      std::none_of(sp->axes.begin(), sp->axes.end(), [&](const Axis& a) { return a.key == sp->solve_key; }))
    scenario_value(*sp, sp->solve_key, origin_of(*sp, "solve_key"), "[sweep] solve_key: a solve starts from its value and would");
  if (sp->hold_propellant) {
    const Scenario base = sp->scenario.load(sp->sets);
    sp->held_propellant_kg = base.burn.duration_s * base.vehicle.mass_flow_kg_s();
  }
}

}  // namespace

SweepSpec parse_sweep_string(const std::string& text, const std::string& name) {
  SweepSpec sp;
  sp.path = name;
  sp.text_fnv1a = fnv1a64(text);
  Sections sections = read_sections(text, name, &sp);
  check_case_count(sections);
  for (const Line& l : sections["sweep"]) read_sweep_key(l, name, &sp);
  if (!sp.origins.count("scenario")) throw ConfigError(origin_of(sp, "[sweep]") + ": [sweep] scenario: missing required key");
  for (const Line& l : sections["set"]) {
    sp.sets.push_back(l.key + "=" + l.value);
    sp.set_origins.push_back(l.where);
  }
  // The scenario read with [set] names a [set] line by its line, not "--set".
  std::vector<std::pair<std::string, std::string>> set_lines;
  for (std::size_t k = 0; k < sp.sets.size(); ++k) set_lines.emplace_back(sp.sets[k], sp.set_origins[k] + ": [set] " + excerpt(sp.sets[k]));
  try {
    read_axes(sections["axes"], &sp);
    read_dispersions(sections["dispersions"], &sp);
    read_from_scenario(&sp);
    for (const Line& l : sections["sweep"])
      if (l.key == "nominal") resolve_nominal(l.value, l.where, &sp);
  } catch (const ConfigError& e) {
    const std::string why = named_by_lines(e.what(), set_lines);
    if (why == e.what()) throw;
    throw ConfigError(why);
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

// The thinned values with `keep` (one of all, "" for none) put back in
// its place: thinning never drops the nominal.
std::vector<std::string> kept_with(std::vector<std::string> kept, const std::vector<std::string>& all,
                                   const std::string& keep) {
  if (keep.empty() || std::find(kept.begin(), kept.end(), keep) != kept.end()) return kept;
  std::vector<std::string> out;
  for (const std::string& v : all)
    if (v == keep || std::find(kept.begin(), kept.end(), v) != kept.end()) out.push_back(v);
  return out;
}

}  // namespace

void thin(SweepSpec* sp, int n) {
  sp->thinned_to = n;
  for (std::size_t k = 0; k < sp->axes.size(); ++k)
    sp->axes[k].values = kept_with(thinned(sp->axes[k].values, n), sp->axes[k].values,
                                   sp->has_nominal ? sp->nominal_values[k] : "");
  sp->tolerances = kept_with(thinned(sp->tolerances, n), sp->tolerances, sp->has_nominal ? sp->nominal_tolerance : "");
  if (n > 0 && sp->samples > n) sp->samples = n;
}

}  // namespace marsim::study
