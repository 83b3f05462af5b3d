#include "sim/run.h"

#include <chrono>

#include "sim/rk_propagator.h"
#include "sim/tsi_propagator.h"

namespace marsim {

RunResult run_flight(const FlightSetup& setup, StepObserver<double>* observer) {
  const auto& ig = setup.scenario.integrator;
  RunResult out;
  out.method = ig.method;
  out.tolerance = ig.tolerance;
  const auto start = std::chrono::steady_clock::now();
  if (ig.method == "tsi") {
    TsiOptions o;
    o.tolerance = ig.tolerance;
    o.order = ig.order;
    o.rule = ig.step_rule;
    o.engine = ig.tsi_compiled ? taylor::Engine::kCompiled : taylor::Engine::kInterpreter;
    TsiPropagator<double> tsi(setup.model, o);
    std::unique_ptr<Propagator<double>> pre;
    if (ig.prephase_s > 0) {
      RkOptions ro;
      ro.tolerance = 1e-15;
      pre = make_rk_propagator("rkf78", setup.model, ro);
    }
    out.flight = fly<double>(setup, tsi, pre.get(), ig.prephase_s, observer);
  } else {
    RkOptions ro;
    ro.tolerance = ig.tolerance;
    ro.fixed_step_s = ig.fixed_step_s;
    ro.stop_at_knots = ig.rk_stop_at_knots;
    ro.predict_knots = ig.rk_predict_knots;
    auto rk = make_rk_propagator(ig.method, setup.model, ro);
    out.flight = fly<double>(setup, *rk, nullptr, 0.0, observer);
  }
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

FlightResult<quad> run_reference(const FlightSetup& setup, double tolerance) {
  TsiOptions o;
  o.tolerance = tolerance;
  TsiPropagator<quad> tsi(setup.model, o);
  return fly<quad>(setup, tsi, nullptr, 0.0, nullptr);
}

}  // namespace marsim
