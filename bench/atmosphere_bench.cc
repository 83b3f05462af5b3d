// Cost of one density-and-temperature evaluation of the fitted profile, and
// of fitting the shipped Mars-GRAM table (Google Benchmark).
#include <benchmark/benchmark.h>

#include <random>

#include "atmosphere/fit.h"
#include "benchmark_main.h"
#include "atmosphere/grid.h"
#include "atmosphere/table.h"
#include "sim/constants/constants.h"

using namespace marsim::atmosphere;

namespace {

const std::string kTable = std::string(MARSIM_SOURCE_DIR) + "/data/mars-gram/MarsGRAMNominal.txt";
constexpr double kMu = marsim::kMuMars_m3_s2, kR = marsim::kRadiusMola_m;
constexpr double kRStar = marsim::kGasConstantMars_J_kgK, kGamma = marsim::kGammaMarsAir;

void BM_DensityAndTemperature(benchmark::State& state) {
  const Column col = read_table(kTable)[0];
  const Profile p = fit_profile(col, FitOptions{}, kMu, kR, kRStar, kGamma);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> alt(0.0, 200e3);
  std::vector<double> hs(4096);
  for (double& h : hs) h = alt(rng);
  size_t i = 0;
  for (auto _ : state) {
    double t, rho;
    p.eval(hs[i++ & 4095], t, rho);
    benchmark::DoNotOptimize(t);
    benchmark::DoNotOptimize(rho);
  }
}
BENCHMARK(BM_DensityAndTemperature);

void BM_FitShippedTable(benchmark::State& state) {
  const Column col = read_table(kTable)[0];
  for (auto _ : state) {
    Profile p = fit_profile(col, FitOptions{}, kMu, kR, kRStar, kGamma);
    benchmark::DoNotOptimize(p);
  }
  state.SetLabel("401 rows, T and ln rho");
}
BENCHMARK(BM_FitShippedTable)->Unit(benchmark::kMillisecond);

void BM_ReadTable(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(read_table(kTable));
}
BENCHMARK(BM_ReadTable)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  return marsim::bench::benchmark_main(
      argc, argv, "atmosphere_bench",
      "atmosphere_bench [Google Benchmark flags]: one density-and-temperature evaluation of the fitted\n"
      "Mars-GRAM profile, and fitting the shipped table (docs/model.md, Atmosphere).\nThe flags:\n\n");
}
