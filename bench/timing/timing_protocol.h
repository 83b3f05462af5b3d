// A timing protocol for comparing configurations (integrators, settings) on
// a shared, noisy machine. Each configuration is a callable doing one unit
// of work (one flight, one sweep of cases):
//
//   1. warm: every configuration runs once, untimed, then its batch size is
//      found (runs doubled until one batch takes >= min_batch_s of the
//      thread's CPU time), untimed;
//   2. rounds: every configuration in turn (round-robin, interleaved), one
//      batch each, timed by the thread's CPU time (CLOCK_THREAD_CPUTIME_ID);
//      a configuration's figure for a repeat is the minimum over its rounds
//      of batch time / runs;
//   3. repeats: the rounds repeated, each repeat's minima kept, so the
//      spread of a figure or of a ratio (max/min - 1 over the repeats) says
//      how far the machine let it move.
//
// Interleaving puts every configuration under the same slice of the
// machine's load: run back to back, one method's batches could all land in
// a quiet minute and another's in a busy one (ratios moving by +-40 %).
// The protocol knows nothing of marsim: the study can share it.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace marsim::timing {

// The calling thread's CPU time [s].
double thread_cpu_s();

struct ProtocolOptions {
  int rounds = 9;             // batches a configuration per repeat; the minimum is kept
  int repeats = 3;            // the rounds repeated, for the spread
  double min_batch_s = 5e-3;  // a batch lasts at least this long (thread CPU time)
  long max_batch_runs = 1L << 20;
  // The clock samples are read from (tests give a fake one).
  std::function<double()> clock = thread_cpu_s;
};

struct Configuration {
  std::string name;
  std::function<void()> run;  // one unit of work
};

struct ConfigurationTiming {
  std::string name;
  long batch_runs = 0;                  // runs a timed batch
  std::vector<double> repeat_min_s;     // per repeat: min over rounds of the time a run [s]
  std::vector<double> round_s;          // every round's time a run, repeat by repeat [s]
  double best_s() const;                // the minimum over repeats [s a run]
  double spread() const;                // max/min - 1 of repeat_min_s
};

struct ProtocolResult {
  std::vector<ConfigurationTiming> configs;
  int rounds = 0, repeats = 0;
  // Time a run of configuration a over that of b, from the best figures.
  double ratio(size_t a, size_t b) const;
  // max/min - 1 of that ratio over the repeats (each repeat's minima).
  double ratio_spread(size_t a, size_t b) const;
  // Index of a configuration by name; throws std::out_of_range.
  size_t index(const std::string& name) const;
};

// max/min - 1 of positive values (0 for fewer than two).
double spread_of(const std::vector<double>& values);

// Runs the protocol over `configs` (in their order, every round).
ProtocolResult run_protocol(const std::vector<Configuration>& configs, const ProtocolOptions& opt);

}  // namespace marsim::timing
