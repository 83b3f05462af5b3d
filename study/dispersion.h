// Monte Carlo dispersions (docs/sweeps.md, [dispersions]): each dispersed
// scenario key gets an offset drawn from its distribution, for sample j of
// the sweep, from (seed, j, the key's place) alone, with a generator of
// our own (splitmix64 and Box-Muller), so a draw is the same on every
// machine, compiler and worker.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace marsim::study {

struct Dispersion {
  std::string key;      // section.key
  enum Kind { kNormal, kUniform, kInteger } kind = kNormal;  // kInteger: a whole number in [0, 2^31 - 1), no nominal
  double width = 0;     // normal: sigma; uniform: half-width
  bool relative = false;  // width in % of the scenario's value
  double nominal = 0;   // the scenario's value
  std::string origin;   // file:line
  // The value of sample j: nominal + offset.
  double value(std::uint64_t seed, long sample, int place) const;
};

// "normal(SIGMA)", "uniform(HALF)", either with a trailing % for a
// fraction of the nominal; "integer()", a whole number drawn uniformly
// from [0, 2^31 - 1) per sample (a seed, e.g. atmosphere.density_seed). Throws ConfigError naming `where`.
Dispersion parse_dispersion(const std::string& key, const std::string& text, double nominal, const std::string& where);

// Uniform in [0, 1) and standard normal draws from a counter.
double uniform01(std::uint64_t seed, std::uint64_t counter);
double standard_normal(std::uint64_t seed, std::uint64_t counter);

}  // namespace marsim::study
