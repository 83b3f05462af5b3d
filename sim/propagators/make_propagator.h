// The one place that makes propagators: a method and its settings in, the
// main propagator (and TSI's optional Runge-Kutta pre-phase) out.
#pragma once

#include <boost/multiprecision/float128.hpp>
#include <memory>
#include <string>

#include "sim/propagators/propagator.h"
#include "sim/taylor/step_control.h"

namespace marsim {

using quad = boost::multiprecision::float128;

// How a flight is integrated ([integrator] of a scenario).
struct IntegratorSpec {
  std::string method = "tsi";  // one of kMethods (sim/propagators/methods.h)
  double tolerance = 1e-12;
  int order = 0;  // TSI: 0 = from the tolerance
  taylor::StepRule step_rule = taylor::StepRule::kJorbaZou;
  double fixed_step_s = 0.1;  // rk4, euler
  double prephase_s = 0.0;    // TSI: first seconds by RKF78 at 1e-15 (thesis)
  bool rk_stop_at_knots = true;  // Runge-Kutta: end steps at C_D knots, section bounds
  bool rk_predict_knots = false;  // ... cutting steps to end on them (rk_knots = predict)
  bool tsi_compiled = true;  // TSI: generated kernels (tsi_engine = compiled) or the interpreter
  // The instruction set the propagators run in ([integrator] isa, --isa):
  // "auto" (the best this build has and this CPU runs) or an isa::name
  // (sim/isa/isa.h); make_propagators resolves it (isa::resolve).
  std::string isa = "auto";
  // Caps on one flight (the sequencer ends it with ended_by step_cap or
  // wall_cap): far above any sane flight's (Woolley: 110 TSI steps, 18,000
  // RK4 steps at 0.1 s; well under a second).
  long max_steps = 1000000;   // accepted steps, all phases
  double max_wall_s = 600.0;  // computing time of the flight [s]
};

// The float128 reference: TSI at `tolerance`, automatic order, Jorba-Zou
// steps, no pre-phase.
IntegratorSpec reference_spec(double tolerance = 1e-28);

template <class S>
struct Propagators {
  std::unique_ptr<Propagator<S>> main;
  std::unique_ptr<Propagator<S>> prephase;  // null: none
  double prephase_s = 0.0;                  // the pre-phase covers [0, prephase_s) of a burn
};

// Throws std::invalid_argument for an unknown method, and for float128 with
// anything but TSI (the Runge-Kutta propagators are double only).
template <class S>
Propagators<S> make_propagators(const IntegratorSpec& spec, const FlightModel& model);

extern template Propagators<double> make_propagators<double>(const IntegratorSpec&, const FlightModel&);
extern template Propagators<quad> make_propagators<quad>(const IntegratorSpec&, const FlightModel&);

}  // namespace marsim
