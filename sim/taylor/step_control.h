// Order and step size of a Taylor step, and zeros of its polynomials.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "sim/taylor/series.h"

namespace marsim::taylor {

enum class StepRule {
  kJorbaZou,     // from the last two coefficients (Jorba and Zou 2005)
  kScottMartini  // fixed-point iteration of thesis eq. 5.6
};

// Order from the tolerance: p = ceil(-ln(eps)/2 + 1) (Jorba and Zou).
inline int order_for_tolerance(double tol) {
  return std::max(2, static_cast<int>(std::ceil(-0.5 * std::log(tol) + 1.0)));
}

// Step size for a series computed to order p, with tolerance tol: each
// state variable i may err by tol * max(1, |x_i|) (absolute and relative
// tolerance tol, as Odeint's error checker), the step is the smallest any
// variable allows.
// The Jorba-Zou step, the safety factor exp(-0.7/(p-1)) given (so a caller
// computes it once, not a step). min_i (eps_i / |c_i|)^(1/q) is
// (min_i eps_i / |c_i|)^(1/q): one power per order instead of one per
// variable and order.
template <class SeriesT, class S>
S jorba_zou_step_size(const SeriesT& s, int p, const S& tol, const S& safety) {
  using std::abs;
  using std::pow;
  const int n = s.tape().num_vars();
  S h_min(HUGE_VAL), r_pm1(HUGE_VAL), r_p(HUGE_VAL);
  for (int i = 0; i < n; ++i) {
    const S* c = s.var(i);
    const S eps = tol * std::max(S(1), S(abs(c[0])));
    const S n_pm1 = abs(c[p - 1]), n_p = abs(c[p]);
    if (n_pm1 > S(0)) r_pm1 = std::min(r_pm1, S(eps / n_pm1));
    if (n_p > S(0)) r_p = std::min(r_p, S(eps / n_p));
  }
  if (r_pm1 < S(HUGE_VAL)) h_min = std::min(h_min, S(pow(r_pm1, S(1) / S(p - 1))));
  if (r_p < S(HUGE_VAL)) h_min = std::min(h_min, S(pow(r_p, S(1) / S(p))));
  return h_min * safety;
}

template <class SeriesT, class S>
S step_size(const SeriesT& s, int p, const S& tol, StepRule rule, const S& previous_step) {
  using std::abs;
  using std::exp;
  using std::pow;
  const int n = s.tape().num_vars();
  S h_min(HUGE_VAL);
  if (rule == StepRule::kJorbaZou) return jorba_zou_step_size(s, p, tol, S(exp(S(-0.7) / S(p - 1))));
  for (int i = 0; i < n; ++i) {
    const S* c = s.var(i);
    const S eps = tol * std::max(S(1), S(abs(c[0])));
    const S n_pm1 = abs(c[p - 1]), n_p = abs(c[p]);
    S h(HUGE_VAL);
    if (rule == StepRule::kJorbaZou) {
      if (n_pm1 > S(0)) h = std::min(h, S(pow(eps / n_pm1, S(1) / S(p - 1))));
      if (n_p > S(0)) h = std::min(h, S(pow(eps / n_p, S(1) / S(p))));
    } else if (n_pm1 > S(0) || n_p > S(0)) {
      // h_{l+1} = (tau / (|X(K-1)| + K |X(K)| h_l))^(1/(K-1))
      h = previous_step > S(0) && std::isfinite(static_cast<double>(previous_step)) ? previous_step
                                                                                     : S(1);
      for (int l = 0; l < 30; ++l) {
        const S next = pow(eps / (n_pm1 + S(p) * n_p * h), S(1) / S(p - 1));
        const bool done = abs(next - h) <= S(1e-6) * h;
        h = next;
        if (done) break;
      }
    }
    h_min = std::min(h_min, h);
  }
  // Safety factors: exp(-0.7/(p-1)) (Jorba and Zou); eta = 0.9 (thesis 5.1.2).
  const S safety = rule == StepRule::kJorbaZou ? S(exp(S(-0.7) / S(p - 1))) : S(0.9);
  return h_min * safety;
}

// First zero of g(tau) = sum_k c[k] tau^k - offset in (0, tmax] crossing in
// direction dir (+1 rising, -1 falling, 0 either). g(0) = 0 counts as being
// on the side g leaves towards, so a step that starts on a bound does not
// stop again at once.
template <class S>
std::optional<S> first_crossing(const S* c, int order, const S& offset, int dir, const S& tmax) {
  using std::abs;
  const S g0 = c[0] - offset;
  // Quick exclusion: |g(0)| exceeds what the other terms can reach.
  S bound(0), tk(1);
  for (int k = 1; k <= order; ++k) {
    tk *= tmax;
    bound += abs(c[k]) * tk;
  }
  if (abs(g0) > bound) return std::nullopt;

  auto g = [&](const S& tau) { return eval_poly(c, order, tau) - offset; };
  auto sign_of = [](const S& v) { return v > S(0) ? 1 : (v < S(0) ? -1 : 0); };
  int s_prev = sign_of(g0);
  if (s_prev == 0) s_prev = sign_of(c[1]);
  constexpr int kSamples = 16;
  S a(0);
  for (int i = 1; i <= kSamples; ++i) {
    const S b = tmax * S(i) / S(kSamples);
    const S gb = g(b);
    const int s_b = sign_of(gb);
    const bool crossed = s_b != s_prev && s_prev != 0 &&
                         (dir == 0 || (dir > 0 && s_prev < 0) || (dir < 0 && s_prev > 0));
    if (crossed) {
      // Safeguarded Newton on [a, b].
      S lo = a, hi = b;
      const int s_lo = s_prev;
      S tau = (lo + hi) / S(2);
      for (int it = 0; it < 100; ++it) {
        const S gt = g(tau);
        const int st = sign_of(gt);
        if (st == 0) return tau;
        if (st == s_lo) lo = tau; else hi = tau;
        const S d = eval_poly_deriv(c, order, tau);
        S next = d != S(0) ? tau - gt / d : (lo + hi) / S(2);
        if (!(next > lo && next < hi)) next = (lo + hi) / S(2);
        if (abs(next - tau) <= S(4) * std::numeric_limits<S>::epsilon() * abs(tau) ||
            hi - lo <= S(4) * std::numeric_limits<S>::epsilon() * abs(hi))
          return s_lo == sign_of(g(next)) ? hi : next;
        tau = next;
      }
      return hi;
    }
    if (s_b != 0) s_prev = s_b;
    a = b;
  }
  return std::nullopt;
}

}  // namespace marsim::taylor
