// Recording a right-hand side as a decomposition into elementary operations.
//
// Model code is written once as a template over its scalar type. Run with
// `Expr<S>` as that scalar, it does not compute numbers: every operation
// appends a node to a `Tape<S>`, so the tape ends up holding the model as a
// directed acyclic graph of +, -, x, /, square, sqrt, power, exp, log, sin and
// cos (the operations of thesis eqs. 5.88-5.94). `Series<S>` (series.h) then
// runs the Taylor recurrences of those operations over the tape, order by
// order. Constants fold at recording time; identical nodes are shared
// (hash-consing), so the tape is as small as the model allows.
#pragma once

#include <cmath>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

#include "sim/taylor/ops.h"

namespace marsim::taylor {

// A node: an operation (Op, a row of ops.h) on nodes a and b, with constant c.
template <class S>
struct Node {
  Op op;
  std::int32_t a = -1;
  std::int32_t b = -1;
  S c = S(0);
};

template <class S>
class Tape {
 public:
  explicit Tape(int num_vars) : num_vars_(num_vars), derivs_(num_vars, -1) {
    for (int i = 0; i < num_vars; ++i) add(Op::kVar, i, -1, S(0));
  }

  // A new parameter (initial value v); returns its node.
  int new_param(const S& v) {
    const int idx = static_cast<int>(params_.size());
    params_.push_back(v);
    const int node = add(Op::kParam, idx, -1, S(0));
    param_nodes_.push_back(node);
    return node;
  }
  int num_params() const { return static_cast<int>(params_.size()); }
  const std::vector<S>& params() const { return params_; }
  void set_param(int i, const S& v) { params_[i] = v; }

  // Whether node n's series is constant (only order 0 nonzero).
  bool constant_series(int n) const { return constant_[n]; }

  int num_vars() const { return num_vars_; }
  const std::vector<Node<S>>& nodes() const { return nodes_; }
  int size() const { return static_cast<int>(nodes_.size()); }

  // Index of the node that holds d(var i)/dt.
  int deriv(int i) const { return derivs_[i]; }
  void set_deriv(int i, int node) { derivs_[i] = node; }

  // Named intermediate nodes whose Taylor polynomials the caller needs
  // (event functions: altitude, Mach, r.v, ...).
  int add_output(int node) {
    outputs_.push_back(node);
    return static_cast<int>(outputs_.size()) - 1;
  }
  int output(int k) const { return outputs_[k]; }
  int num_outputs() const { return static_cast<int>(outputs_.size()); }

  int time_node() {
    if (time_node_ < 0) time_node_ = add(Op::kTime, -1, -1, S(0));
    return time_node_;
  }

  int constant(const S& c) { return add(Op::kConst, -1, -1, c); }

  // Drops the recording index (hash-consing) once the tape is complete, so
  // copies of it are cheap. Nodes added later are not shared.
  void finish_recording() { index_.clear(); }

  // Appends a node, or returns the identical one already recorded.
  int add(Op op, int a, int b, const S& c) {
    Key key{op, a, b, c};
    auto it = index_.find(key);
    if (it != index_.end()) return it->second;
    nodes_.push_back(Node<S>{op, a, b, c});
    constant_.push_back(op == Op::kConst || op == Op::kParam ||
                        (op != Op::kVar && op != Op::kTime && (a < 0 || constant_[a]) &&
                         (b < 0 || constant_[b])));
    int idx = static_cast<int>(nodes_.size()) - 1;
    index_.emplace(key, idx);
    return idx;
  }

  // sin and cos of the same argument are recorded together: each recurrence
  // needs the other's lower-order coefficients.
  std::pair<int, int> sincos(int a) {
    Key ks{Op::kSin, a, -2, S(0)};
    auto it = index_.find(ks);
    if (it != index_.end()) return {it->second, it->second + 1};
    int s = static_cast<int>(nodes_.size());
    nodes_.push_back(Node<S>{Op::kSin, a, s + 1, S(0)});
    nodes_.push_back(Node<S>{Op::kCos, a, s, S(0)});
    constant_.push_back(constant_[a]);
    constant_.push_back(constant_[a]);
    index_.emplace(ks, s);
    return {s, s + 1};
  }

 private:
  struct Key {
    Op op;
    int a, b;
    S c;
    bool operator<(const Key& o) const {
      if (op != o.op) return op < o.op;
      if (a != o.a) return a < o.a;
      if (b != o.b) return b < o.b;
      return c < o.c;
    }
  };
  int num_vars_;
  std::vector<Node<S>> nodes_;
  std::vector<int> derivs_;
  std::vector<int> outputs_;
  std::vector<S> params_;
  std::vector<int> param_nodes_;
  std::vector<bool> constant_;
  std::map<Key, int> index_;
  int time_node_ = -1;
};

// The recording scalar. A constant (no tape) or a node of a tape.
template <class S>
class Expr {
 public:
  Expr() : c_(0) {}
  template <class T, class = std::enable_if_t<std::is_arithmetic_v<T> ||
                                              std::is_same_v<T, S>>>
  Expr(const T& c) : c_(S(c)) {}  // NOLINT: implicit, constants mix freely
  Expr(Tape<S>* tape, int node) : tape_(tape), node_(node) {}

  static Expr var(Tape<S>* tape, int i) { return Expr(tape, i); }
  static Expr param(Tape<S>* tape, const S& v) { return Expr(tape, tape->new_param(v)); }
  static Expr time(Tape<S>* tape) { return Expr(tape, tape->time_node()); }

  bool is_const() const { return tape_ == nullptr; }
  // A node whose series is constant (a parameter or a function of them).
  bool is_param() const { return tape_ != nullptr && tape_->constant_series(node_); }
  const S& value() const { return c_; }  // constants only
  Tape<S>* tape() const { return tape_; }
  int node() const { return node_; }
  // The node index, recording a constant node when needed.
  int node_on(Tape<S>* t) const { return is_const() ? t->constant(c_) : node_; }

  Expr& operator+=(const Expr& o) { return *this = *this + o; }
  Expr& operator-=(const Expr& o) { return *this = *this - o; }
  Expr& operator*=(const Expr& o) { return *this = *this * o; }
  Expr& operator/=(const Expr& o) { return *this = *this / o; }

  friend Expr operator-(const Expr& a) {
    if (a.is_const()) return Expr(-a.c_);
    return a.unary(Op::kMulC, S(-1));
  }
  friend Expr operator+(const Expr& a, const Expr& b) {
    if (a.is_const() && b.is_const()) return Expr(a.c_ + b.c_);
    if (a.is_const()) return a.c_ == S(0) ? b : b.unary(Op::kAddC, a.c_);
    if (b.is_const()) return b.c_ == S(0) ? a : a.unary(Op::kAddC, b.c_);
    if (a.is_param() != b.is_param())
      return a.is_param() ? binary(Op::kAddP, b, a) : binary(Op::kAddP, a, b);
    return binary(Op::kAdd, a, b);
  }
  friend Expr operator-(const Expr& a, const Expr& b) {
    if (a.is_const() && b.is_const()) return Expr(a.c_ - b.c_);
    if (a.is_const()) return b.unary(Op::kCSub, a.c_);
    if (b.is_const()) return b.c_ == S(0) ? a : a.unary(Op::kAddC, -b.c_);
    if (a.is_param() != b.is_param())
      return a.is_param() ? binary(Op::kPSub, b, a) : binary(Op::kSubP, a, b);
    return binary(Op::kSub, a, b);
  }
  friend Expr operator*(const Expr& a, const Expr& b) {
    if (a.is_const() && b.is_const()) return Expr(a.c_ * b.c_);
    if (a.is_const()) return scale(b, a.c_);
    if (b.is_const()) return scale(a, b.c_);
    if (a.is_param() != b.is_param())
      return a.is_param() ? binary(Op::kMulP, b, a) : binary(Op::kMulP, a, b);
    if (a.node_ == b.node_ && a.tape_ == b.tape_) return a.unary(Op::kSqr, S(0));
    return binary(Op::kMul, a, b);
  }
  friend Expr operator/(const Expr& a, const Expr& b) {
    if (a.is_const() && b.is_const()) return Expr(a.c_ / b.c_);
    if (b.is_const()) return scale(a, S(1) / b.c_);
    if (a.is_const()) return b.unary(Op::kCDiv, a.c_);
    if (a.is_param() != b.is_param())
      return a.is_param() ? binary(Op::kPDiv, b, a) : binary(Op::kDivP, a, b);
    return binary(Op::kDiv, a, b);
  }

  Expr unary(Op op, const S& c) const {
    return Expr(tape_, tape_->add(op, node_, -1, c));
  }

 private:
  static Expr scale(const Expr& a, const S& c) {
    if (c == S(1)) return a;
    if (c == S(0)) return Expr(S(0));
    return a.unary(Op::kMulC, c);
  }
  static Expr binary(Op op, const Expr& a, const Expr& b) {
    if (a.tape_ != b.tape_) throw std::logic_error("taylor::Expr: mixing tapes");
    return Expr(a.tape_, a.tape_->add(op, a.node_, b.node_, S(0)));
  }

  Tape<S>* tape_ = nullptr;
  int node_ = -1;
  S c_ = S(0);
};

// Elementary functions, found by argument-dependent lookup from model code
// that says `using std::sqrt; sqrt(x)`.
template <class S>
Expr<S> sqrt(const Expr<S>& a) {
  using std::sqrt;
  if (a.is_const()) return Expr<S>(S(sqrt(a.value())));
  return a.unary(Op::kSqrt, S(0));
}
template <class S>
Expr<S> exp(const Expr<S>& a) {
  using std::exp;
  if (a.is_const()) return Expr<S>(S(exp(a.value())));
  return a.unary(Op::kExp, S(0));
}
template <class S>
Expr<S> log(const Expr<S>& a) {
  using std::log;
  if (a.is_const()) return Expr<S>(S(log(a.value())));
  return a.unary(Op::kLog, S(0));
}
template <class S, class A, class = std::enable_if_t<std::is_arithmetic_v<A> ||
                                                    std::is_same_v<A, S>>>
Expr<S> pow(const Expr<S>& a, const A& alpha_in) {
  using std::pow;
  const S alpha(alpha_in);
  if (a.is_const()) return Expr<S>(S(pow(a.value(), alpha)));
  if (alpha == S(0)) return Expr<S>(S(1));
  if (alpha == S(1)) return a;
  if (alpha == S(2)) return a * a;
  if (alpha == S(0.5)) return sqrt(a);
  if (alpha == S(-1)) return S(1) / a;
  return a.unary(Op::kPow, alpha);
}
template <class S>
Expr<S> sin(const Expr<S>& a) {
  using std::sin;
  if (a.is_const()) return Expr<S>(S(sin(a.value())));
  return Expr<S>(a.tape(), a.tape()->sincos(a.node()).first);
}
template <class S>
Expr<S> cos(const Expr<S>& a) {
  using std::cos;
  if (a.is_const()) return Expr<S>(S(cos(a.value())));
  return Expr<S>(a.tape(), a.tape()->sincos(a.node()).second);
}

}  // namespace marsim::taylor
