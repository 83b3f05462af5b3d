// The timing protocol: structure (warm-up, batch sizes, interleaved
// rounds, repeats) and arithmetic (minima, ratios, spreads) on a fake
// clock, exactly; and a ratio of real busy loops of known relative cost,
// within loose bounds only (the machine is shared: no tight timing).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "bench/timing/timing_protocol.h"

namespace marsim::timing {
namespace {

// A fake clock that the configurations advance by their cost, plus an
// extra "load" the test chooses per call.
struct FakeMachine {
  double now_s = 0;
  std::vector<std::string> calls;
  std::function<double(const std::string&, size_t)> load_s = [](const std::string&, size_t) { return 0.0; };
  Configuration config(const std::string& name, double cost_s) {
    return {name, [this, name, cost_s] {
              now_s += cost_s + load_s(name, calls.size());
              calls.push_back(name);
            }};
  }
  ProtocolOptions options(int rounds, int repeats) {
    ProtocolOptions o;
    o.rounds = rounds;
    o.repeats = repeats;
    o.min_batch_s = 5e-3;
    o.clock = [this] { return now_s; };
    return o;
  }
};

TEST(TimingProtocol, WarmsSizesBatchesThenInterleavesEveryRound) {
  FakeMachine m;
  const std::vector<Configuration> cs = {m.config("a", 1e-3), m.config("b", 2e-3)};
  const ProtocolResult r = run_protocol(cs, m.options(9, 3));
  // Batches of >= 5 ms: a 1 ms run takes 8 a batch, a 2 ms run 4.
  EXPECT_EQ(r.configs[0].batch_runs, 8);
  EXPECT_EQ(r.configs[1].batch_runs, 4);
  // Warm-up and sizing (untimed): a once, then batches of 1, 2, 4, 8; b once, then 1, 2, 4.
  const size_t warm = (1 + 1 + 2 + 4 + 8) + (1 + 1 + 2 + 4);
  ASSERT_EQ(m.calls.size(), warm + 3 * 9 * (8 + 4));
  // Then round-robin: 8 runs of a, 4 of b, 27 times over.
  for (size_t batch = 0; batch < 27; ++batch) {
    const size_t at = warm + batch * 12;
    for (size_t k = 0; k < 8; ++k) ASSERT_EQ(m.calls[at + k], "a") << batch;
    for (size_t k = 8; k < 12; ++k) ASSERT_EQ(m.calls[at + k], "b") << batch;
  }
  EXPECT_EQ(r.configs[0].repeat_min_s.size(), 3u);
  EXPECT_EQ(r.rounds, 9);
  EXPECT_EQ(r.repeats, 3);
}

TEST(TimingProtocol, TakesTheMinimumOfTheRoundsAndReportsTheSpread) {
  FakeMachine m;
  // Load on every call but one batch of each configuration a repeat: the
  // minima are the bare costs in repeats 1 and 2; in repeat 3 a carries
  // 10 % load throughout.
  const size_t warm = 24;  // a: 1 + 1 + 2 + 4 + 8, b: 1 + 1 + 2 + 4
  m.load_s = [&](const std::string& name, size_t call) {
    if (call < warm) return 0.0;
    const size_t batch = (call - warm) / 12, rep = batch / 9, round = batch % 9;
    if (name == "a" && rep == 2) return 1e-4;
    return round == 4 ? 0.0 : 5e-4;
  };
  const std::vector<Configuration> cs = {m.config("a", 1e-3), m.config("b", 2e-3)};
  const ProtocolResult r = run_protocol(cs, m.options(9, 3));
  EXPECT_NEAR(r.configs[0].repeat_min_s[0], 1e-3, 1e-12);
  EXPECT_NEAR(r.configs[0].repeat_min_s[2], 1.1e-3, 1e-12);
  EXPECT_NEAR(r.configs[1].best_s(), 2e-3, 1e-12);
  EXPECT_NEAR(r.ratio(r.index("b"), r.index("a")), 2.0, 1e-9);
  EXPECT_NEAR(r.configs[0].spread(), 0.1, 1e-9);
  EXPECT_NEAR(r.configs[1].spread(), 0.0, 1e-9);
  // b/a per repeat: 2, 2, 2/1.1.
  EXPECT_NEAR(r.ratio_spread(1, 0), 1.1 - 1.0, 1e-9);
  EXPECT_THROW(r.index("c"), std::out_of_range);
}

TEST(TimingProtocol, SpreadOfValues) {
  EXPECT_EQ(spread_of({}), 0.0);
  EXPECT_EQ(spread_of({3.0}), 0.0);
  EXPECT_DOUBLE_EQ(spread_of({2.0, 3.0, 2.5}), 0.5);
}

// Work the compiler cannot drop or fold: a dependent chain of n
// multiply-adds from a value it cannot know.
volatile double g_seed = 0.5, g_sink = 0;
void busy(long n) {
  double x = g_seed;
  const double m = g_seed + 0.4999;
  for (long i = 0; i < n; ++i) x = x * m + 1e-6;
  g_sink = x;
}

TEST(TimingProtocol, RecoversTheRatioOfRealLoadsLoosely) {
  const std::vector<Configuration> cs = {{"once", [] { busy(200000); }}, {"twice", [] { busy(400000); }}};
  ProtocolOptions o;
  o.rounds = 9;
  o.repeats = 1;
  o.min_batch_s = 2e-3;
  const ProtocolResult r = run_protocol(cs, o);
  const double ratio = r.ratio(1, 0);
  // 2 in an ideal world; the bounds only catch a protocol that measures
  // nothing (about 1) or the wrong thing.
  EXPECT_GT(ratio, 1.3);
  EXPECT_LT(ratio, 3.0);
  EXPECT_GT(r.configs[0].best_s(), 0.0);
}

}  // namespace
}  // namespace marsim::timing
