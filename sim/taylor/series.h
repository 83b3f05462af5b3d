// Taylor coefficients of every node of a tape, order by order.
//
// With x(t0 + tau) = sum_k X(k) tau^k, the state coefficients follow from
// X(k+1) = F(k) / (k+1), F the right-hand side node; each node's coefficient
// of order k comes from the recurrence of its operation (thesis eqs.
// 5.88-5.94, Jorba and Zou 2005), which needs only orders <= k of its
// arguments and orders < k of itself. So one sweep over the tape per order
// gives all coefficients: no hand-derived auxiliary functions.
#pragma once

#include <cmath>
#include <vector>

#include "sim/taylor/tape.h"

namespace marsim::taylor {

namespace detail {

// Coefficient k of w = f * g.
template <class S>
inline S mul(const S* f, const S* g, int k) {
  S s(0);
  for (int j = 0; j <= k; ++j) s += f[j] * g[k - j];
  return s;
}
// Coefficient k of w = f^2.
template <class S>
inline S sqr(const S* f, int k) {
  S s(0);
  for (int j = 0; j < (k + 1) / 2; ++j) s += f[j] * f[k - j];
  s *= S(2);
  if (k % 2 == 0) s += f[k / 2] * f[k / 2];
  return s;
}
// Coefficient k of w = f / g (w[0..k-1] known).
template <class S>
inline S div(const S* f, const S* g, const S* w, int k) {
  S s = f[k];
  for (int j = 1; j <= k; ++j) s -= g[j] * w[k - j];
  return s / g[0];
}
// Coefficient k of w = c / g.
template <class S>
inline S cdiv(const S& c, const S* g, const S* w, int k) {
  S s = k == 0 ? c : S(0);
  for (int j = 1; j <= k; ++j) s -= g[j] * w[k - j];
  return s / g[0];
}
// Coefficient k >= 1 of w = sqrt(f).
template <class S>
inline S sqrt(const S* f, const S* w, int k) {
  S s(0);
  for (int j = 1; j < (k + 1) / 2; ++j) s += w[j] * w[k - j];
  s *= S(2);
  if (k % 2 == 0) s += w[k / 2] * w[k / 2];
  return (f[k] - s) / (S(2) * w[0]);
}
// Coefficient k >= 1 of w = f^alpha (eq. 5.91).
template <class S>
inline S pow(const S* f, const S* w, const S& alpha, int k) {
  S s(0);
  for (int j = 0; j < k; ++j) s += (S(k) * alpha - S(j) * (alpha + S(1))) * f[k - j] * w[j];
  return s / (S(k) * f[0]);
}
// Coefficient k >= 1 of w = exp(f) (eq. 5.92).
template <class S>
inline S exp(const S* f, const S* w, int k) {
  S s(0);
  for (int j = 0; j < k; ++j) s += S(k - j) * w[j] * f[k - j];
  return s / S(k);
}
// Coefficient k >= 1 of w = log(f).
template <class S>
inline S log(const S* f, const S* w, int k) {
  S s(0);
  for (int j = 1; j < k; ++j) s += S(j) * w[j] * f[k - j];
  return (f[k] - s / S(k)) / f[0];
}
// Coefficient k >= 1 of sin(f) from cos(f) (eq. 5.94); of cos(f) from sin(f)
// with the sign flipped (eq. 5.93).
template <class S>
inline S sin_from_cos(const S* f, const S* c, int k) {
  S s(0);
  for (int j = 1; j <= k; ++j) s += S(j) * c[k - j] * f[j];
  return s / S(k);
}

}  // namespace detail

template <class S>
class Series {
 public:
  Series() = default;
  Series(const Tape<S>* tape, int max_order) { reset(tape, max_order); }

  void reset(const Tape<S>* tape, int max_order) {
    tape_ = tape;
    stride_ = max_order + 1;
    c_.assign(static_cast<size_t>(tape->size()) * stride_, S(0));
  }

  int max_order() const { return stride_ - 1; }
  int order() const { return order_; }
  const Tape<S>& tape() const { return *tape_; }

  // Coefficients 0..order of node n.
  const S* coeffs(int n) const { return &c_[static_cast<size_t>(n) * stride_]; }
  const S* var(int i) const { return coeffs(i); }

  // Taylor coefficients of all nodes to `order` about (t0, x0).
  void compute(const S& t0, const S* x0, int order) {
    using std::cos;
    using std::exp;
    using std::log;
    using std::pow;
    using std::sin;
    using std::sqrt;
    order_ = order;
    const auto& nodes = tape_->nodes();
    const int n = static_cast<int>(nodes.size());
    const int nv = tape_->num_vars();
    for (int i = 0; i < n; ++i) {
      S* w = at(i);
      const auto& nd = nodes[i];
      if (nd.op == Op::kVar) {
        w[0] = x0[nd.a];
      } else if (nd.op == Op::kTime || nd.op == Op::kConst) {
        for (int k = 0; k <= order; ++k) w[k] = S(0);
        w[0] = nd.op == Op::kTime ? t0 : nd.c;
        if (nd.op == Op::kTime && order > 0) w[1] = S(1);
      }
    }
    for (int k = 0; k <= order; ++k) {
      for (int i = nv; i < n; ++i) {
        const auto& nd = nodes[i];
        S* w = at(i);
        const S* f = nd.a >= 0 ? at(nd.a) : nullptr;
        switch (nd.op) {
          case Op::kVar:
          case Op::kTime:
          case Op::kConst:
            break;
          case Op::kAdd: w[k] = f[k] + at(nd.b)[k]; break;
          case Op::kSub: w[k] = f[k] - at(nd.b)[k]; break;
          case Op::kMul: w[k] = detail::mul(f, at(nd.b), k); break;
          case Op::kDiv: w[k] = detail::div(f, at(nd.b), w, k); break;
          case Op::kAddC: w[k] = k == 0 ? f[0] + nd.c : f[k]; break;
          case Op::kCSub: w[k] = k == 0 ? nd.c - f[0] : -f[k]; break;
          case Op::kMulC: w[k] = nd.c * f[k]; break;
          case Op::kCDiv: w[k] = detail::cdiv(nd.c, f, w, k); break;
          case Op::kSqr: w[k] = detail::sqr(f, k); break;
          case Op::kSqrt: w[k] = k == 0 ? S(sqrt(f[0])) : detail::sqrt(f, w, k); break;
          case Op::kPow: w[k] = k == 0 ? S(pow(f[0], nd.c)) : detail::pow(f, w, nd.c, k); break;
          case Op::kExp: w[k] = k == 0 ? S(exp(f[0])) : detail::exp(f, w, k); break;
          case Op::kLog: w[k] = k == 0 ? S(log(f[0])) : detail::log(f, w, k); break;
          case Op::kSin:
            w[k] = k == 0 ? S(sin(f[0])) : detail::sin_from_cos(f, at(nd.b), k);
            break;
          case Op::kCos:
            w[k] = k == 0 ? S(cos(f[0])) : -detail::sin_from_cos(f, at(nd.b), k);
            break;
        }
      }
      if (k < order) {
        for (int v = 0; v < nv; ++v) at(v)[k + 1] = at(tape_->deriv(v))[k] / S(k + 1);
      }
    }
  }

 private:
  S* at(int n) { return &c_[static_cast<size_t>(n) * stride_]; }

  const Tape<S>* tape_ = nullptr;
  int stride_ = 1;
  int order_ = 0;
  std::vector<S> c_;
};

// Horner evaluation of sum_k c[k] tau^k, k = 0..order.
template <class S>
S eval_poly(const S* c, int order, const S& tau) {
  S s = c[order];
  for (int k = order - 1; k >= 0; --k) s = s * tau + c[k];
  return s;
}
// Its derivative with respect to tau.
template <class S>
S eval_poly_deriv(const S* c, int order, const S& tau) {
  if (order == 0) return S(0);
  S s = S(order) * c[order];
  for (int k = order - 1; k >= 1; --k) s = s * tau + S(k) * c[k];
  return s;
}

}  // namespace marsim::taylor
