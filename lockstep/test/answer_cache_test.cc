// The participants' answer cache: one answer per frame, bounded, and safe
// for frames far behind or ahead of the ones it holds.
#include "lockstep/answer_cache.h"
#include "lockstep/participant.h"

#include <gtest/gtest.h>

#include <limits>

namespace marsim::lockstep {
namespace {

TEST(AnswerCache, AnswersEachFrameOnceAndResendsTheSame) {
  AnswerCache<int> cache(4);
  int made = 0;
  auto make = [&] { return ++made * 10; };
  EXPECT_EQ(cache.answer(0, make), 10);
  EXPECT_EQ(cache.answer(1, make), 20);
  EXPECT_EQ(cache.answer(0, make), 10);  // a resent tick: the same answer, not made again
  EXPECT_EQ(made, 2);
  ASSERT_NE(cache.find(1), nullptr);
  EXPECT_EQ(*cache.find(1), 20);
  EXPECT_EQ(cache.find(2), nullptr);
}

TEST(AnswerCache, KeepsOnlyTheNewestWindow) {
  AnswerCache<int> cache(3);
  for (int k = 0; k < 10; ++k) cache.answer(k, [k] { return k; });
  EXPECT_EQ(cache.size(), 3u);
  EXPECT_EQ(cache.find(6), nullptr);
  for (int k = 7; k < 10; ++k) ASSERT_NE(cache.find(k), nullptr);
}

// A frame older than everything held (a stale or forged tick) gets an
// answer but is not stored: storing it and then evicting the smallest
// frame would evict the answer just made.
TEST(AnswerCache, AnOldFrameWhenFullIsAnsweredNotStored) {
  AnswerCache<int> cache(3);
  for (int k = 100; k < 103; ++k) cache.answer(k, [k] { return k; });
  EXPECT_EQ(cache.answer(5, [] { return 5; }), 5);
  EXPECT_EQ(cache.size(), 3u);
  EXPECT_EQ(cache.find(5), nullptr);
  EXPECT_NE(cache.find(100), nullptr);
}

TEST(AnswerCache, AFrameFarAheadEvictsTheOldest) {
  AnswerCache<int> cache(3);
  for (int k = 0; k < 3; ++k) cache.answer(k, [k] { return k; });
  EXPECT_EQ(cache.answer(1000000, [] { return 7; }), 7);
  EXPECT_EQ(cache.size(), 3u);
  EXPECT_EQ(cache.find(0), nullptr);
  ASSERT_NE(cache.find(1000000), nullptr);
}

// The participants' tick window: the clock ticks k+1 only after every
// participant answered k, so only the next frame can be new; late copies
// within kTickWindow are taken (and answered from the cache, which holds
// more); anything else is not the run's.
TEST(TickWindow, TakesTheNextFrameAndLateCopiesOnly) {
  EXPECT_TRUE(tick_in_window(0, -1));    // the first frame after the handshake
  EXPECT_FALSE(tick_in_window(1, -1));
  EXPECT_FALSE(tick_in_window(-2, -1));
  EXPECT_TRUE(tick_in_window(41, 40));
  EXPECT_TRUE(tick_in_window(40, 40));
  EXPECT_TRUE(tick_in_window(40 - kTickWindow, 40));
  EXPECT_FALSE(tick_in_window(40 - kTickWindow - 1, 40));
  EXPECT_FALSE(tick_in_window(42, 40));
  EXPECT_FALSE(tick_in_window(std::numeric_limits<std::int64_t>::max(), 40));
  EXPECT_FALSE(tick_in_window(std::numeric_limits<std::int64_t>::min(), 40));
  EXPECT_LT(kTickWindow, 64);  // the answer cache's default window
}

}  // namespace
}  // namespace marsim::lockstep
