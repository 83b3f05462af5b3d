#include "sim/propagators/make_propagator.h"

#include <stdexcept>

#include "sim/propagators/rk_propagator.h"
#include "sim/propagators/tsi_propagator.h"

namespace marsim {

IntegratorSpec reference_spec(double tolerance) {
  IntegratorSpec s;
  s.method = "tsi";
  s.tolerance = tolerance;
  return s;
}

template <class S>
Propagators<S> make_propagators(const IntegratorSpec& spec, const FlightModel& model) {
  Propagators<S> p;
  if (spec.method == "tsi") {
    TsiOptions o;
    o.tolerance = spec.tolerance;
    o.order = spec.order;
    o.rule = spec.step_rule;
    o.engine = spec.tsi_compiled ? taylor::Engine::kCompiled : taylor::Engine::kInterpreter;
    p.main = std::make_unique<TsiPropagator<S>>(model, o);
    if (spec.prephase_s > 0) {
      if constexpr (std::is_same_v<S, double>) {
        RkOptions ro;
        ro.tolerance = 1e-15;
        p.prephase = make_rk_propagator("rkf78", model, ro);
        p.prephase_s = spec.prephase_s;
      } else {
        throw std::invalid_argument("the Runge-Kutta pre-phase runs in double precision only");
      }
    }
    return p;
  }
  if constexpr (std::is_same_v<S, double>) {
    RkOptions ro;
    ro.tolerance = spec.tolerance;
    ro.fixed_step_s = spec.fixed_step_s;
    ro.stop_at_knots = spec.rk_stop_at_knots;
    ro.predict_knots = spec.rk_predict_knots;
    p.main = make_rk_propagator(spec.method, model, ro);
    return p;
  } else {
    throw std::invalid_argument("method '" + spec.method + "' runs in double precision only");
  }
}

template Propagators<double> make_propagators<double>(const IntegratorSpec&, const FlightModel&);
template Propagators<quad> make_propagators<quad>(const IntegratorSpec&, const FlightModel&);

}  // namespace marsim
