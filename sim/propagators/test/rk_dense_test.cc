// The Runge-Kutta dense output (rk_dense.h): the Hermite interpolants
// reproduce polynomials of their own degree exactly and keep within the
// textbook interpolation bound on a smooth function; the one-sided second
// derivative matches an analytic one; and a flight's step polynomials meet
// its step ends at both ends while leaving the integration (states and the
// method's evaluation count) bit for bit as it is without them.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "sim/flight/setup.h"
#include "sim/propagators/methods.h"
#include "sim/propagators/rk_dense.h"
#include "sim/propagators/rk_propagator.h"

namespace marsim {
namespace {

double horner(const double* c, int p, double tau) {
  double s = c[p];
  for (int j = p - 1; j >= 0; --j) s = s * tau + c[j];
  return s;
}

// y_i(t) = sum_j a_ij t^j with every variable's own coefficients, and its
// ends at 0 and h.
struct Poly {
  std::vector<std::array<double, 6>> a;
  double value(int i, double t, int deriv) const {
    double s = 0;
    for (int j = deriv; j < 6; ++j) {
      double f = 1;
      for (int k = 0; k < deriv; ++k) f *= j - k;
      s += f * a[i][j] * std::pow(t, j - deriv);
    }
    return s;
  }
  HermiteEnd end(double t) const {
    HermiteEnd e;
    for (int i = 0; i < kStateSize; ++i) {
      e.x[i] = value(i, t, 0);
      e.dxdt[i] = value(i, t, 1);
      e.d2xdt2[i] = value(i, t, 2);
    }
    return e;
  }
};

Poly some_polynomials(int degree) {
  Poly p;
  for (int i = 0; i < kStateSize; ++i) {
    std::array<double, 6> c{};
    for (int j = 0; j <= degree; ++j) c[j] = std::cos(1.0 + i + 0.7 * j) * std::pow(10.0, i - j);
    p.a.push_back(c);
  }
  return p;
}

void expect_reproduces(StepPolynomial kind, int degree) {
  const Poly y = some_polynomials(degree);
  const double h = 2.5;
  const std::vector<double> c = hermite_coefficients(kind, h, y.end(0.0), y.end(h));
  const int p = hermite_order(kind);
  for (int i = 0; i < kStateSize; ++i)
    for (int j = 0; j <= p; ++j) EXPECT_NEAR(c[i * (p + 1) + j], j <= degree ? y.a[i][j] : 0.0, 1e-13 * std::pow(10.0, i)) << to_string(kind) << " var " << i << " coefficient " << j;
}

TEST(HermiteDense, EachKindReproducesPolynomialsOfItsDegree) {
  expect_reproduces(StepPolynomial::kHermite5, 5);
  expect_reproduces(StepPolynomial::kHermite3, 3);
}

// |y - H| <= max|y^(2k)| / (2k)! * max_s (s (1 - s))^k h^(2k) for the
// two-point Hermite interpolant with k conditions at each end (Stoer &
// Bulirsch, sec. 2.1.5): for y = sin, max|y^(2k)| = 1 and max (s(1-s))^k = 4^-k.
TEST(HermiteDense, KeepsWithinTheInterpolationBoundOnSine) {
  const double t0 = 0.3;
  for (const auto& [kind, k] : {std::pair{StepPolynomial::kHermite5, 3}, std::pair{StepPolynomial::kHermite3, 2}}) {
    for (double h : {0.5, 0.25}) {
      HermiteEnd a, b;
      for (int i = 0; i < kStateSize; ++i) {
        a.x[i] = std::sin(t0); a.dxdt[i] = std::cos(t0); a.d2xdt2[i] = -std::sin(t0);
        b.x[i] = std::sin(t0 + h); b.dxdt[i] = std::cos(t0 + h); b.d2xdt2[i] = -std::sin(t0 + h);
      }
      const std::vector<double> c = hermite_coefficients(kind, h, a, b);
      double fact = 1;
      for (int j = 2; j <= 2 * k; ++j) fact *= j;
      const double bound = std::pow(h, 2 * k) / fact / std::pow(4.0, k);
      double worst = 0;
      for (int n = 0; n <= 100; ++n) {
        const double tau = h * n / 100;
        worst = std::max(worst, std::abs(horner(c.data(), hermite_order(kind), tau) - std::sin(t0 + tau)));
      }
      EXPECT_LE(worst, bound) << to_string(kind) << " h = " << h;
      EXPECT_GT(worst, 0.01 * bound) << to_string(kind) << ": the bound is not far off (the test can fail)";
    }
  }
}

// r' = v, v' = -r (a unit oscillator), m' = -t: r'' = v' exactly, v'' = -v,
// m'' = -1.
TEST(HermiteDense, SecondDerivativeMatchesTheAnalyticOne) {
  auto f = [](const State& x, State& d, double t) {
    for (int i = 0; i < 3; ++i) { d[i] = x[3 + i]; d[3 + i] = -x[i]; }
    d[6] = -t;
  };
  const State x = {1.0, -0.5, 0.25, 0.3, 0.8, -1.2, 100.0};
  const double t = 2.0;
  State dx;
  f(x, dx, t);
  for (double d : {1e-3, -1e-3}) {
    const State dd = second_derivative(f, t, x, dx, d);
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(dd[i], dx[3 + i]);
      EXPECT_NEAR(dd[3 + i], -x[3 + i], 1e-9) << "d = " << d;
    }
    EXPECT_NEAR(dd[6], -1.0, 1e-9);
  }
}

struct Steps : StepObserver<double> {
  bool want = true;
  std::vector<double> t_s, t0_s, h_s;
  std::vector<State> x, at_start, at_end;
  std::vector<std::string> kinds;
  void on_step(const double& t, const State& s) override { t_s.push_back(t); x.push_back(s); }
  void on_taylor_step(const double& t0, const double& h, int order, const std::array<const double*, kStateSize>& c,
                      StepPolynomial kind) override {
    State a, b;
    for (int i = 0; i < kStateSize; ++i) { a[i] = horner(c[i], order, 0.0); b[i] = horner(c[i], order, h); }
    t0_s.push_back(t0); h_s.push_back(h); at_start.push_back(a); at_end.push_back(b);
    kinds.push_back(to_string(kind));
  }
  bool wants_polynomials() const override { return want; }
};

TEST(HermiteDense, FlightStepsMeetTheirEndsAndLeaveTheIntegrationAlone) {
  const FlightSetup s = prepare_flight(load_scenario(std::string(MARSIM_SOURCE_DIR) + "/scenarios/mars_woolley.ini",
                                                     {"launch.ground_speed_m_s=60", "launch.flight_path_deg=75"}));
  StopRequest stop;
  stop.t_end_s = 60.0;
  for (const MethodInfo& m : kMethods) {
    if (!m.runge_kutta) continue;
    const char* method = m.name;
    RkOptions o;
    o.tolerance = 1e-10;
    Steps with, without;
    without.want = false;
    auto p = make_rk_propagator(method, s.model, o);
    const Stop<double> a = p->propagate(s.burn_command, 0.0, s.x0, stop, &with);
    const IntegratorStats sa = p->stats();
    auto q = make_rk_propagator(method, s.model, o);
    const Stop<double> b = q->propagate(s.burn_command, 0.0, s.x0, stop, &without);
    EXPECT_EQ(a.x, b.x) << method;
    EXPECT_EQ(with.x, without.x) << method;
    EXPECT_EQ(sa.rhs_evals, q->stats().rhs_evals) << method;
    EXPECT_GT(sa.dense_rhs_evals, 0) << method;
    EXPECT_EQ(q->stats().dense_rhs_evals, 0) << method;
    ASSERT_EQ(with.h_s.size(), with.x.size()) << method;
    EXPECT_TRUE(without.h_s.empty()) << method;
    State prev = s.x0;
    for (size_t k = 0; k < with.x.size(); ++k) {
      EXPECT_EQ(with.kinds[k], to_string(hermite_kind_for(method)));
      EXPECT_DOUBLE_EQ(with.t0_s[k] + with.h_s[k], with.t_s[k]);
      for (int i = 0; i < kStateSize; ++i) {
        const double tol_start = 1e-12 * std::max(1.0, std::abs(prev[i]));
        const double tol_end = 1e-12 * std::max(1.0, std::abs(with.x[k][i]));
        EXPECT_NEAR(with.at_start[k][i], prev[i], tol_start) << method << " step " << k << " var " << i;
        EXPECT_NEAR(with.at_end[k][i], with.x[k][i], tol_end) << method << " step " << k << " var " << i;
      }
      prev = with.x[k];
    }
  }
}

// The one list of methods (methods.h) makes every Runge-Kutta method under
// its own name (the tableau's, or Odeint's RKF78), each with a dense kind,
// and refuses TSI and a name not on it.
TEST(Methods, EveryRungeKuttaMethodIsMadeUnderItsNameAndOthersAreRefused) {
  const FlightSetup s = prepare_flight(load_scenario(std::string(MARSIM_SOURCE_DIR) + "/scenarios/mars_woolley.ini"));
  int made = 0;
  for (const MethodInfo& m : kMethods) {
    EXPECT_EQ(find_method(m.name), &m);
    EXPECT_EQ(is_rk_method(m.name), m.runge_kutta) << m.name;
    if (!m.runge_kutta) {
      EXPECT_THROW(make_rk_propagator(m.name, s.model, RkOptions{}), std::invalid_argument) << m.name;
      EXPECT_THROW(hermite_kind_for(m.name), std::invalid_argument) << m.name;
      continue;
    }
    EXPECT_EQ(make_rk_propagator(m.name, s.model, RkOptions{})->name(), m.name);
    EXPECT_EQ(hermite_order(hermite_kind_for(m.name)), m.hermite_degree) << m.name;
    ++made;
  }
  EXPECT_EQ(made, 6);  // rkf45, rkf56, rkf78, dopri87, rk4, euler
  EXPECT_THROW(make_rk_propagator("rkf99", s.model, RkOptions{}), std::invalid_argument);
  EXPECT_EQ(method_names("|"), "tsi|rkf45|rkf56|rkf78|dopri87|rk4|euler");
}

}  // namespace
}  // namespace marsim
