// --timing interleaved: the flights timed round-robin by bench/timing's
// protocol; each row's cpu_s_min is the least of its rounds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <unistd.h>

#include "study/engine.h"
#include "testing/text_files.h"

using namespace marsim;
using namespace marsim::study;

namespace {

volatile double g_sink = 0;

void spin(long n) {
  double s = 0;
  for (long i = 0; i < n; ++i) s += std::sqrt(static_cast<double>(i));
  g_sink = g_sink + s;
}

}  // namespace

TEST(TimeInterleaved, TheMinimumIsTheLeastOfEveryRoundAndWorkOrdersTheFigures) {
  const std::vector<std::function<void()>> flights{[] { spin(20000); }, [] { spin(200000); }};
  const std::vector<FlightTiming> t = time_interleaved(flights, 9, 3);
  ASSERT_EQ(t.size(), 2u);
  for (const FlightTiming& f : t) {
    ASSERT_EQ(f.round_s.size(), 27u);  // 9 rounds x 3 repeats
    for (double r : f.round_s) EXPECT_LE(f.min_s, r);
    EXPECT_EQ(f.min_s, *std::min_element(f.round_s.begin(), f.round_s.end()));
    EXPECT_GE(f.spread, 0.0);
    EXPECT_GT(f.min_s, 0.0);
  }
  // Ten times the work: more than three times the least time (thread CPU).
  EXPECT_GT(t[1].min_s, 3 * t[0].min_s);
}

TEST(RunLocal, InterleavedTimingWritesTheMinimumAndSpreadOfEveryCase) {
  SweepSpec sp = parse_sweep_string("[sweep]\nscenario = " + std::string(MARSIM_SOURCE_DIR) +
                                        "/scenarios/coast_only.ini\n[axes]\nvehicle.mass_kg = 50, 100, 400\n",
                                    "t.sweep");
  sp.timing_columns = true;
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("marsim_timing_" + std::to_string(::getpid()) + ".csv")).string();
  {
    CsvFile out(path, csv_header(sp), false);
    SweepOptions opt;
    opt.progress = false;
    opt.interleaved = true;
    opt.timing_rounds = 9;
    opt.interleaved_repeats = 2;
    const SweepTotals tot = run_local(sp, out, opt);
    EXPECT_EQ(tot.run, 3);
    EXPECT_EQ(tot.failed, 0);
  }
  auto lines = marsim::test::lines_of(marsim::test::read_text(path));
  for (auto& l : lines) l.pop_back();  // the '\n'
  ASSERT_EQ(lines.size(), 4u);
  std::vector<std::string> header, f;
  ASSERT_TRUE(csv_split(lines[0], &header));
  const auto at = [&](const char* name) { return std::find(header.begin(), header.end(), name) - header.begin(); };
  ASSERT_LT(at("cpu_s_min"), static_cast<long>(header.size()));
  ASSERT_LT(at("cpu_s_spread"), static_cast<long>(header.size()));
  EXPECT_TRUE(is_timing_column("cpu_s_min"));
  EXPECT_TRUE(is_timing_column("cpu_s_spread"));
  for (std::size_t k = 1; k < lines.size(); ++k) {
    ASSERT_TRUE(csv_split(lines[k], &f));
    ASSERT_EQ(f.size(), header.size());
    EXPECT_GT(std::stod(f[at("cpu_s_min")]), 0.0) << lines[k];
    EXPECT_GE(std::stod(f[at("cpu_s_spread")]), 0.0) << lines[k];
  }
  std::filesystem::remove(path);
}
