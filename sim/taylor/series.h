// Taylor coefficients of every node of a tape, order by order.
//
// With x(t0 + tau) = sum_k X(k) tau^k, the state coefficients follow from
// X(k+1) = F(k) / (k+1), F the right-hand side node; each node's coefficient
// of order k comes from the recurrence of its operation (its row of ops.h,
// whose order0 and exact forms call the helpers below; thesis eqs.
// 5.88-5.94, Jorba and Zou 2005), which needs only orders <= k of its
// arguments and orders < k of itself. So one sweep over the tape per order
// gives all coefficients: no hand-derived auxiliary functions.
#pragma once

#include <cmath>
#include <type_traits>
#include <vector>

#include "sim/taylor/tape.h"

namespace marsim::taylor {

// a * b, never fused with a following addition into an FMA: the product
// leaves through an empty asm in a register, which the compiler cannot
// see through (-ffp-contract=fast and -march=x86-64-v3 would fuse it).
// On x86 only where the ISA has FMA: without, there is nothing to fuse
// into, and the asm cost the baseline interpreter 40 % of its speed (it
// kept GCC from vectorising its sums; docs/tsi.md, "Instruction sets").
template <class S>
inline S unfused_mul(const S& a, const S& b) {
  S p = a * b;
  if constexpr (std::is_same_v<S, double>) {
#if defined(__x86_64__) || defined(__i386__)
#if defined(__FMA__) || defined(__FMA4__)
    asm("" : "+x"(p));
#endif
#else
    asm("" : "+m"(p));
#endif
  }
  return p;
}

namespace detail {

// A term of a sum, a * b: in the exact forms (Fusable false: the
// interpreter's and the generated exact kernels') never fused with the sum
// into an FMA (unfused_mul), so that they round the same in every
// instruction set, at every optimisation level and under any
// -ffp-contract; the fast kernels' short sums (compiled/recurrences.h) let
// the compiler fuse.
template <bool Fusable, class S>
[[gnu::always_inline]] inline S term(const S& a, const S& b) {
  if constexpr (Fusable) return a * b;
  else return unfused_mul(a, b);
}

// sum_{j=lo}^{hi} f[j] g[k-j], with four partial sums (the additions are
// the latency bound of a single running sum).
template <class S, bool Fusable = false>
[[gnu::always_inline]] inline S dot(const S* f, const S* g, int lo, int hi, int k) {
  S s0(0), s1(0), s2(0), s3(0);
  int j = lo;
  for (; j + 3 <= hi; j += 4) {
    s0 += term<Fusable>(f[j], g[k - j]);
    s1 += term<Fusable>(f[j + 1], g[k - j - 1]);
    s2 += term<Fusable>(f[j + 2], g[k - j - 2]);
    s3 += term<Fusable>(f[j + 3], g[k - j - 3]);
  }
  for (; j <= hi; ++j) s0 += term<Fusable>(f[j], g[k - j]);
  return (s0 + s1) + (s2 + s3);
}
// sum_{j=lo}^{hi} j f[j] g[k-j].
template <class S, bool Fusable = false>
[[gnu::always_inline]] inline S wdot(const S* f, const S* g, int lo, int hi, int k) {
  S s0(0), s1(0), s2(0), s3(0);
  int j = lo;
  for (; j + 3 <= hi; j += 4) {
    s0 += term<Fusable>(S(j) * f[j], g[k - j]);
    s1 += term<Fusable>(S(j + 1) * f[j + 1], g[k - j - 1]);
    s2 += term<Fusable>(S(j + 2) * f[j + 2], g[k - j - 2]);
    s3 += term<Fusable>(S(j + 3) * f[j + 3], g[k - j - 3]);
  }
  for (; j <= hi; ++j) s0 += term<Fusable>(S(j) * f[j], g[k - j]);
  return (s0 + s1) + (s2 + s3);
}

// Coefficient k of w = f * g.
template <class S>
inline S mul(const S* f, const S* g, int k) {
  return dot(f, g, 0, k, k);
}
// Coefficient k of w = f^2.
template <class S>
inline S sqr(const S* f, int k) {
  S s = unfused_mul(S(2), dot(f, f, 0, (k + 1) / 2 - 1, k));
  if (k % 2 == 0) s += unfused_mul(f[k / 2], f[k / 2]);
  return s;
}
// Coefficient k of w = f / g (w[0..k-1] known).
template <class S>
inline S div(const S* f, const S* g, const S* w, int k) {
  return (f[k] - dot(g, w, 1, k, k)) / g[0];
}
// Coefficient k of w = c / g.
template <class S>
inline S cdiv(const S& c, const S* g, const S* w, int k) {
  return ((k == 0 ? c : S(0)) - dot(g, w, 1, k, k)) / g[0];
}
// Coefficient k >= 1 of w = sqrt(f).
template <class S>
inline S sqrt(const S* f, const S* w, int k) {
  S s = unfused_mul(S(2), dot(w, w, 1, (k + 1) / 2 - 1, k));
  if (k % 2 == 0) s += unfused_mul(w[k / 2], w[k / 2]);
  return (f[k] - s) / (S(2) * w[0]);
}
// Coefficient k >= 1 of w = f^alpha (eq. 5.91):
// sum_{j<k} (k alpha - j (alpha + 1)) f[k-j] w[j] / (k f[0]).
template <class S>
inline S pow(const S* f, const S* w, const S& alpha, int k) {
  const S plain = dot(w, f, 0, k - 1, k), weighted = wdot(w, f, 0, k - 1, k);
  return (unfused_mul(S(k) * alpha, plain) - unfused_mul(alpha + S(1), weighted)) / (S(k) * f[0]);
}
// Coefficient k >= 1 of w = exp(f) (eq. 5.92): sum_{i=1}^{k} i f[i] w[k-i] / k.
template <class S>
inline S exp(const S* f, const S* w, int k) {
  return wdot(f, w, 1, k, k) / S(k);
}
// Coefficient k >= 1 of w = log(f).
template <class S>
inline S log(const S* f, const S* w, int k) {
  return (f[k] - wdot(w, f, 1, k - 1, k) / S(k)) / f[0];
}
// Coefficient k >= 1 of sin(f) from cos(f) (eq. 5.94); of cos(f) from sin(f)
// with the sign flipped (eq. 5.93).
template <class S>
inline S sin_from_cos(const S* f, const S* c, int k) {
  return wdot(f, c, 1, k, k) / S(k);
}

}  // namespace detail

// The elementary functions of the table's order-0 forms, for any scalar
// (std:: for double, found by argument-dependent lookup for float128).
namespace fn {
template <class S>
S sqrt(const S& x) { using std::sqrt; return S(sqrt(x)); }
template <class S>
S pow(const S& x, const S& alpha) { using std::pow; return S(pow(x, alpha)); }
template <class S>
S exp(const S& x) { using std::exp; return S(exp(x)); }
template <class S>
S log(const S& x) { using std::log; return S(log(x)); }
template <class S>
S sin(const S& x) { using std::sin; return S(sin(x)); }
template <class S>
S cos(const S& x) { using std::cos; return S(cos(x)); }
}  // namespace fn

template <class S>
class Series {
 public:
  Series() = default;
  Series(const Tape<S>* tape, int max_order) { reset(tape, max_order); }

  void reset(const Tape<S>* tape, int max_order) {
    tape_ = tape;
    stride_ = max_order + 1;
    c_.assign(static_cast<size_t>(tape->size()) * stride_, S(0));
    // The program: every node that is not a leaf, in tape order; nodes with
    // a constant series only at order 0.
    prog0_.clear();
    progk_.clear();
    leaves_.clear();
    const auto& nodes = tape->nodes();
    for (int i = tape->num_vars(); i < tape->size(); ++i) {
      const auto& nd = nodes[i];
      if (is_leaf(nd.op)) {  // kVar nodes are the first num_vars
        leaves_.push_back(i);
        continue;
      }
      Instr in{nd.op, static_cast<size_t>(i) * stride_,
               nd.a >= 0 ? static_cast<size_t>(nd.a) * stride_ : 0,
               nd.b >= 0 ? static_cast<size_t>(nd.b) * stride_ : 0, nd.c};
      prog0_.push_back(in);
      if (!tape->constant_series(i)) progk_.push_back(in);
    }
  }

  int max_order() const { return stride_ - 1; }
  int order() const { return order_; }
  const Tape<S>& tape() const { return *tape_; }

  // Coefficients 0..order of node n.
  const S* coeffs(int n) const { return &c_[static_cast<size_t>(n) * stride_]; }
  const S* var(int i) const { return coeffs(i); }

  // Taylor coefficients of all nodes to `order` about (t0, x0).
  void compute(const S& t0, const S* x0, int order) {
    order_ = order;
    const auto& nodes = tape_->nodes();
    const auto& params = tape_->params();
    const int nv = tape_->num_vars();
    S* base = c_.data();
    for (int v = 0; v < nv; ++v) base[static_cast<size_t>(v) * stride_] = x0[v];
    for (int i : leaves_) {
      const auto& nd = nodes[i];
      S* w = base + static_cast<size_t>(i) * stride_;
      if (nd.op == Op::kTime) {
        w[0] = t0;
        if (order > 0) w[1] = S(1);
      } else {
        w[0] = nd.op == Op::kParam ? params[nd.a] : nd.c;
      }
    }
    for (const Instr& in : prog0_) run<true>(in, base, 0);
    for (int k = 0; k < order;) {
      for (int v = 0; v < nv; ++v)
        base[static_cast<size_t>(v) * stride_ + k + 1] =
            base[static_cast<size_t>(tape_->deriv(v)) * stride_ + k] / S(k + 1);
      ++k;
      for (const Instr& in : progk_) run<false>(in, base, k);
    }
  }

 private:
  struct Instr {
    Op op;
    size_t w, a, b;  // offsets of the node and its arguments in c_
    S c;
  };

  // Coefficient K of a node: for K = 0 (Zero) the table's order0 form, for
  // K >= 1 its exact form (ops.h), in the names the table uses.
  template <bool Zero>
  static void run(const Instr& in, S* base, [[maybe_unused]] int K) {
    namespace d = detail;
    S* W = base + in.w;
    [[maybe_unused]] const S* F = base + in.a;
    [[maybe_unused]] const S* G = base + in.b;
    [[maybe_unused]] const S& C = in.c;
    switch (in.op) {
#define MARSIM_TAYLOR_RUN(name, arity, order0, exact, fast, reciprocal) \
  case Op::name:                                                        \
    if constexpr (arity > 0) {                                          \
      if constexpr (Zero) W[0] = order0;                                \
      else W[K] = exact;                                                \
    }                                                                   \
    break;
      MARSIM_TAYLOR_OPS(MARSIM_TAYLOR_RUN)
#undef MARSIM_TAYLOR_RUN
    }
  }

  const Tape<S>* tape_ = nullptr;
  int stride_ = 1;
  int order_ = 0;
  std::vector<S> c_;
  std::vector<Instr> prog0_, progk_;
  std::vector<int> leaves_;
};

// Horner evaluation of sum_k c[k] tau^k, k = 0..order. In double without
// FMA in every instruction set the propagators are built for (docs/tsi.md,
// "Instruction sets"): a step's end state is then the same function of its
// coefficients in every ISA, so the logged polynomials chain bit for bit
// when the log check and the trajectory writer (baseline) evaluate them.
template <class S>
S eval_poly(const S* c, int order, const S& tau) {
  S s = c[order];
  for (int k = order - 1; k >= 0; --k) s = unfused_mul(s, tau) + c[k];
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
