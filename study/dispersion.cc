#include "study/dispersion.h"

#include <cmath>
#include <cstdlib>

#include "sim/scenario/ini.h"

namespace marsim::study {
namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace

double uniform01(std::uint64_t seed, std::uint64_t counter) {
  const std::uint64_t h = splitmix64(splitmix64(seed) ^ splitmix64(counter * 0x2545f4914f6cdd1dULL + 1));
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

double standard_normal(std::uint64_t seed, std::uint64_t counter) {
  // Box-Muller from two uniforms of this counter.
  const double u1 = 1.0 - uniform01(seed, 2 * counter), u2 = uniform01(seed, 2 * counter + 1);  // u1 in (0, 1]
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

double Dispersion::value(std::uint64_t seed, long sample, int place) const {
  const std::uint64_t counter = static_cast<std::uint64_t>(sample) * 1024u + static_cast<std::uint64_t>(place);
  if (kind == kInteger) return std::floor(uniform01(seed, counter) * 2147483647.0);  // exact in a double
  const double w = relative ? width * 0.01 * std::abs(nominal) : width;
  const double z = kind == kNormal ? standard_normal(seed, counter) : 2.0 * uniform01(seed, counter) - 1.0;
  return nominal + w * z;
}

Dispersion parse_dispersion(const std::string& key, const std::string& text, double nominal, const std::string& where) {
  Dispersion d;
  d.key = key;
  d.nominal = nominal;
  d.origin = where;
  const auto open = text.find('('), close = text.rfind(')');
  const std::string ctx = where + ": [dispersions] " + key + ": ";
  if (open == std::string::npos || close != text.size() - 1 || close < open)
    throw ConfigError(ctx + "expected normal(SIGMA), uniform(HALF_WIDTH) or integer(), SIGMA with an optional %, found '" + text + "'");
  const std::string kind = text.substr(0, open);
  std::string arg = text.substr(open + 1, close - open - 1);
  if (kind == "normal") d.kind = Dispersion::kNormal;
  else if (kind == "uniform") d.kind = Dispersion::kUniform;
  else if (kind == "integer") {
    if (!arg.empty()) throw ConfigError(ctx + "integer() takes no width, found '" + arg + "'");
    d.kind = Dispersion::kInteger;
    return d;
  } else throw ConfigError(ctx + "unknown distribution '" + kind + "' (normal, uniform, integer)");
  if (!arg.empty() && arg.back() == '%') {
    d.relative = true;
    arg.pop_back();
  }
  char* end = nullptr;
  d.width = std::strtod(arg.c_str(), &end);
  if (arg.empty() || *end != '\0' || !(d.width >= 0) || !std::isfinite(d.width))
    throw ConfigError(ctx + "'" + arg + "' is not a width >= 0");
  return d;
}

}  // namespace marsim::study
