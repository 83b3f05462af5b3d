// recurrences.h's fast forms over lanes (lane_kernel.h's Lane: one flight a
// lane), term for term in the same order with the same association, so a
// lane's coefficients are the scalar kernel's bit for bit where the compiler
// contracts both alike (sim/ensemble's lanes_test checks it): a long sum
// (kMinBlocks or more blocks of rec::vec::kWidth terms) is the scalar
// kernel's vector sum, kept as kWidth lane accumulators in each of two
// alternating sets, then reduced as rec::vec::sum reduces a register; a
// shorter one is series.h's four-accumulator sum.
#pragma once

#include "sim/taylor/compiled/lane_kernel.h"
#include "sim/taylor/compiled/recurrences.h"

namespace marsim::taylor::compiled::lanes::rec {

namespace sums {

using compiled::rec::vec::kMinBlocks;
using compiled::rec::vec::kWidth;

// series.h's detail::dot and wdot, lane by lane.
template <int Lo, int Hi, int K, bool Weighted>
[[gnu::always_inline]] inline Lane four_sums(const Lane* f, const Lane* g) {
  Lane s0 = {}, s1 = {}, s2 = {}, s3 = {};
  int j = Lo;
#pragma GCC unroll 8
  for (; j + 3 <= Hi; j += 4) {
    if constexpr (Weighted) {
      s0 += double(j) * f[j] * g[K - j];
      s1 += double(j + 1) * f[j + 1] * g[K - j - 1];
      s2 += double(j + 2) * f[j + 2] * g[K - j - 2];
      s3 += double(j + 3) * f[j + 3] * g[K - j - 3];
    } else {
      s0 += f[j] * g[K - j];
      s1 += f[j + 1] * g[K - j - 1];
      s2 += f[j + 2] * g[K - j - 2];
      s3 += f[j + 3] * g[K - j - 3];
    }
  }
#pragma GCC unroll 4
  for (; j <= Hi; ++j) {
    if constexpr (Weighted) s0 += double(j) * f[j] * g[K - j];
    else s0 += f[j] * g[K - j];
  }
  return (s0 + s1) + (s2 + s3);
}

// Term M of block B into accumulator set a (a0 for even blocks, a1 odd),
// as rec::vec::blocks forms its register's lane M.
template <int Lo, int Hi, int K, bool Weighted, int B = 0>
[[gnu::always_inline]] inline void blocks(const Lane* f, const Lane* g, Lane* a0, Lane* a1) {
  constexpr int j = Lo + kWidth * B;
  if constexpr (j + kWidth - 1 <= Hi) {
    Lane* a = B % 2 == 0 ? a0 : a1;
#pragma GCC unroll 4
    for (int m = 0; m < kWidth; ++m) {
      Lane t = f[j + m] * g[K - j - m];
      if constexpr (Weighted) t *= double(j + m);
      a[m] += t;
    }
    blocks<Lo, Hi, K, Weighted, B + 1>(f, g, a0, a1);
  }
}

template <int Lo, int Hi, int K, bool Weighted>
[[gnu::always_inline]] inline Lane sum_of_products(const Lane* f, const Lane* g) {
  constexpr int n = Hi >= Lo ? (Hi - Lo + 1) / kWidth : 0, tail = Lo + kWidth * n;
  if constexpr (n < kMinBlocks) {
    return four_sums<Lo, Hi, K, Weighted>(f, g);
  } else {
    Lane a0[kWidth] = {}, a1[kWidth] = {};
    blocks<Lo, Hi, K, Weighted>(f, g, a0, a1);
    Lane v[kWidth];
#pragma GCC unroll 4
    for (int m = 0; m < kWidth; ++m) v[m] = a0[m] + a1[m];
    Lane s;
    if constexpr (kWidth == 4) s = (v[0] + v[2]) + (v[1] + v[3]);  // rec::vec::sum: the halves as vectors
    else s = v[0] + v[1];
#pragma GCC unroll 4
    for (int j = tail; j <= Hi; ++j) s += (Weighted ? double(j) : 1.0) * f[j] * g[K - j];
    return s;
  }
}

}  // namespace sums

template <int Lo, int Hi, int K>
[[gnu::always_inline]] inline Lane dot(const Lane* f, const Lane* g) {
  return sums::sum_of_products<Lo, Hi, K, false>(f, g);
}
template <int Lo, int Hi, int K>
[[gnu::always_inline]] inline Lane wdot(const Lane* f, const Lane* g) {
  return sums::sum_of_products<Lo, Hi, K, true>(f, g);
}

// recurrences.h's forms, each with its known terms first and its fresh
// ones (this order's operands) last, as there.
template <int K>
[[gnu::always_inline]] inline Lane mul(const Lane* f, const Lane* g) {
  const Lane known = dot<1, K - 1, K>(f, g);
  return f[K] * g[0] + (f[0] * g[K] + known);
}
template <int K>
[[gnu::always_inline]] inline Lane sqr(const Lane* f) {
  Lane known = 2.0 * dot<1, (K + 1) / 2 - 1, K>(f, f);
  if constexpr (K % 2 == 0) known += f[K / 2] * f[K / 2];
  return (2.0 * f[0]) * f[K] + known;
}
template <int K>
[[gnu::always_inline]] inline Lane div(const Lane* f, const Lane* g, const Lane* w, Lane r) {
  const Lane known = dot<1, K - 1, K>(g, w);
  return (f[K] - (g[K] * w[0] + known)) * r;
}
template <int K>
[[gnu::always_inline]] inline Lane cdiv(const Lane* g, const Lane* w, Lane r) {
  const Lane known = dot<1, K - 1, K>(g, w);
  return -(g[K] * w[0] + known) * r;
}
template <int K>
[[gnu::always_inline]] inline Lane sqrt(const Lane* f, const Lane* w, Lane r) {
  Lane s = 2.0 * dot<1, (K + 1) / 2 - 1, K>(w, w);
  if constexpr (K % 2 == 0) s += w[K / 2] * w[K / 2];
  return (f[K] - s) * r;
}
template <int K>
[[gnu::always_inline]] inline Lane pow(const Lane* f, const Lane* w, Lane alpha, Lane r) {
  const Lane plain = dot<1, K - 1, K>(w, f), weighted = wdot<1, K - 1, K>(w, f);
  const Lane ka = double(K) * alpha;
  const Lane known = ka * plain - (alpha + 1.0) * weighted;
  return ((ka * w[0]) * f[K] + known) * (1.0 / K) * r;
}
template <int K>
[[gnu::always_inline]] inline Lane wdot_fresh_last(const Lane* f, const Lane* g) {
  const Lane known = wdot<1, K - 1, K>(f, g);
  return (f[K] * (double(K) * g[0]) + known) * (1.0 / K);
}
template <int K>
[[gnu::always_inline]] inline Lane exp(const Lane* f, const Lane* w) {
  return wdot_fresh_last<K>(f, w);
}
template <int K>
[[gnu::always_inline]] inline Lane log(const Lane* f, const Lane* w, Lane r) {
  return (f[K] - wdot<1, K - 1, K>(w, f) * (1.0 / K)) * r;
}
template <int K>
[[gnu::always_inline]] inline Lane sin_from_cos(const Lane* f, const Lane* c) {
  return wdot_fresh_last<K>(f, c);
}

}  // namespace marsim::taylor::compiled::lanes::rec
