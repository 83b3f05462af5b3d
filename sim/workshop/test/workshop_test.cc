// The workshop's integration cases against their analytic solutions:
// radioactive decay of Pu-238 and simple harmonic motion with Euler, RK4
// (at equal numbers of evaluations) and TSI; the falling body of thesis
// table 7.1 with RK4 and RKF; the convergence order of every Runge-Kutta
// method, Odeint's RKF78 included.
#include <gtest/gtest.h>

#include <boost/numeric/odeint/stepper/runge_kutta_fehlberg78.hpp>
#include <cmath>
#include <complex>

#include "sim/rk/stepper.h"
#include "sim/taylor/integrator.h"

namespace marsim {
namespace {

using taylor::Expr;
using taylor::Tape;

constexpr double kHalfLife_yr = 87.7;  // Pu-238
const double kLambda = std::log(2.0) / kHalfLife_yr;

template <size_t N, class Sys>
rk::Vec<N> rk_fixed(const rk::Tableau& tb, Sys f, rk::Vec<N> x, double t_end, int steps) {
  rk::Stepper<N> st(tb);
  const double h = t_end / steps;
  rk::Vec<N> out;
  for (int i = 0; i < steps; ++i) {
    st.step(f, i * h, x, h, out, nullptr);
    x = out;
  }
  return x;
}

auto decay = [](const rk::Vec<1>& x, rk::Vec<1>& d, double) { d[0] = -kLambda * x[0]; };
auto shm = [](const rk::Vec<2>& x, rk::Vec<2>& d, double) { d[0] = x[1]; d[1] = -x[0]; };

// RK4's amplification factor for y' = z y: the Taylor polynomial of e^z.
std::complex<double> rk4_factor(std::complex<double> z) {
  return 1.0 + z + z * z / 2.0 + z * z * z / 6.0 + z * z * z * z / 24.0;
}

TEST(Workshop, DecayEulerAndRk4AtEqualEvaluations) {
  const double t_end = 500.0, n0 = 1.0, exact = n0 * std::exp(-kLambda * t_end);
  // RK4 with 25 steps and Euler with 100: 100 evaluations each. Each method
  // reproduces its own closed form (1 - lambda h)^n and R(-lambda h)^n.
  const double euler = rk_fixed<1>(rk::euler(), decay, {n0}, t_end, 100)[0];
  const double rk4 = rk_fixed<1>(rk::rk4(), decay, {n0}, t_end, 25)[0];
  EXPECT_NEAR(euler, std::pow(1 - kLambda * t_end / 100, 100), 1e-15);
  EXPECT_NEAR(rk4, std::pow(rk4_factor(-kLambda * t_end / 25).real(), 25), 1e-15);
  // Against the analytic decay, RK4 wins by orders of magnitude.
  const double e_euler = std::abs(euler - exact), e_rk4 = std::abs(rk4 - exact);
  EXPECT_LT(e_rk4, 5e-5 * exact);
  EXPECT_GT(e_euler, 1e-2 * exact);
  EXPECT_LT(e_rk4 * 100, e_euler);
}

TEST(Workshop, ShmEulerAndRk4AtEqualEvaluations) {
  const double t_end = 10.0;  // x = cos t, v = -sin t; u = x + i v obeys u' = -i u
  const auto eu = rk_fixed<2>(rk::euler(), shm, {1.0, 0.0}, t_end, 4000);
  const auto r4 = rk_fixed<2>(rk::rk4(), shm, {1.0, 0.0}, t_end, 1000);
  const auto u4 = std::pow(rk4_factor({0.0, -t_end / 1000}), 1000);
  EXPECT_NEAR(r4[0], u4.real(), 1e-12);
  EXPECT_NEAR(r4[1], u4.imag(), 1e-12);
  const double e_eu = std::hypot(eu[0] - std::cos(t_end), eu[1] + std::sin(t_end));
  const double e_r4 = std::hypot(r4[0] - std::cos(t_end), r4[1] + std::sin(t_end));
  EXPECT_LT(e_r4, 1e-9);
  EXPECT_LT(e_r4 * 1e5, e_eu);
  EXPECT_GT(e_eu, 1e-3);
  // Euler's energy grows: (x^2 + v^2) = (1 + h^2)^n.
  const double h = t_end / 4000;
  EXPECT_NEAR(eu[0] * eu[0] + eu[1] * eu[1], std::pow(1 + h * h, 4000), 1e-9);
}

TEST(Workshop, DecayAndShmWithTsi) {
  {
    Tape<double> tape(1);
    auto n = Expr<double>::var(&tape, 0);
    tape.set_deriv(0, (-kLambda * n).node_on(&tape));
    taylor::Integrator<double> ti(tape, 1e-15);
    double t = 0;
    std::vector<double> x{1.0};
    ti.propagate_until(t, x, 500.0);
    EXPECT_NEAR(x[0], std::exp(-kLambda * 500.0), 1e-14);
  }
  {
    Tape<double> tape(2);
    auto x = Expr<double>::var(&tape, 0), v = Expr<double>::var(&tape, 1);
    tape.set_deriv(0, v.node_on(&tape));
    tape.set_deriv(1, (-x).node_on(&tape));
    taylor::Integrator<double> ti(tape, 1e-15);
    double t = 0;
    std::vector<double> s{1.0, 0.0};
    ti.propagate_until(t, s, 10.0);
    EXPECT_NEAR(s[0], std::cos(10.0), 1e-13);
    EXPECT_NEAR(s[1], -std::sin(10.0), 1e-13);
    EXPECT_LT(ti.steps(), 20);  // order 19 takes big steps on an entire function
  }
}

// Thesis table 7.1: v(t) of a body falling from rest, g = 9.81 m/s^2.
TEST(Workshop, FallingBodyTable71) {
  auto fall = [](const rk::Vec<1>&, rk::Vec<1>& d, double) { d[0] = -9.81; };
  const double times[] = {1, 5, 15, 25}, want[] = {-9.81, -49.05, -147.15, -245.25};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(rk_fixed<1>(rk::rk4(), fall, {0.0}, times[i], 10)[0], want[i], 1e-12);
    // RKF45 adaptive, controlled to 1e-12.
    rk::Stepper<1> st(rk::rkf45());
    double t = 0, h = 0.1;
    rk::Vec<1> x{0.0}, out{}, err{};
    while (t < times[i]) {
      h = std::min(h, times[i] - t);
      st.step(fall, t, x, h, out, &err);
      const double e = rk::error_norm(err, x, st.first_stage(), h, 1e-12, 1e-12);
      const double next = rk::next_step(h, e, 4);
      if (e <= 1) { t += h; x = out; }
      h = next;
    }
    EXPECT_NEAR(x[0], want[i], 1e-11) << "t = " << times[i];
  }
}

// y' = y cos t, y(0) = 1: y = exp(sin t).
auto growth = [](const rk::Vec<1>& y, rk::Vec<1>& d, double t) { d[0] = y[0] * std::cos(t); };

// Mean order over three halvings of the step from 2/n.
double observed_order(const rk::Tableau& tb, int n) {
  const double exact = std::exp(std::sin(2.0));
  const double e1 = std::abs(rk_fixed<1>(tb, growth, {1.0}, 2.0, n)[0] - exact);
  const double e2 = std::abs(rk_fixed<1>(tb, growth, {1.0}, 2.0, 8 * n)[0] - exact);
  return std::log2(e1 / e2) / 3.0;
}

TEST(ConvergenceOrder, EachRungeKuttaMethod) {
  struct Case { const rk::Tableau* tb; int n; };
  for (const Case c : {Case{&rk::euler(), 400}, Case{&rk::rk4(), 20}, Case{&rk::rkf45(), 20},
                       Case{&rk::rkf56(), 8}, Case{&rk::dopri87(), 3}}) {
    EXPECT_NEAR(observed_order(*c.tb, c.n), c.tb->order, 0.4) << c.tb->name;
  }
}

TEST(ConvergenceOrder, EmbeddedLowerOrderSolution) {
  // The b_hat solution (b - e) of each pair converges with its own order.
  for (const rk::Tableau* tb : {&rk::rkf45(), &rk::rkf56(), &rk::dopri87()}) {
    rk::Tableau low = *tb;
    for (size_t i = 0; i < low.b.size(); ++i) low.b[i] = tb->b[i] - tb->e[i];
    EXPECT_NEAR(observed_order(low, tb == &rk::dopri87() ? 4 : 10), tb->error_order, 0.5)
        << tb->name;
  }
}

TEST(ConvergenceOrder, OdeintRkf78) {
  namespace odeint = boost::numeric::odeint;
  auto run = [](int n) {
    odeint::runge_kutta_fehlberg78<rk::Vec<1>> st;
    rk::Vec<1> y{1.0};
    const double h = 2.0 / n;
    for (int i = 0; i < n; ++i) st.do_step(growth, y, i * h, h);
    return std::abs(y[0] - std::exp(std::sin(2.0)));
  };
  EXPECT_NEAR(std::log2(run(6) / run(12)), 8.0, 0.5);
}

}  // namespace
}  // namespace marsim
