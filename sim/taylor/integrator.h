// A Taylor integrator for any system recorded on a tape: step() takes one
// step and returns its size and the order used (there are no events here,
// so unlike heyoka's step() there is no outcome to report). The flight
// model's propagator (sim/propagators/tsi_propagator.h) adds regimes and
// events on top of the same pieces.
#pragma once

#include <vector>

#include "sim/taylor/series.h"
#include "sim/taylor/step_control.h"

namespace marsim::taylor {

template <class S>
class Integrator {
 public:
  struct StepResult {
    S h;
    int order;
  };

  Integrator(const Tape<S>& tape, double tol, int order = 0,
             StepRule rule = StepRule::kJorbaZou)
      : tape_(tape), tol_(tol), order_(order > 0 ? order : order_for_tolerance(tol)),
        rule_(rule), series_(&tape, order_) {}

  int order() const { return order_; }
  long steps() const { return steps_; }
  const Series<S>& series() const { return series_; }

  // One step from (t, x), no longer than max_h; advances t and x.
  StepResult step(S& t, std::vector<S>& x, const S& max_h) {
    series_.compute(t, x.data(), order_);
    S h = step_size(series_, order_, S(tol_), rule_, last_h_);
    if (h > max_h) h = max_h;
    for (int i = 0; i < tape_.num_vars(); ++i) x[i] = eval_poly(series_.var(i), order_, h);
    t += h;
    last_h_ = h;
    ++steps_;
    return {h, order_};
  }

  // Steps until t_end exactly.
  void propagate_until(S& t, std::vector<S>& x, const S& t_end) {
    while (t < t_end) {
      const S left = t_end - t;
      const StepResult r = step(t, x, left);
      if (r.h == left) t = t_end;
    }
  }

 private:
  const Tape<S>& tape_;
  double tol_;
  int order_;
  StepRule rule_;
  Series<S> series_;
  S last_h_ = S(0);
  long steps_ = 0;
};

}  // namespace marsim::taylor
