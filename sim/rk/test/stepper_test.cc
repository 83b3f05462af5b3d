// The Runge-Kutta tableaux and stepper against analytic answers: each
// tableau's order conditions of first order, its convergence order on the
// harmonic oscillator (exact solution cos t, -sin t), the embedded error
// estimate's order, and the step-size rule's bounds.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/rk/stepper.h"
#include "sim/rk/tableau.h"

namespace marsim::rk {
namespace {

using V2 = Vec<2>;

// x'' = -x as (x, v): x(t) = cos t, v(t) = -sin t from (1, 0).
struct Oscillator {
  long evals = 0;
  void operator()(const V2& x, V2& dxdt, double) {
    ++evals;
    dxdt[0] = x[1];
    dxdt[1] = -x[0];
  }
};

// A nonlinear system with a closed form (a linear one would not do: many
// tableaux match exp(z) beyond their order, DOPRI 8(7)'s to order 9):
// y1' = y1^2, y2' = -y1 y2 from (1, 1): y1 = 1/(1 - t), y2 = 1 - t.
struct Blowup {
  void operator()(const V2& y, V2& dydt, double) {
    dydt[0] = y[0] * y[0];
    dydt[1] = -y[0] * y[1];
  }
};

// Global error at t_end of n fixed steps from the initial value.
template <class Sys>
double global_error(const Tableau& tb, int n, double t_end, V2 x, const V2& exact) {
  Stepper<2> st(tb);
  Sys f;
  V2 out;
  const double h = t_end / n;
  for (int i = 0; i < n; ++i) {
    st.step(f, i * h, x, h, out, nullptr);
    x = out;
  }
  return std::hypot(x[0] - exact[0], x[1] - exact[1]);
}

const Tableau* const kAll[] = {&euler(), &rk4(), &rkf45(), &rkf56(), &dopri87()};

TEST(Tableau, FirstOrderConditionsHold) {
  for (const Tableau* tb : kAll) {
    SCOPED_TRACE(tb->name);
    double sum_b = 0.0, sum_e = 0.0;
    for (int i = 0; i < tb->stages(); ++i) {
      double row = 0.0;
      for (int j = 0; j < i; ++j) row += tb->a[i][j];
      EXPECT_NEAR(row, tb->c[i], 1e-14) << "row " << i << ": sum_j a_ij must be c_i";
      sum_b += tb->b[i];
      if (tb->embedded()) sum_e += tb->e[i];
    }
    EXPECT_NEAR(sum_b, 1.0, 1e-14);
    EXPECT_NEAR(sum_e, 0.0, 1e-14) << "b and b_hat both sum to 1";
  }
}

// Halving the step divides the global error by 2^order (within half an
// order: the ratio of two errors in the asymptotic range).
TEST(Stepper, ConvergesAtTheTableausOrder) {
  for (const Tableau* tb : kAll) {
    SCOPED_TRACE(tb->name);
    // Steps where the error is far above rounding and in the asymptotic range.
    // (Scanned once: these n give errors of 1e-9 to 1e-12 at the doubled count.)
    const int n = tb->order <= 1 ? 20000 : tb->order <= 5 ? 48 : tb->order <= 6 ? 24 : 4;
    const V2 y0{1.0, 1.0}, exact{2.0, 0.5};  // t = 0.5
    const double e1 = global_error<Blowup>(*tb, n, 0.5, y0, exact);
    const double e2 = global_error<Blowup>(*tb, 2 * n, 0.5, y0, exact);
    ASSERT_GT(e2, 1e-13) << "too close to rounding to measure the order";
    const double observed = std::log2(e1 / e2);
    EXPECT_NEAR(observed, tb->order, 0.5) << "errors " << e1 << ", " << e2;
  }
}

// On the harmonic oscillator (x = cos t, v = -sin t) every tableau
// converges at least at its order.
TEST(Stepper, ConvergesOnTheOscillator) {
  for (const Tableau* tb : kAll) {
    SCOPED_TRACE(tb->name);
    const int n = tb->order <= 1 ? 4000 : tb->order <= 4 ? 64 : tb->order <= 6 ? 16 : 24;
    const double t_end = tb->order <= 6 ? 2.0 : 12.0;
    const V2 exact{std::cos(t_end), -std::sin(t_end)};
    const double e1 = global_error<Oscillator>(*tb, n, t_end, V2{1.0, 0.0}, exact);
    const double e2 = global_error<Oscillator>(*tb, 2 * n, t_end, V2{1.0, 0.0}, exact);
    ASSERT_GT(e2, 1e-13);
    EXPECT_GT(std::log2(e1 / e2), tb->order - 0.5) << "errors " << e1 << ", " << e2;
  }
}

// The embedded estimate of one step is the error of the lower-order
// solution: of order h^(error_order + 1).
TEST(Stepper, EmbeddedEstimateHasTheLowerOrder) {
  for (const Tableau* tb : kAll) {
    if (!tb->embedded()) continue;
    SCOPED_TRACE(tb->name);
    Stepper<2> st(*tb);
    Oscillator f;
    V2 out, err1, err2;
    const double h = 0.2;
    st.step(f, 0.0, V2{1.0, 0.0}, h, out, &err1);
    st.step(f, 0.0, V2{1.0, 0.0}, h / 2, out, &err2);
    const double observed = std::log2(std::hypot(err1[0], err1[1]) / std::hypot(err2[0], err2[1]));
    EXPECT_NEAR(observed, tb->error_order + 1, 0.6);
  }
}

TEST(Stepper, FirstKnownStageSavesAnEvaluation) {
  Stepper<2> st(rk4());
  Oscillator f;
  V2 out1, out2;
  st.step(f, 0.0, V2{1.0, 0.0}, 0.1, out1, nullptr);
  const long evals = f.evals;
  st.first_stage() = V2{0.0, -1.0};  // f at (1, 0)
  st.step(f, 0.0, V2{1.0, 0.0}, 0.1, out2, nullptr, true);
  EXPECT_EQ(f.evals - evals, rk4().stages() - 1);
  EXPECT_EQ(out1, out2);
}

TEST(StepControl, NextStepStaysInItsBounds) {
  EXPECT_DOUBLE_EQ(next_step(1.0, 0.0, 4), 5.0);         // no error: the largest growth
  EXPECT_DOUBLE_EQ(next_step(1.0, 1e-30, 4), 5.0);       // capped at 5x
  EXPECT_DOUBLE_EQ(next_step(1.0, 1e30, 4), 0.2);        // cut to no less than a fifth
  EXPECT_DOUBLE_EQ(next_step(1.0, 0.9999, 4), 1.0);      // accepted: never shrinks
  const double e = 32.0;  // rejected: 0.9 e^(-1/(q+1))
  EXPECT_NEAR(next_step(1.0, e, 4), 0.9 * std::pow(e, -0.2), 1e-15);
}

TEST(StepControl, ErrorNormIsOdeintsScaledMaximum) {
  const V2 err{1e-8, -4e-8}, x{2.0, 0.0}, dxdt{0.0, 10.0};
  // max(1e-8 / (1e-6 + 1e-6 * 2), 4e-8 / (1e-6 + 1e-6 * 0.1 * 10))
  EXPECT_NEAR(error_norm(err, x, dxdt, 0.1, 1e-6, 1e-6), std::max(1e-8 / 3e-6, 4e-8 / 2e-6), 1e-15);
}

}  // namespace
}  // namespace marsim::rk
