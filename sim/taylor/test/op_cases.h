// One case per operation of the table (ops.h) that has a recurrence: a
// function of t whose last node is that operation, with its Maclaurin
// coefficients in closed form. x(t) = t about t0 = 0 is the time variable,
// so the coefficients of f(t) are f's Maclaurin coefficients. p is a
// parameter (a constant series) of value kParamValue.
//
// All the cases are recorded on one tape (record_op_cases), each case's
// node an output of it, so a generated kernel of that tape runs every row
// of the table (gen_op_kernels.cc; recurrences_test).
#pragma once

#include <cmath>
#include <functional>
#include <memory>
#include <vector>

#include "sim/taylor/tape.h"

namespace marsim::taylor::test {

using E = Expr<double>;
inline constexpr double kParamValue = 2.5;

struct OpCase {
  Op op;           // the operation of the case's node
  const char* what;
  std::function<E(const E& t, const E& p)> f;
  std::function<double(int)> want;  // coefficient k
};

inline double fact(int k) { return std::tgamma(k + 1.0); }
inline double binom(double alpha, int k) {  // generalised binomial coefficient
  double c = 1;
  for (int j = 0; j < k; ++j) c *= (alpha - j) / (j + 1);
  return c;
}
inline double alt(int k) { return k % 2 ? -1.0 : 1.0; }  // 1 / (1 + t)
// e^t / (1 + t): sum_{j<=k} (-1)^(k-j) / j!
inline double exp_over_1pt(int k) {
  double s = 0;
  for (int j = 0; j <= k; ++j) s += alt(k - j) / fact(j);
  return s;
}
// sin t (odd) or cos t (even) coefficient
inline double sin_k(int k) { return k % 2 == 0 ? 0.0 : ((k / 2) % 2 == 0 ? 1 : -1) / fact(k); }
inline double cos_k(int k) { return k % 2 == 1 ? 0.0 : ((k / 2) % 2 == 0 ? 1 : -1) / fact(k); }

inline std::vector<OpCase> op_cases() {
  const double P = kParamValue;
  auto A = [](const E& t) { return exp(t); };         // 1 / k!
  auto B = [](const E& t) { return 1.0 / (1.0 + t); };  // (-1)^k
  return {
      {Op::kAdd, "e^t + 1/(1+t)", [=](const E& t, const E&) { return A(t) + B(t); },
       [](int k) { return 1 / fact(k) + alt(k); }},
      {Op::kSub, "e^t - 1/(1+t)", [=](const E& t, const E&) { return A(t) - B(t); },
       [](int k) { return 1 / fact(k) - alt(k); }},
      {Op::kMul, "e^t * 1/(1+t)", [=](const E& t, const E&) { return A(t) * B(t); }, exp_over_1pt},
      {Op::kDiv, "e^t / (1+t)", [=](const E& t, const E&) { return A(t) / (1.0 + t); }, exp_over_1pt},
      {Op::kAddC, "e^t + 2", [=](const E& t, const E&) { return A(t) + 2.0; },
       [](int k) { return 1 / fact(k) + (k == 0 ? 2.0 : 0.0); }},
      {Op::kCSub, "2 - e^t", [=](const E& t, const E&) { return 2.0 - A(t); },
       [](int k) { return (k == 0 ? 2.0 : 0.0) - 1 / fact(k); }},
      {Op::kMulC, "3 e^t", [=](const E& t, const E&) { return 3.0 * A(t); }, [](int k) { return 3 / fact(k); }},
      {Op::kCDiv, "3/(1+t)", [](const E& t, const E&) { return 3.0 / (1.0 + t); }, [](int k) { return 3 * alt(k); }},
      {Op::kSqr, "(e^t)^2", [=](const E& t, const E&) { const E a = A(t); return a * a; },
       [](int k) { return std::pow(2.0, k) / fact(k); }},
      {Op::kSqrt, "sqrt(1+t)", [](const E& t, const E&) { return sqrt(1.0 + t); }, [](int k) { return binom(0.5, k); }},
      {Op::kPow, "(1+t)^-1.5", [](const E& t, const E&) { return pow(1.0 + t, -1.5); },
       [](int k) { return binom(-1.5, k); }},
      {Op::kExp, "e^(2t)", [](const E& t, const E&) { return exp(2.0 * t); },
       [](int k) { return std::pow(2.0, k) / fact(k); }},
      {Op::kLog, "log(1+t)", [](const E& t, const E&) { return log(1.0 + t); },
       [](int k) { return k == 0 ? 0.0 : -alt(k) / k; }},
      {Op::kSin, "sin t", [](const E& t, const E&) { return sin(t); }, sin_k},
      {Op::kCos, "cos t", [](const E& t, const E&) { return cos(t); }, cos_k},
      {Op::kAddP, "e^t + p", [=](const E& t, const E& p) { return A(t) + p; },
       [=](int k) { return 1 / fact(k) + (k == 0 ? P : 0.0); }},
      {Op::kSubP, "e^t - p", [=](const E& t, const E& p) { return A(t) - p; },
       [=](int k) { return 1 / fact(k) - (k == 0 ? P : 0.0); }},
      {Op::kPSub, "p - e^t", [=](const E& t, const E& p) { return p - A(t); },
       [=](int k) { return (k == 0 ? P : 0.0) - 1 / fact(k); }},
      {Op::kMulP, "p e^t", [=](const E& t, const E& p) { return p * A(t); }, [=](int k) { return P / fact(k); }},
      {Op::kDivP, "e^t / p", [=](const E& t, const E& p) { return A(t) / p; }, [=](int k) { return 1 / fact(k) / P; }},
      {Op::kPDiv, "p / (1+t)", [=](const E& t, const E& p) { return p / (1.0 + t); }, [=](int k) { return P * alt(k); }},
  };
}

// Every case on one tape (no state variables, the time and one parameter),
// case i's node output i.
inline std::unique_ptr<Tape<double>> record_op_cases() {
  auto tape = std::make_unique<Tape<double>>(0);
  const E t = E::time(tape.get());
  const E p = E::param(tape.get(), kParamValue);
  for (const OpCase& c : op_cases()) tape->add_output(c.f(t, p).node_on(tape.get()));
  tape->finish_recording();
  return tape;
}

}  // namespace marsim::taylor::test
