#include "study/nominal.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include "sim/scenario/ini.h"
#include "sim/scenario/scenario.h"

namespace marsim::study {
namespace {

// The same value: the same text, or numbers equal to 1e-9 (an axis of
// factors writes 142.50000000000003 for 1 x 142.5).
bool same_value(const std::string& a, const std::string& b) {
  if (a == b) return true;
  char *ea = nullptr, *eb = nullptr;
  const double x = std::strtod(a.c_str(), &ea), y = std::strtod(b.c_str(), &eb);
  if (a.empty() || b.empty() || *ea != '\0' || *eb != '\0') return false;
  return std::abs(x - y) <= 1e-9 * std::max(std::abs(x), std::abs(y));
}

// The value of `key` the nominal names, else the scenario's own (with [set]).
std::string nominal_text(const SweepSpec& sp, const std::map<std::string, std::string>& named, const std::string& key,
                         const std::string& ctx) {
  if (const auto it = named.find(key); it != named.end()) return it->second;
  const std::string ini_key = key == "method" ? "integrator.method" : key == "tolerance" ? "integrator.tolerance" : key;
  const ScenarioText text = sp.scenario.with(sp.sets);
  const IniValue* v = text.value(ini_key.substr(0, ini_key.find('.')), ini_key.substr(ini_key.find('.') + 1));
  if (!v)
    throw ConfigError(ctx + "the scenario " + sp.scenario_path + " does not set " + ini_key + ": name it (" + key +
                      "=value)");
  return v->text;
}

// The one of `values` that is `value`; throws naming the list.
std::string on_list(const std::vector<std::string>& values, const std::string& key, const std::string& value,
                    const std::string& ctx, const std::string& list_at) {
  for (const std::string& v : values)
    if (same_value(v, value)) return v;
  std::string all;
  for (const std::string& v : values) all += (all.empty() ? "" : ", ") + v;
  throw ConfigError(ctx + key + " = " + excerpt(value) + " is not on the sweep's grid (" + list_at + ": " +
                    excerpt(all) + ")");
}

std::map<std::string, std::string> named_values(const std::string& text, const std::string& ctx) {
  std::map<std::string, std::string> named;
  if (trim(text) == "scenario") return named;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    const auto eq = item.find('=');
    if (eq == std::string::npos)
      throw ConfigError(ctx + "'" + excerpt(trim(item)) + "' is not key=value (or the whole value: scenario)");
    const std::string key = trim(item.substr(0, eq)), value = trim(item.substr(eq + 1));
    if (key.empty() || value.empty()) throw ConfigError(ctx + "'" + excerpt(trim(item)) + "' is not key=value");
    if (!named.emplace(key, value).second) throw ConfigError(ctx + key + " named twice");
  }
  return named;
}

}  // namespace

void resolve_nominal(const std::string& text, const std::string& where, SweepSpec* sp) {
  const std::string ctx = where + ": [sweep] nominal: ";
  if (sp->samples > 0) throw ConfigError(ctx + "a Monte Carlo sweep's rows are draws of one point, not a grid with a nominal");
  const auto named = named_values(text, ctx);
  for (const auto& [key, value] : named)
    if (key != "method" && key != "tolerance" &&
        std::none_of(sp->axes.begin(), sp->axes.end(), [&](const Axis& a) { return a.key == key; }))
      throw ConfigError(ctx + key + " is not an axis of the sweep, method or tolerance");
  sp->nominal_values.clear();
  for (const Axis& a : sp->axes)
    sp->nominal_values.push_back(on_list(a.values, a.key, nominal_text(*sp, named, a.key, ctx), ctx, a.origin));
  sp->nominal_method = sp->nominal_tolerance = "";
  if (!sp->methods.empty())
    sp->nominal_method = on_list(sp->methods, "method", nominal_text(*sp, named, "method", ctx), ctx, origin_of(*sp, "methods"));
  else if (named.count("method"))
    throw ConfigError(ctx + "method: the sweep lists no methods (every case flies the scenario's)");
  if (!sp->tolerances.empty())
    sp->nominal_tolerance =
        on_list(sp->tolerances, "tolerance", nominal_text(*sp, named, "tolerance", ctx), ctx, origin_of(*sp, "tolerances"));
  else if (named.count("tolerance"))
    throw ConfigError(ctx + "tolerance: the sweep lists no tolerances (every case flies the scenario's)");
  sp->has_nominal = true;
}

long nominal_case(const SweepSpec& sp) {
  if (!sp.has_nominal) return -1;
  auto at = [](const std::vector<std::string>& v, const std::string& x) {
    return v.empty() ? 0L : static_cast<long>(std::find(v.begin(), v.end(), x) - v.begin());
  };
  long point = 0;
  for (std::size_t k = 0; k < sp.axes.size(); ++k)
    point = point * static_cast<long>(sp.axes[k].values.size()) + at(sp.axes[k].values, sp.nominal_values[k]);
  const long nm = sp.methods.empty() ? 1 : static_cast<long>(sp.methods.size());
  const long nt = sp.tolerances.empty() ? 1 : static_cast<long>(sp.tolerances.size());
  return (point * nm + at(sp.methods, sp.nominal_method)) * nt + at(sp.tolerances, sp.nominal_tolerance);
}

}  // namespace marsim::study
