// Each Taylor recurrence against the closed-form series of its function, to
// 1e-14 over 25 orders: x(t) = t about t0 = 0 is the time variable, so the
// coefficients of f(t) are f's Maclaurin coefficients.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>
#include <vector>

#include "sim/taylor/compiled/fast_ops.h"
#include "sim/taylor/compiled/kernel.h"
#include "sim/taylor/compiled/signature.h"
#include "sim/taylor/ops.h"
#include "sim/taylor/series.h"
#include "sim/taylor/tape.h"
#include "sim/taylor/test/op_cases.h"

namespace marsim::taylor {
namespace {

constexpr int kOrder = 25;
using E = Expr<double>;

// Records f(t) on a tape with no state variables and returns its series.
std::vector<double> series_of(const std::function<E(const E&)>& f, double t0 = 0.0) {
  Tape<double> tape(0);
  E t = E::time(&tape);
  E y = f(t);
  const int node = y.node_on(&tape);
  Series<double> s(&tape, kOrder);
  s.compute(t0, nullptr, kOrder);
  return std::vector<double>(s.coeffs(node), s.coeffs(node) + kOrder + 1);
}

using test::binom;
using test::fact;

void expect_series(const std::vector<double>& got, const std::function<double(int)>& want,
                   double tol = 1e-14) {
  for (int k = 0; k <= kOrder; ++k) {
    const double w = want(k);
    EXPECT_NEAR(got[k], w, tol * std::max(1.0, std::abs(w))) << "order " << k;
  }
}

TEST(Recurrences, Exp) {
  expect_series(series_of([](const E& t) { return exp(t); }), [](int k) { return 1 / fact(k); });
}

TEST(Recurrences, SinCos) {
  expect_series(series_of([](const E& t) { return sin(t); }), [](int k) {
    return k % 2 == 0 ? 0.0 : ((k / 2) % 2 == 0 ? 1 : -1) / fact(k);
  });
  expect_series(series_of([](const E& t) { return cos(t); }), [](int k) {
    return k % 2 == 1 ? 0.0 : ((k / 2) % 2 == 0 ? 1 : -1) / fact(k);
  });
}

TEST(Recurrences, SinCosOfScaledArgument) {
  // sin(2t + 1): coefficients 2^k sin(1 + k pi/2) / k!
  expect_series(series_of([](const E& t) { return sin(2.0 * t + 1.0); }),
                [](int k) { return std::pow(2.0, k) * std::sin(1.0 + k * M_PI / 2) / fact(k); },
                2e-14);
}

TEST(Recurrences, Reciprocal) {
  expect_series(series_of([](const E& t) { return 1.0 / (1.0 + t); }),
                [](int k) { return k % 2 ? -1.0 : 1.0; });
}

TEST(Recurrences, Sqrt) {
  expect_series(series_of([](const E& t) { return sqrt(1.0 + t); }),
                [](int k) { return binom(0.5, k); });
}

TEST(Recurrences, Power) {
  for (double alpha : {-1.5, 0.3, 2.7, -3.0}) {
    expect_series(series_of([&](const E& t) { return pow(1.0 + t, alpha); }),
                  [&](int k) { return binom(alpha, k); });
  }
}

TEST(Recurrences, Log) {
  expect_series(series_of([](const E& t) { return log(1.0 + t); }),
                [](int k) { return k == 0 ? 0.0 : (k % 2 ? 1.0 : -1.0) / k; });
}

TEST(Recurrences, Square) {
  // (1 + t + t^2)^2 = 1 + 2t + 3t^2 + 2t^3 + t^4
  const auto s = series_of([](const E& t) { E p = 1.0 + t + t * t; return p * p; });
  expect_series(s, [](int k) { return k <= 4 ? std::vector<double>{1, 2, 3, 2, 1}[k] : 0.0; });
}

TEST(Recurrences, ProductOfExpAndSin) {
  // e^t sin t = Im e^{(1+i)t}: coefficients 2^{k/2} sin(k pi/4) / k!
  expect_series(series_of([](const E& t) { return exp(t) * sin(t); }),
                [](int k) { return std::pow(2.0, k / 2.0) * std::sin(k * M_PI / 4) / fact(k); });
}

TEST(Recurrences, QuotientOfExpAndOnePlusT) {
  // e^t/(1+t): coefficients sum_{j<=k} (-1)^(k-j)/j!
  expect_series(series_of([](const E& t) { return exp(t) / (1.0 + t); }), [](int k) {
    double s = 0;
    for (int j = 0; j <= k; ++j) s += ((k - j) % 2 ? -1.0 : 1.0) / fact(j);
    return s;
  });
}

TEST(Recurrences, QuotientOfSqrtAndLog) {
  // sqrt(1+t) * log(1+t), by the Cauchy product of the two known series.
  expect_series(series_of([](const E& t) { return sqrt(1.0 + t) * log(1.0 + t); }), [](int k) {
    double s = 0;
    for (int j = 1; j <= k; ++j) s += ((j % 2) ? 1.0 : -1.0) / j * binom(0.5, k - j);
    return s;
  });
}

TEST(Recurrences, ExpansionAboutNonzeroPoint) {
  // exp(t) about t0 = 0.7: e^0.7 / k!
  expect_series(series_of([](const E& t) { return exp(t); }, 0.7),
                [](int k) { return std::exp(0.7) / fact(k); });
}

TEST(Tape, FoldsConstantsAndSharesNodes) {
  Tape<double> tape(1);
  E x = E::var(&tape, 0);
  E a = sqrt(x * x + 2.0 * 3.0);
  E b = sqrt(x * x + 6.0);
  EXPECT_EQ(a.node(), b.node());
  E c = sin(x), d = cos(x);
  EXPECT_EQ(d.node(), c.node() + 1);
  // var, sqr, addc, sqrt, sin, cos
  EXPECT_EQ(tape.size(), 6);
}

TEST(Series, StateVariablesFollowTheirDerivatives) {
  // x' = -x (exp(-t)), y' = x (1 - exp(-t)).
  Tape<double> tape(2);
  E x = E::var(&tape, 0);
  tape.set_deriv(0, (-x).node_on(&tape));
  tape.set_deriv(1, x.node_on(&tape));
  Series<double> s(&tape, kOrder);
  const double x0[2] = {1.0, 0.0};
  s.compute(0.0, x0, kOrder);
  for (int k = 0; k <= kOrder; ++k) {
    const double ek = (k % 2 ? -1.0 : 1.0) / fact(k);
    EXPECT_NEAR(s.var(0)[k], ek, 1e-15);
    EXPECT_NEAR(s.var(1)[k], k == 0 ? 0.0 : -ek, 1e-15);
  }
}


// The table of operations (ops.h), every row with a recurrence in its
// three forms: the interpreter's (series.h), the fast form compiled from
// the table (compiled/fast_ops.h), and the generated kernels of the cases'
// tape (gen_op_kernels, fast and exact, by the same emitter as the
// flight's), each against the case's closed form, and against each other.

using test::op_cases;
using test::OpCase;
constexpr int kTableOrder = compiled::kMaxOrder;

// A case's coefficients 0..kTableOrder in `form`, to 1e-14 relative.
void expect_case(const OpCase& c, const double* got, const char* form) {
  for (int k = 0; k <= kTableOrder; ++k) {
    const double w = c.want(k);
    EXPECT_NEAR(got[k], w, 1e-14 * std::abs(w) + 1e-300)
        << op_info(c.op).name << " (" << c.what << ") " << form << " order " << k;
  }
}

TEST(OpTable, EveryOperationWithARecurrenceHasACaseOfItsOwn) {
  const auto tape = test::record_op_cases();
  std::vector<int> cases(kNumOps, 0);
  const auto all = op_cases();
  for (size_t i = 0; i < all.size(); ++i) {
    const auto& nd = tape->nodes()[tape->output(static_cast<int>(i))];
    EXPECT_EQ(nd.op, all[i].op) << all[i].what << " records " << op_info(nd.op).name;
    ++cases[static_cast<int>(all[i].op)];
    // The arity is what the node uses: operands a, b are nodes before it.
    const int arity = op_info(nd.op).arity;
    EXPECT_EQ(nd.a >= 0 && nd.a < tape->output(static_cast<int>(i)), arity >= 1) << all[i].what;
    EXPECT_EQ(nd.b >= 0, arity >= 2) << all[i].what;
  }
  for (int op = 0; op < kNumOps; ++op)
    EXPECT_EQ(cases[op], is_leaf(Op(op)) ? 0 : 1) << kOps[op].name;
}

TEST(OpTable, TheInterpreterGivesEveryCaseItsClosedForm) {
  const auto tape = test::record_op_cases();
  Series<double> s(tape.get(), kTableOrder);
  s.compute(0.0, nullptr, kTableOrder);
  const auto all = op_cases();
  for (size_t i = 0; i < all.size(); ++i) expect_case(all[i], s.coeffs(tape->output(static_cast<int>(i))), "interpreter");
}

// The fast form of node n's row, orders 1..kTableOrder, from the
// interpreter's rows of its operands and its own order 0.
template <int... K>
std::vector<double> fast_row(const Tape<double>& tape, const Series<double>& s, int n,
                             std::integer_sequence<int, K...>) {
  const auto& nd = tape.nodes()[n];
  std::vector<double> w(compiled::kStride, 0.0);
  w[0] = s.coeffs(n)[0];
  const double* f = nd.a >= 0 ? s.coeffs(nd.a) : nullptr;
  const double* g = nd.b >= 0 ? s.coeffs(nd.b) : nullptr;
  const double r = compiled::fast_reciprocal(nd.op, w.data(), f, g);
  ((w[K + 1] = compiled::fast_coefficient<K + 1>(nd.op, w.data(), f, g, nd.c, r)), ...);
  return w;
}

TEST(OpTable, TheFastFormsGiveEveryCaseItsClosedFormAndTheInterpretersToRounding) {
  const auto tape = test::record_op_cases();
  Series<double> s(tape.get(), kTableOrder);
  s.compute(0.0, nullptr, kTableOrder);
  const auto all = op_cases();
  for (size_t i = 0; i < all.size(); ++i) {
    const int n = tape->output(static_cast<int>(i));
    const auto w = fast_row(*tape, s, n, std::make_integer_sequence<int, kTableOrder>{});
    expect_case(all[i], w.data(), "fast form");
    for (int k = 0; k <= kTableOrder; ++k)
      EXPECT_NEAR(w[k], s.coeffs(n)[k], 1e-14 * std::abs(s.coeffs(n)[k]) + 1e-300)
          << all[i].what << " order " << k;
  }
}

}  // namespace
namespace compiled::op_cases_fast {
int num_kernels();
const Kernel& kernel(int i);
}  // namespace compiled::op_cases_fast
namespace compiled::op_cases_exact {
int num_kernels();
const Kernel& kernel(int i);
}  // namespace compiled::op_cases_exact
namespace {

// Every row of the cases' tape by a generated kernel, orders 0..kTableOrder.
std::vector<double> run_kernel(const compiled::Kernel& k, const Tape<double>& tape) {
  std::vector<double> rows(static_cast<size_t>(tape.size()) * compiled::kStride, 0.0), kc, inv(k.num_inv + 1);
  for (const auto& nd : tape.nodes()) kc.push_back(nd.c);
  const auto c = reinterpret_cast<compiled::Rows>(rows.data());
  k.sweep0(c, kc.data(), tape.params().data(), inv.data(), 0.0);
  for (int order = 1; order <= kTableOrder; ++order) k.sweep[order](c, kc.data(), inv.data());
  return rows;
}

TEST(OpTable, TheGeneratedKernelsGiveEveryCaseItsClosedFormTheExactOneBitForBitTheInterpreters) {
  const auto tape = test::record_op_cases();
  ASSERT_EQ(compiled::op_cases_fast::num_kernels(), 1);
  ASSERT_EQ(compiled::op_cases_exact::num_kernels(), 1);
  const compiled::Kernel& fast = compiled::op_cases_fast::kernel(0);
  const compiled::Kernel& exact = compiled::op_cases_exact::kernel(0);
  ASSERT_EQ(fast.signature, compiled::tape_signature(*tape));
  ASSERT_EQ(exact.signature, fast.signature);
  ASSERT_EQ(fast.num_nodes, tape->size());
  const auto fr = run_kernel(fast, *tape), er = run_kernel(exact, *tape);
  Series<double> s(tape.get(), kTableOrder);
  s.compute(0.0, nullptr, kTableOrder);
  const auto all = op_cases();
  for (size_t i = 0; i < all.size(); ++i) {
    const int n = tape->output(static_cast<int>(i));
    const double* f = &fr[static_cast<size_t>(n) * compiled::kStride];
    const double* e = &er[static_cast<size_t>(n) * compiled::kStride];
    expect_case(all[i], f, "fast kernel");
    expect_case(all[i], e, "exact kernel");
    for (int k = 0; k <= kTableOrder; ++k) {
      EXPECT_EQ(e[k], s.coeffs(n)[k]) << all[i].what << " order " << k;
      EXPECT_NEAR(f[k], s.coeffs(n)[k], 1e-14 * std::abs(s.coeffs(n)[k]) + 1e-300)
          << all[i].what << " order " << k;
    }
  }
}

}  // namespace
}  // namespace marsim::taylor
