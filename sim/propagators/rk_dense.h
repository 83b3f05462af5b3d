// Dense output of Runge-Kutta steps (docs/trajectory.md, "Dense output"): a
// Hermite interpolant through the step's two ends, written in the power basis
// of the Taylor telemetry (x_i(t0 + tau) = sum_j c[i][j] tau^j), so every
// reader of taylor_step_t evaluates it as it does a Taylor step.
//
// hermite5 (quintic; the 5(6) and higher-order pairs) takes each end's value,
// first and second derivative; hermite3 (cubic; RKF45, RK4, Euler) the value
// and first derivative. The derivatives come from the model's right-hand
// side at the step's (already integrated) end states: the position's second
// derivative is the velocity's first (exact); the velocity's and the mass's
// from one-sided differences inside the step (second_derivative). None of it
// feeds back into the integration.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "sim/model/flight_model.h"
#include "sim/propagators/propagator.h"

namespace marsim {

// One end of a step: the state, its first and (hermite5) second derivative.
struct HermiteEnd {
  State x{};
  State dxdt{};
  State d2xdt2{};
};

// The interpolant's polynomial order: 5 or 3.
int hermite_order(StepPolynomial kind);

// The kind that matches a Runge-Kutta method's order: hermite5 for rkf56,
// rkf78 and dopri87 (their steps are long enough that a cubic's h^4 error
// would dominate), hermite3 for rkf45, rk4 and euler.
StepPolynomial hermite_kind_for(const std::string& method);

// The interpolant from a (tau = 0) to b (tau = h > 0): kStateSize x
// (order + 1) power-basis coefficients, variable-major.
std::vector<double> hermite_coefficients(StepPolynomial kind, double h, const HermiteEnd& a,
                                         const HermiteEnd& b);

// The state's second derivative at (t, x) with first derivative dxdt, for an
// RHS f(x, dxdt, t): position rows exactly (= dxdt's velocity rows), the
// velocity and mass rows by Richardson's extrapolation of forward
// differences along the tangent, D(d) = (f(t + d, x + d dxdt) - dxdt) / d,
// as 2 D(d) - D(2 d). d < 0 differences backwards (from a step's end, so
// that both points lie inside the step and a kink beyond it is not seen).
// Error O(d^2) from the truncation (the tangent's own O(d^2) departure from
// the path cancels to first order in D) plus ~3 eps |f| / |d| of rounding.
template <class F>
State second_derivative(F& f, double t, const State& x, const State& dxdt, double d) {
  State x1, x2, f1, f2, out{};
  for (int i = 0; i < kStateSize; ++i) {
    x1[i] = x[i] + d * dxdt[i];
    x2[i] = x[i] + 2 * d * dxdt[i];
  }
  f(x1, f1, t + d);
  f(x2, f2, t + 2 * d);
  for (int i = 0; i < 3; ++i) out[i] = dxdt[3 + i];
  for (int i = 3; i < kStateSize; ++i) {
    const double d1 = (f1[i] - dxdt[i]) / d, d2 = (f2[i] - dxdt[i]) / (2 * d);
    out[i] = 2 * d1 - d2;
  }
  return out;
}

// The difference step for a step of length h: a thousandth of it.
inline double difference_step_s(double h) { return 1e-3 * h; }

}  // namespace marsim
