// marsim-sweep's throughput: the Woolley fixed-angle ascent (TSI 1e-12) at
// 61 launch headings (82 to 97 deg), through the sweep engine at 1 and 2
// workers, against the same cases back to back in a plain loop (read the
// scenario, prepare, fly), with and without the atmosphere cache. cases_per_s_per_core of the engine at 1 worker
// over the loop's is the engine's cost; at 2 workers, over twice the
// loop's, the parallel efficiency. BM_RunCaseLoop is run_case alone, no
// pool. cpu_ms_per_case counts every thread's CPU time: on a shared
// machine it is the figure that compares (Google Benchmark).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <ctime>
#include <filesystem>

#include "benchmark_main.h"
#include "guidance/fly.h"
#include "sim/scenario/atmosphere_cache.h"
#include "sim/scenario/scenario.h"
#include "study/engine.h"

using namespace marsim;
using namespace marsim::study;

namespace {

// The process's CPU time (all threads) [s]: on a shared machine the wall
// time says how busy the others were, this what the cases cost.
double process_cpu_s() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

const std::string kWoolley = std::string(MARSIM_SOURCE_DIR) + "/scenarios/mars_woolley.ini";

SweepSpec woolley_sweep() {
  return parse_sweep_string("[sweep]\nscenario = " + kWoolley +
                                "\nmethods = tsi\ntolerances = 1e-12\n[axes]\nlaunch.heading_deg = 82:97:0.25\n",
                            "bench.sweep");
}

// Arg 1: with an atmosphere cache, as each of the engine's workers runs a
// sweep (the table fitted once a sweep); 0: every case fits its own.
void BM_PlainLoop(benchmark::State& state) {
  const SweepSpec sp = woolley_sweep();
  const long n = num_cases(sp);
  const double cpu0 = process_cpu_s();
  for (auto _ : state) {
    AtmosphereCache atm;
    AtmosphereCache* cache = state.range(0) ? &atm : nullptr;
    for (long i = 0; i < n; ++i) {
      const FlightSetup s = prepare_flight(sp.scenario.load(case_sets(sp, case_at(sp, i))), cache);
      benchmark::DoNotOptimize(guidance::fly_scenario(s));
    }
  }
  state.counters["cases_per_s_per_core"] = benchmark::Counter(static_cast<double>(n * state.iterations()),
                                                              benchmark::Counter::kIsRate);
  state.counters["cpu_ms_per_case"] = 1e3 * (process_cpu_s() - cpu0) / static_cast<double>(n * state.iterations());
}

void BM_Engine(benchmark::State& state) {
  const SweepSpec sp = woolley_sweep();
  const int workers = static_cast<int>(state.range(0));
  const std::string path = (std::filesystem::temp_directory_path() / "marsim_sweep_bench.csv").string();
  SweepOptions opt;
  opt.workers = workers;
  opt.progress = false;
  const double cpu0 = process_cpu_s();
  for (auto _ : state) {
    CsvFile out(path, csv_header(sp), false);
    const SweepTotals tot = run_local(sp, out, opt);
    if (tot.failed != 0) state.SkipWithError("a case ended otherwise than planned");
  }
  std::filesystem::remove(path);
  state.counters["cases_per_s_per_core"] = benchmark::Counter(
      static_cast<double>(num_cases(sp) * state.iterations()) / workers, benchmark::Counter::kIsRate);
  state.counters["cpu_ms_per_case"] =
      1e3 * (process_cpu_s() - cpu0) / static_cast<double>(num_cases(sp) * state.iterations());
}

}  // namespace

BENCHMARK(BM_PlainLoop)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_Engine)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);


namespace {
void BM_RunCaseLoop(benchmark::State& state) {
  const SweepSpec sp = woolley_sweep();
  const long n = num_cases(sp);
  const double cpu0 = process_cpu_s();
  for (auto _ : state)
    for (long i = 0; i < n; ++i) benchmark::DoNotOptimize(run_case(sp, case_at(sp, i), nullptr));
  state.counters["cpu_ms_per_case"] = 1e3 * (process_cpu_s() - cpu0) / static_cast<double>(n * state.iterations());
}
}  // namespace
BENCHMARK(BM_RunCaseLoop)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

int main(int argc, char** argv) {
  return marsim::bench::benchmark_main(
      argc, argv, "sweep_bench",
      "sweep_bench [Google Benchmark flags]: marsim-sweep's throughput on the Woolley ascent at 61\n"
      "launch headings, the sweep engine at 1 and 2 workers against a plain loop (docs/sweeps.md).\n"
      "The flags:\n\n");
}
