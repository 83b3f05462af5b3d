#include "study/cases.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "sim/scenario/ini.h"
#include "sim/scenario/scenario.h"
#include "sim/text/number_text.h"

namespace marsim::study {
namespace {

long count_or_one(const std::vector<std::string>& v) { return v.empty() ? 1 : static_cast<long>(v.size()); }

}  // namespace

long num_points(const SweepSpec& sp) {
  long n = 1;
  for (const Axis& a : sp.axes) n *= static_cast<long>(a.values.size());
  return sp.samples > 0 ? n * sp.samples : n;
}

long num_cases(const SweepSpec& sp) { return num_points(sp) * count_or_one(sp.methods) * count_or_one(sp.tolerances); }

Case case_at(const SweepSpec& sp, long index) {
  if (index < 0 || index >= num_cases(sp)) throw std::out_of_range("case index out of range");
  Case c;
  c.index = index;
  const long nt = count_or_one(sp.tolerances), nm = count_or_one(sp.methods);
  long rest = index;
  if (!sp.tolerances.empty()) c.tolerance = sp.tolerances[rest % nt];
  rest /= nt;
  if (!sp.methods.empty()) c.method = sp.methods[rest % nm];
  rest /= nm;
  c.point = rest;
  if (sp.samples > 0) {
    c.sample = rest % sp.samples;
    rest /= sp.samples;
    for (std::size_t k = 0; k < sp.dispersions.size(); ++k) {
      c.draws.push_back(significant_text(sp.dispersions[k].value(sp.seed, c.sample, static_cast<int>(k)), 17));
    }
  }
  c.values.resize(sp.axes.size());
  for (std::size_t k = sp.axes.size(); k-- > 0;) {
    const long n = static_cast<long>(sp.axes[k].values.size());
    c.values[k] = sp.axes[k].values[rest % n];
    rest /= n;
  }
  return c;
}

namespace {

// hold = propellant: the burn time that burns the base scenario's
// propellant at the case's own mass flow (its vehicle read with a
// provisional 1 ms burn, which no propellant rule refuses).
std::vector<std::string> held(const SweepSpec& sp, std::vector<std::string> sets) {
  if (!sp.hold_propellant) return sets;
  auto provisional = sets;
  provisional.push_back("burn.duration_s=1e-3");
  const double mdot_kg_s = sp.scenario.load(provisional).vehicle.mass_flow_kg_s();
  sets.push_back("burn.duration_s=" + significant_text(sp.held_propellant_kg / mdot_kg_s, 17));
  return sets;
}

// heading = inclination: the launch azimuth (from north, clockwise) of the
// plane of the case's target inclination through its launch site, on the
// northbound branch: sin(az) = cos(i) / cos(phi), az in [-90, 90] deg,
// written in [0, 360). An inclination the site cannot reach throws
// Unreachable (the case's row says so: ended_by unreachable).
std::vector<std::string> headed(const SweepSpec& sp, std::vector<std::string> sets) {
  if (!sp.heading_from_inclination) return sets;
  // Read as text, not through the scenario reader: a guided scenario's
  // reader refuses an unreachable plane itself, and that is the row's reason.
  const ScenarioText text = sp.scenario.with(sets);
  const std::string where = origin_of(sp, "heading") + ": [sweep] heading = inclination: ";
  const IniValue* inc = text.value("target", "inclination_deg");
  const IniValue* lat = text.value("launch", "latitude_deg");
  if (!inc) throw ConfigError(where + "the case has no target.inclination_deg");
  char *end_i = nullptr, *end_l = nullptr;
  const double inc_deg = std::strtod(inc->text.c_str(), &end_i);
  const double lat_deg = lat ? std::strtod(lat->text.c_str(), &end_l) : 0.0;
  if (*end_i != '\0' || (lat && *end_l != '\0')) return sets;  // not numbers: the scenario reader says so
  const double d = M_PI / 180.0, b = std::cos(inc_deg * d) / std::cos(lat_deg * d);
  if (!(std::abs(b) <= 1.0))
    throw Unreachable(where + "inclination " + std::to_string(inc_deg) +
                      " deg cannot be reached from latitude " + std::to_string(lat_deg) +
                      " deg by a direct ascent (the plane must pass over the site: |latitude| <= i <= 180 - |latitude|)");
  double az_deg = std::asin(b) / d;
  if (az_deg < 0) az_deg += 360.0;
  sets.push_back("launch.heading_deg=" + significant_text(az_deg, 17));
  return sets;
}

}  // namespace

std::vector<std::string> case_sets(const SweepSpec& sp, const Case& c) {
  std::vector<std::string> sets = sp.sets;
  for (std::size_t k = 0; k < sp.axes.size(); ++k) sets.push_back(sp.axes[k].key + "=" + c.values[k]);
  for (std::size_t k = 0; k < c.draws.size(); ++k) sets.push_back(sp.dispersions[k].key + "=" + c.draws[k]);
  if (!c.method.empty()) sets.push_back("integrator.method=" + c.method);
  if (!c.tolerance.empty()) sets.push_back("integrator.tolerance=" + c.tolerance);
  return headed(sp, held(sp, sets));
}

namespace {

// Every override a sweep file's line gives, with that line: what an error
// of the scenario reader names instead of "--set".
std::vector<std::pair<std::string, std::string>> override_lines(const SweepSpec& sp, const Case* c) {
  std::vector<std::pair<std::string, std::string>> at;
  for (std::size_t k = 0; k < sp.sets.size(); ++k) at.emplace_back(sp.sets[k], sp.set_origins.at(k) + ": [set] " + excerpt(sp.sets[k]));
  for (const Axis& a : sp.axes)
    for (const std::string& v : a.values)
      if (!c || c->values.at(&a - sp.axes.data()) == v) at.emplace_back(a.key + "=" + v, a.origin + ": [axes] " + excerpt(a.key + "=" + v));
  if (c)
    for (std::size_t k = 0; k < c->draws.size(); ++k)
      at.emplace_back(sp.dispersions[k].key + "=" + c->draws[k],
                      sp.dispersions[k].origin + ": [dispersions] (sample 0) " + sp.dispersions[k].key + "=" + c->draws[k]);
  for (const std::string& m : sp.methods) at.emplace_back("integrator.method=" + m, origin_of(sp, "methods") + ": [sweep] methods " + m);
  for (const std::string& t : sp.tolerances)
    at.emplace_back("integrator.tolerance=" + t, origin_of(sp, "tolerances") + ": [sweep] tolerances " + t);
  return at;
}

// Reads the scenario with `sets`; an error names the sweep file's line of
// the override it is about, else `where: what`.
void load_checked(const SweepSpec& sp, const std::vector<std::string>& sets, const std::string& where,
                  const std::string& what, const Case* c = nullptr) {
  try {
    sp.scenario.load(sets);
  } catch (const ConfigError& e) {
    const std::string why = named_by_lines(e.what(), override_lines(sp, c));
    throw ConfigError(why != e.what() ? why : where + ": " + what + ": " + why);
  }
}

}  // namespace

void check_sweep(const SweepSpec& sp) {
  load_checked(sp, sp.sets, origin_of(sp, "scenario"), "[sweep] scenario with [set]");
  for (const Axis& a : sp.axes) {
    // One instruction set a sweep: the result file records it (study/inputs.h).
    if (a.key == "integrator.isa")
      throw ConfigError(a.origin + ": [axes] integrator.isa: a sweep flies in one instruction set (set it in [set] "
                                   "or with --isa; sweep twice to compare)");
    for (const std::string& v : a.values) {
      auto sets = sp.sets;
      sets.push_back(a.key + "=" + v);
      std::vector<std::string> derived;
      try {
        derived = headed(sp, held(sp, sets));
      } catch (const Unreachable&) {
        continue;  // a row with its reason, not an error of the file
      } catch (const ConfigError& e) {
        throw ConfigError(a.origin + ": [axes] " + a.key + " = " + excerpt(v) + ": " +
                          named_by_lines(e.what(), override_lines(sp, nullptr)));
      }
      load_checked(sp, derived, a.origin, "[axes] " + a.key + " = " + excerpt(v));
    }
  }
  if (sp.samples > 0) {
    // The first draw of every dispersed key, all at once.
    const Case c0 = case_at(sp, 0);
    load_checked(sp, case_sets(sp, c0), origin_of(sp, "[dispersions]"), "[dispersions] (sample 0)", &c0);
  }
  for (const std::string& m : sp.methods) {
    auto sets = sp.sets;
    sets.push_back("integrator.method=" + m);
    load_checked(sp, sets, origin_of(sp, "methods"), "[sweep] methods");
  }
  for (const std::string& t : sp.tolerances) {
    auto sets = sp.sets;
    sets.push_back("integrator.tolerance=" + t);
    load_checked(sp, sets, origin_of(sp, "tolerances"), "[sweep] tolerances");
  }
}

}  // namespace marsim::study
