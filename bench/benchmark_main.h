// Google Benchmark's main for marsim's benchmarks: --version ("NAME (marsim
// X.Y)"), --help saying first what the benchmark measures (the library then
// lists its flags and exits 0), an unknown flag refused with exit 2.
#pragma once

#include <benchmark/benchmark.h>

#include <cstdio>

#include "marsim/version.h"

namespace marsim::bench {

inline int benchmark_main(int argc, char** argv, const char* name, const char* what) {
  if (answer_version(argc, argv, name)) return 0;
  if (answer_help(argc, argv, what)) std::fflush(stdout);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace marsim::bench
