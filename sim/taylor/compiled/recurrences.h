// The recurrences generated kernels call, with the order K a template
// argument: the helpers of the fast forms in the table of operations
// (ops.h says which operation calls which). Exact forms are series.h's own
// (detail::), bit for bit; the fast
// forms differ only in rounding: a quotient's divisor is inverted once per
// step (order 0) instead of divided by at every order, 1/K is a constant,
// and the sums of products run a vector register's width of terms at a
// time (GCC vector extensions: four with AVX, which x86-64-v3 has, two
// with the baseline's SSE2). Both are the same formulas, thesis eqs. 5.88-5.94.
#pragma once

#include <cmath>

#include "sim/taylor/compiled/kernel.h"
#include "sim/taylor/series.h"

namespace marsim::taylor::compiled::rec {

namespace vec {

// A vector register of doubles, loaded from any address a double may
// have: four with AVX (x86-64-v3), else two (SSE2, the x86-64 baseline).
// GCC's vector extensions (any target: without SSE2 GCC splits them).
#ifdef __AVX__
inline constexpr int kWidth = 4;
typedef double V __attribute__((vector_size(32), aligned(8), may_alias));
typedef long long I __attribute__((vector_size(32)));
[[gnu::always_inline]] inline V reversed(V a) { return __builtin_shuffle(a, I{3, 2, 1, 0}); }
typedef double V2 __attribute__((vector_size(16)));
// The halves added as vectors first: four instructions (extract, add,
// unpack, add), not the seven of (a0 + a1) + (a2 + a3).
[[gnu::always_inline]] inline double sum(V a) {
  const V2 s = V2{a[0], a[1]} + V2{a[2], a[3]};
  return s[0] + s[1];
}
template <int J>
[[gnu::always_inline]] inline V weights() { return V{double(J), double(J + 1), double(J + 2), double(J + 3)}; }
#else
inline constexpr int kWidth = 2;
typedef double V __attribute__((vector_size(16), aligned(8), may_alias));
typedef long long I __attribute__((vector_size(16)));
[[gnu::always_inline]] inline V reversed(V a) { return __builtin_shuffle(a, I{1, 0}); }
[[gnu::always_inline]] inline double sum(V a) { return a[0] + a[1]; }
template <int J>
[[gnu::always_inline]] inline V weights() { return V{double(J), double(J + 1)}; }
#endif
// Sums of fewer blocks than this run as series.h's scalar sums (four
// accumulators; here their products may fuse into FMAs): by tsi_vs_rkf78's
// per-sweep figures, vectors from 2 blocks on were slower at orders 10-12,
// and from 3 blocks on the fastest of 2-4.
inline constexpr int kMinBlocks = 3;
[[gnu::always_inline]] inline V load(const double* p) { return *reinterpret_cast<const V*>(p); }

// sum_{j=Lo}^{Hi} w_j f[j] g[K-j] (zero when Hi < Lo), w_j = j when
// Weighted, else 1: blocks of kWidth terms in two vector accumulators
// (alternating, so consecutive blocks do not wait on each other), then the
// rest one by one.
template <int Lo, int Hi, int K, bool Weighted, int B = 0>
[[gnu::always_inline]] inline void blocks(const double* f, const double* g, V& a0, V& a1) {
  constexpr int j = Lo + kWidth * B;
  if constexpr (j + kWidth - 1 <= Hi) {
    V t = load(f + j) * reversed(load(g + K - j - (kWidth - 1)));
    if constexpr (Weighted) t *= weights<j>();
    if constexpr (B % 2 == 0) a0 += t; else a1 += t;
    blocks<Lo, Hi, K, Weighted, B + 1>(f, g, a0, a1);
  }
}
template <int Lo, int Hi, int K, bool Weighted>
[[gnu::always_inline]] inline double sum_of_products(const double* f, const double* g) {
  constexpr int n = Hi >= Lo ? (Hi - Lo + 1) / kWidth : 0, tail = Lo + kWidth * n;
  if constexpr (n < kMinBlocks) {
    return Weighted ? taylor::detail::wdot<double, true>(f, g, Lo, Hi, K)
                    : taylor::detail::dot<double, true>(f, g, Lo, Hi, K);
  } else {
    V a0 = {}, a1 = {};
    blocks<Lo, Hi, K, Weighted>(f, g, a0, a1);
    double s = sum(a0 + a1);
#pragma GCC unroll 4
    for (int j = tail; j <= Hi; ++j) s += (Weighted ? double(j) : 1.0) * f[j] * g[K - j];
    return s;
  }
}

}  // namespace vec

// sum_{j=Lo}^{Hi} f[j] g[K-j], and the same weighted by j.
template <int Lo, int Hi, int K>
[[gnu::always_inline]] inline double dot(const double* f, const double* g) {
  return vec::sum_of_products<Lo, Hi, K, false>(f, g);
}
template <int Lo, int Hi, int K>
[[gnu::always_inline]] inline double wdot(const double* f, const double* g) {
  return vec::sum_of_products<Lo, Hi, K, true>(f, g);
}

// The order of the sums. At order K a node's recurrence reads its
// operands' coefficient K, computed just before it in the same sweep
// ("fresh"), and otherwise only coefficients below K, known since the
// last sweep. Each form below sums the known terms first and adds the one
// or two fresh terms last, so a node waits on its operands only for those
// last one or two multiply-adds, not for its whole sum: the long sums of
// successive nodes (the atmosphere's Horner chains run 8-10 products deep)
// then overlap in the core instead of running one after the other.

template <int K>
[[gnu::always_inline]] inline double mul(const double* f, const double* g) {
  const double known = dot<1, K - 1, K>(f, g);
  return f[K] * g[0] + (f[0] * g[K] + known);
}
template <int K>
[[gnu::always_inline]] inline double sqr(const double* f) {
  double known = 2.0 * dot<1, (K + 1) / 2 - 1, K>(f, f);
  if constexpr (K % 2 == 0) known += f[K / 2] * f[K / 2];
  return (2.0 * f[0]) * f[K] + known;
}
// w = f / g, r = 1 / g[0].
template <int K>
[[gnu::always_inline]] inline double div(const double* f, const double* g, const double* w, double r) {
  const double known = dot<1, K - 1, K>(g, w);
  return (f[K] - (g[K] * w[0] + known)) * r;
}
// w = c / g (K >= 1), r = 1 / g[0].
template <int K>
[[gnu::always_inline]] inline double cdiv(const double* g, const double* w, double r) {
  const double known = dot<1, K - 1, K>(g, w);
  return -(g[K] * w[0] + known) * r;
}
// w = sqrt(f), r = 1 / (2 w[0]) (the sum reads w only below K: all known).
template <int K>
[[gnu::always_inline]] inline double sqrt(const double* f, const double* w, double r) {
  double s = 2.0 * dot<1, (K + 1) / 2 - 1, K>(w, w);
  if constexpr (K % 2 == 0) s += w[K / 2] * w[K / 2];
  return (f[K] - s) * r;
}
// w = f^alpha, r = 1 / f[0]: K alpha sum_{j<K} w_j f_{K-j} - (alpha + 1)
// sum_{j<K} j w_j f_{K-j}, whose one fresh term is j = 0's of the first.
template <int K>
[[gnu::always_inline]] inline double pow(const double* f, const double* w, double alpha, double r) {
  const double plain = dot<1, K - 1, K>(w, f), weighted = wdot<1, K - 1, K>(w, f);
  const double ka = K * alpha;
  const double known = ka * plain - (alpha + 1.0) * weighted;
  return ((ka * w[0]) * f[K] + known) * (1.0 / K) * r;
}
// sum_{j=1}^{K} j f_j g_{K-j} / K, whose fresh term is j = K's.
template <int K>
[[gnu::always_inline]] inline double wdot_fresh_last(const double* f, const double* g) {
  const double known = wdot<1, K - 1, K>(f, g);
  return (f[K] * (double(K) * g[0]) + known) * (1.0 / K);
}
template <int K>
[[gnu::always_inline]] inline double exp(const double* f, const double* w) {
  return wdot_fresh_last<K>(f, w);
}
// w = log(f), r = 1 / f[0] (the sum reads f and w only below K).
template <int K>
[[gnu::always_inline]] inline double log(const double* f, const double* w, double r) {
  return (f[K] - wdot<1, K - 1, K>(w, f) * (1.0 / K)) * r;
}
template <int K>
[[gnu::always_inline]] inline double sin_from_cos(const double* f, const double* c) {
  return wdot_fresh_last<K>(f, c);
}

}  // namespace marsim::taylor::compiled::rec
