#include "bench/timing/timing_protocol.h"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <stdexcept>

namespace marsim::timing {

double thread_cpu_s() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double spread_of(const std::vector<double>& values) {
  if (values.size() < 2) return 0.0;
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  return *hi / *lo - 1.0;
}

double ConfigurationTiming::best_s() const {
  return repeat_min_s.empty() ? NAN : *std::min_element(repeat_min_s.begin(), repeat_min_s.end());
}

double ConfigurationTiming::spread() const { return spread_of(repeat_min_s); }

double ProtocolResult::ratio(size_t a, size_t b) const { return configs.at(a).best_s() / configs.at(b).best_s(); }

double ProtocolResult::ratio_spread(size_t a, size_t b) const {
  std::vector<double> r;
  for (size_t k = 0; k < configs.at(a).repeat_min_s.size(); ++k)
    r.push_back(configs[a].repeat_min_s[k] / configs.at(b).repeat_min_s.at(k));
  return spread_of(r);
}

size_t ProtocolResult::index(const std::string& name) const {
  for (size_t i = 0; i < configs.size(); ++i)
    if (configs[i].name == name) return i;
  throw std::out_of_range("no timed configuration '" + name + "'");
}

namespace {

// Time of `runs` runs of c [s], by opt.clock.
double batch_s(const Configuration& c, long runs, const ProtocolOptions& opt) {
  const double t0 = opt.clock();
  for (long i = 0; i < runs; ++i) c.run();
  return opt.clock() - t0;
}

// Untimed: runs doubled until a batch lasts min_batch_s.
long batch_runs_for(const Configuration& c, const ProtocolOptions& opt) {
  long runs = 1;
  while (runs < opt.max_batch_runs && batch_s(c, runs, opt) < opt.min_batch_s) runs *= 2;
  return runs;
}

}  // namespace

ProtocolResult run_protocol(const std::vector<Configuration>& configs, const ProtocolOptions& opt) {
  if (opt.rounds < 1 || opt.repeats < 1) throw std::invalid_argument("timing: rounds and repeats must be >= 1");
  ProtocolResult res;
  res.rounds = opt.rounds;
  res.repeats = opt.repeats;
  for (const Configuration& c : configs) {
    c.run();  // warm: caches, lazily recorded tapes, page faults
    ConfigurationTiming t;
    t.name = c.name;
    t.batch_runs = batch_runs_for(c, opt);
    res.configs.push_back(t);
  }
  for (int rep = 0; rep < opt.repeats; ++rep) {
    std::vector<double> best(configs.size(), HUGE_VAL);
    for (int round = 0; round < opt.rounds; ++round)
      for (size_t i = 0; i < configs.size(); ++i) {
        const long runs = res.configs[i].batch_runs;
        const double per_run_s = batch_s(configs[i], runs, opt) / static_cast<double>(runs);
        res.configs[i].round_s.push_back(per_run_s);
        best[i] = std::min(best[i], per_run_s);
      }
    for (size_t i = 0; i < configs.size(); ++i) res.configs[i].repeat_min_s.push_back(best[i]);
  }
  return res;
}

}  // namespace marsim::timing
