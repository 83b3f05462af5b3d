// What every integrator offers the flight phases: propagate the state under
// a constant command until a time, or until a stop event (apoapsis, an
// altitude crossing, impact), whichever comes first.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/model/flight_model.h"

namespace marsim {

enum class StopReason { kTime, kApoapsis, kAltitude, kImpact };

// A propagator gave up: its step size underflowed or collapsed (NaN in the
// series or the error estimate). The flight sequencer ends the flight on it.
struct StepFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};
inline const char* to_string(StopReason r) {
  switch (r) {
    case StopReason::kTime: return "time";
    case StopReason::kApoapsis: return "apoapsis";
    case StopReason::kAltitude: return "altitude";
    case StopReason::kImpact: return "impact";
  }
  return "?";
}

struct StopRequest {
  double t_end_s = HUGE_VAL;
  bool at_apoapsis = false;          // r.v falls through zero
  bool at_altitude = false;          // altitude crosses altitude_m ...
  double altitude_m = 0.0;
  int altitude_direction = 0;        // ... rising (+1), falling (-1), either (0)
  bool at_impact = true;             // altitude falls through impact_altitude_m
  double impact_altitude_m = -1e4;
};

// The model's observables (flight_model.h, Observables) a propagator
// watches; the TSI tape records them, in this order, beside the derivatives.
enum class Observable : int {
  kAltitude = 0,   // |r| - R [m]
  kMach = 1,       // [-], 0 without drag
  kRadialRate = 2, // r . v [m^2/s]: falls through zero at apoapsis
  kDragAccel = 3,  // |drag acceleration| [m/s^2]
};
inline constexpr int kNumObservables = 4;

template <class S>
const S& observable(const Observables<S>& o, Observable which) {
  switch (which) {
    case Observable::kAltitude: return o.altitude_m;
    case Observable::kMach: return o.mach;
    case Observable::kRadialRate: return o.r_dot_v;
    case Observable::kDragAccel: break;
  }
  return o.drag_accel;
}

// A zero of (quantity - level), crossed in `direction` (+1 rising, -1
// falling, 0 either), that ends a step. Its outcome: the model moves to
// its next smooth piece (the regime changes by regime_step), or the
// propagation stops with `stop`.
struct Event {
  Observable quantity;
  double level;
  int direction;
  bool stops;             // true: stop with `stop`; false: step the regime
  StopReason stop = StopReason::kTime;
  Regime regime_step{};   // e.g. {+1, 0}: into the next atmosphere section
  // TSI: the Mach number's lower bound falls below the knot where C_D's
  // flat tail begins: back from the constant-C_D tape (tsi_propagator.h).
  bool leaves_flat_drag = false;
};

// Whether g0 -> g1 (values of quantity - level at a step's ends) crosses
// the event's zero in its direction.
inline bool crosses(const Event& e, double g0, double g1) {
  return (e.direction >= 0 && g0 < 0.0 && g1 >= 0.0) || (e.direction <= 0 && g0 > 0.0 && g1 <= 0.0);
}

// The stop events of a request, in the order they are checked: apoapsis,
// altitude, impact.
inline void append_stop_events(const StopRequest& req, std::vector<Event>& ev) {
  if (req.at_apoapsis) ev.push_back({Observable::kRadialRate, 0.0, -1, true, StopReason::kApoapsis});
  if (req.at_altitude) ev.push_back({Observable::kAltitude, req.altitude_m, req.altitude_direction, true, StopReason::kAltitude});
  if (req.at_impact) ev.push_back({Observable::kAltitude, req.impact_altitude_m, -1, true, StopReason::kImpact});
}
inline std::vector<Event> stop_events(const StopRequest& req) {
  std::vector<Event> ev;
  append_stop_events(req, ev);
  return ev;
}

// The bounds of the model's current smooth piece (atmosphere section, C_D
// segment), in the order they are checked: section below, above, Mach knot
// below, above (appended to ev, none without drag); with_mach = false leaves
// the knots out.
inline void append_regime_events(const FlightModel& fm, const Regime& regime, std::vector<Event>& ev,
                                 bool with_mach = true) {
  if (fm.atmosphere == nullptr || !fm.vehicle.drag) return;
  const auto& atm = *fm.atmosphere;
  if (regime.atmosphere >= 0) ev.push_back({Observable::kAltitude, atm.lower(regime.atmosphere), -1, false, StopReason::kTime, {-1, 0}});
  if (regime.atmosphere < atm.num_sections()) ev.push_back({Observable::kAltitude, atm.upper(regime.atmosphere), +1, false, StopReason::kTime, {+1, 0}});
  if (!with_mach) return;
  if (regime.drag > 0) ev.push_back({Observable::kMach, fm.drag.lower(regime.drag), -1, false, StopReason::kTime, {0, -1}});
  if (fm.drag.upper(regime.drag) > 0) ev.push_back({Observable::kMach, fm.drag.upper(regime.drag), +1, false, StopReason::kTime, {0, +1}});
}
inline std::vector<Event> regime_events(const FlightModel& fm, const Regime& regime) {
  std::vector<Event> ev;
  append_regime_events(fm, regime, ev);
  return ev;
}

template <class S>
struct Stop {
  S t;
  StateT<S> x;
  StopReason reason;
};

struct IntegratorStats {
  long steps = 0;        // accepted steps
  long rejected = 0;     // rejected steps (step-size control)
  long rhs_evals = 0;    // right-hand-side evaluations (TSI: tape sweeps)
  // Runge-Kutta: evaluations made only for the step polynomials (dense
  // output, asked for by the observer), apart from the method's rhs_evals.
  long dense_rhs_evals = 0;
  long event_steps = 0;  // steps shortened to end on an event or a knot
  // TSI: steps whose length the drag acceleration's or the Mach number's
  // own series set (not the state's step rule or max_step_s). A step an
  // event or the request's end cuts short counts as neither.
  long drag_limited_steps = 0;
  long mach_limited_steps = 0;
  // TSI: steps flown on the constant-C_D tape (beyond the last C_D knot,
  // where dC_D/dM = 0: no Mach number, temperature or knots in the tape).
  long flat_drag_steps = 0;
  void add(const IntegratorStats& o) {
    steps += o.steps; rejected += o.rejected; rhs_evals += o.rhs_evals;
    dense_rhs_evals += o.dense_rhs_evals;
    event_steps += o.event_steps;
    drag_limited_steps += o.drag_limited_steps;
    mach_limited_steps += o.mach_limited_steps;
    flat_drag_steps += o.flat_drag_steps;
  }
};

// Where a step's polynomials come from (taylor_step_t's kind): the Taylor
// series, or a Hermite interpolant of a Runge-Kutta step's ends (rk_dense.h).
enum class StepPolynomial { kTaylor, kHermite5, kHermite3 };
inline const char* to_string(StepPolynomial k) {
  switch (k) {
    case StepPolynomial::kTaylor: return "taylor";
    case StepPolynomial::kHermite5: return "hermite5";
    case StepPolynomial::kHermite3: return "hermite3";
  }
  return "?";
}

template <class S>
class StepObserver {
 public:
  virtual ~StepObserver() = default;
  // Called after every accepted step that ends at (t, x).
  virtual void on_step(const S& t, const StateT<S>& x) = 0;
  // The step's polynomials, x_i(t0 + tau) = sum_j c[i][j] tau^j for tau in
  // [0, h], before its on_step: every Taylor step, and every Runge-Kutta
  // step when wants_polynomials() (they cost it extra RHS evaluations).
  virtual void on_taylor_step(const S& t0, const S& h, int order,
                              const std::array<const S*, kStateSize>& c, StepPolynomial kind) {
    (void)t0; (void)h; (void)order; (void)c; (void)kind;
  }
  virtual bool wants_polynomials() const { return false; }
};

template <class S>
class Propagator {
 public:
  virtual ~Propagator() = default;
  virtual Stop<S> propagate(const ThrustCommand& cmd, const S& t0, const StateT<S>& x0,
                            const StopRequest& stop, StepObserver<S>* observer) = 0;
  virtual std::string name() const = 0;
  const IntegratorStats& stats() const { return stats_; }
  void reset_stats() { stats_ = IntegratorStats{}; }

 protected:
  IntegratorStats stats_;
};

}  // namespace marsim
