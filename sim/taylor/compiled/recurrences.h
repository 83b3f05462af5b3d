// The recurrences generated kernels call, with the order K a template
// argument. Exact forms are series.h's own (detail::), bit for bit; the fast
// forms differ only in rounding: a quotient's divisor is inverted once per
// step (order 0) instead of divided by at every order, and 1/K is a
// constant. Both are the same formulas, thesis eqs. 5.88-5.94.
#pragma once

#include <cmath>

#include "sim/taylor/compiled/kernel.h"
#include "sim/taylor/series.h"

namespace marsim::taylor::compiled::rec {

using taylor::detail::dot;
using taylor::detail::wdot;

template <int K>
[[gnu::always_inline]] inline double mul(const double* f, const double* g) {
  return dot(f, g, 0, K, K);
}
template <int K>
[[gnu::always_inline]] inline double sqr(const double* f) {
  double s = 2.0 * dot(f, f, 0, (K + 1) / 2 - 1, K);
  if constexpr (K % 2 == 0) s += f[K / 2] * f[K / 2];
  return s;
}
// w = f / g, r = 1 / g[0].
template <int K>
[[gnu::always_inline]] inline double div(const double* f, const double* g, const double* w, double r) {
  return (f[K] - dot(g, w, 1, K, K)) * r;
}
// w = c / g (K >= 1), r = 1 / g[0].
template <int K>
[[gnu::always_inline]] inline double cdiv(const double* g, const double* w, double r) {
  return -dot(g, w, 1, K, K) * r;
}
// w = sqrt(f), r = 1 / (2 w[0]).
template <int K>
[[gnu::always_inline]] inline double sqrt(const double* f, const double* w, double r) {
  double s = 2.0 * dot(w, w, 1, (K + 1) / 2 - 1, K);
  if constexpr (K % 2 == 0) s += w[K / 2] * w[K / 2];
  return (f[K] - s) * r;
}
// w = f^alpha, r = 1 / f[0].
template <int K>
[[gnu::always_inline]] inline double pow(const double* f, const double* w, double alpha, double r) {
  const double plain = dot(w, f, 0, K - 1, K), weighted = wdot(w, f, 0, K - 1, K);
  return (K * alpha * plain - (alpha + 1.0) * weighted) * (1.0 / K) * r;
}
template <int K>
[[gnu::always_inline]] inline double exp(const double* f, const double* w) {
  return wdot(f, w, 1, K, K) * (1.0 / K);
}
// w = log(f), r = 1 / f[0].
template <int K>
[[gnu::always_inline]] inline double log(const double* f, const double* w, double r) {
  return (f[K] - wdot(w, f, 1, K - 1, K) * (1.0 / K)) * r;
}
template <int K>
[[gnu::always_inline]] inline double sin_from_cos(const double* f, const double* c) {
  return wdot(f, c, 1, K, K) * (1.0 / K);
}

}  // namespace marsim::taylor::compiled::rec
