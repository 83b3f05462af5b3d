// What every integrator offers the flight phases: propagate the state under
// a constant command until a time, or until a stop event (apoapsis, an
// altitude crossing, impact), whichever comes first.
#pragma once

#include <cmath>
#include <string>

#include "sim/model/flight_model.h"

namespace marsim {

enum class StopReason { kTime, kApoapsis, kAltitude, kImpact };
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
  long event_steps = 0;  // steps shortened to end on an event or a knot
  void add(const IntegratorStats& o) {
    steps += o.steps; rejected += o.rejected; rhs_evals += o.rhs_evals;
    event_steps += o.event_steps;
  }
};

template <class S>
class StepObserver {
 public:
  virtual ~StepObserver() = default;
  // Called after every accepted step that ends at (t, x).
  virtual void on_step(const S& t, const StateT<S>& x) = 0;
  // Taylor integrators: the step's polynomials, x_i(t0 + tau) = sum_j
  // c[i][j] tau^j for tau in [0, h].
  virtual void on_taylor_step(const S& t0, const S& h, int order,
                              const std::array<const S*, kStateSize>& c) {
    (void)t0; (void)h; (void)order; (void)c;
  }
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
