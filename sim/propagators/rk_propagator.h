// Runge-Kutta integration of the flight model: the embedded pairs (RKF45,
// RKF56, Dormand-Prince 8(7)) and fixed-step RK4 and Euler on the generic
// stepper, RKF78 on Boost.Odeint's controlled stepper. The model is
// evaluated pointwise (regime by value); phase stops are located by
// re-stepping from the start of the step that crossed them.
#pragma once

#include <memory>
#include <string>

#include "sim/propagators/propagator.h"
#include "sim/rk/tableau.h"

namespace marsim {

// A knot crossing this close to either end of a step (in time, at the
// step's mean rate) is left alone, and a located knot ends its step within
// it: the kink's error there is of order jump x dt^2, far below any
// tolerance (predicted cuts end within it too). Stops get no slack.
inline constexpr double kKnotSlack_s = 1e-6;

struct RkOptions {
  double tolerance = 1e-12;      // absolute and relative (embedded pairs)
  double fixed_step_s = 0.1;     // RK4 and Euler
  double initial_step_s = 1e-3;  // first attempt of the adaptive methods
  // End steps at C_D knots and atmosphere section bounds, where the model's
  // derivatives jump (an embedded pair's error estimate does not see the
  // kink, so crossing it silently costs accuracy). A crossed knot is
  // located to within kKnotSlack_s (the event slack), a crossing that close to a
  // step's end left alone; the request's stops are located exactly.
  bool stop_at_knots = true;
  // With stop_at_knots: also cut a step short to end on the next knot or
  // bound, predicted from the state (altitude rate r.v/|r|, Mach rate from
  // the last step), so knots are met by a few short steps (a secant
  // iteration in time) rather than located by re-stepping after a crossing.
  bool predict_knots = false;
};

// method: a Runge-Kutta method of kMethods (sim/propagators/methods.h).
std::unique_ptr<Propagator<double>> make_rk_propagator(const std::string& method,
                                                       const FlightModel& fm,
                                                       const RkOptions& opt);

bool is_rk_method(const std::string& method);
// RK4 and Euler step at a fixed size (fixed_step_s); the others control their error.
bool is_fixed_step_method(const std::string& method);

}  // namespace marsim
