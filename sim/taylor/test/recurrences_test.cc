// Each Taylor recurrence against the closed-form series of its function, to
// 1e-14 over 25 orders: x(t) = t about t0 = 0 is the time variable, so the
// coefficients of f(t) are f's Maclaurin coefficients.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "sim/taylor/series.h"
#include "sim/taylor/tape.h"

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

double binom(double alpha, int k) {  // generalised binomial coefficient
  double c = 1;
  for (int j = 0; j < k; ++j) c *= (alpha - j) / (j + 1);
  return c;
}

void expect_series(const std::vector<double>& got, const std::function<double(int)>& want,
                   double tol = 1e-14) {
  for (int k = 0; k <= kOrder; ++k) {
    const double w = want(k);
    EXPECT_NEAR(got[k], w, tol * std::max(1.0, std::abs(w))) << "order " << k;
  }
}

double fact(int k) { return std::tgamma(k + 1.0); }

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

}  // namespace
}  // namespace marsim::taylor
