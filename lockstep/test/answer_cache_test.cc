// The participants' answer cache: one answer per frame, bounded, and safe
// for frames far behind or ahead of the ones it holds.
#include "lockstep/answer_cache.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace marsim::lockstep
