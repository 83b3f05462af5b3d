// The phases of an ascent (model.md, Phases): burn, coast, circularisation,
// flown with any propagator.
#pragma once

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "atmosphere/grid.h"
#include "atmosphere/profile.h"
#include "sim/propagators/propagator.h"
#include "sim/scenario/scenario.h"

namespace marsim {

// A scenario made ready to fly: the model (owning its atmosphere), the
// initial state and the burn command.
struct FlightSetup {
  Scenario scenario;
  std::shared_ptr<atmosphere::Grid> grid;  // fitted columns (model = fit)
  std::shared_ptr<const atmosphere::Profile> atmosphere;  // at the launch site
  FlightModel model;
  State x0;
  ThrustCommand burn_command;
  double burn_end_s = 0.0;  // min(burn duration, propellant exhaustion)
  StopRequest coast_stop;
};

FlightSetup prepare_flight(const Scenario& sc);

// The coast's stop request once the burn ended at t_burnout.
StopRequest coast_stop_after(const FlightSetup& setup, double t_burnout);

template <class S>
struct PhaseEnd {
  S t;
  StateT<S> x;
  StopReason reason;
};

struct Circularisation {
  double dv_m_s = 0.0;
  double propellant_kg = 0.0;
  double plane_change_deg = 0.0;
  double mass_after_kg = 0.0;
};

struct StageResult {
  double dv_m_s = 0;     // v_e ln(m_start / m_end) of its burn
  double t_burn_s = 0;   // how long it burnt
  double t_separation_s = 0;
};

template <class S>
struct FlightResult {
  std::vector<StageResult> stages;  // multi-stage vehicles
  PhaseEnd<S> burnout;
  PhaseEnd<S> coast_end;  // the apoapsis (or altitude, time) of the coast
  Circularisation circularisation;
  IntegratorStats stats;
};

// The impulsive burn to the circular orbit at x (with the plane change to
// the target inclination when asked), its propellant by Tsiolkovsky.
Circularisation circularise(const FlightSetup& setup, const State& x);

// Flies burn and coast with `prop`; `prephase` (if given) flies the first
// prephase seconds of the burn.
template <class S>
FlightResult<S> fly(const FlightSetup& setup, Propagator<S>& prop, Propagator<S>* prephase,
                    double prephase_s, StepObserver<S>* observer) {
  FlightResult<S> res;
  StateT<S> x;
  for (int i = 0; i < kStateSize; ++i) x[i] = S(setup.x0[i]);
  S t(0);
  StopRequest burn_stop;
  burn_stop.t_end_s = setup.burn_end_s;
  prop.reset_stats();
  if (prephase && prephase_s > 0 && setup.burn_end_s > 0) {
    prephase->reset_stats();
    StopRequest pre = burn_stop;
    pre.t_end_s = std::min(prephase_s, setup.burn_end_s);
    auto s = prephase->propagate(setup.burn_command, t, x, pre, observer);
    t = s.t;
    x = s.x;
    res.stats.add(prephase->stats());
  }
  Stop<S> b{t, x, StopReason::kTime};
  if (t < S(setup.burn_end_s)) b = prop.propagate(setup.burn_command, t, x, burn_stop, observer);
  res.burnout = {b.t, b.x, b.reason};
  if (b.reason == StopReason::kImpact) {
    res.coast_end = res.burnout;
  } else {
    ThrustCommand off;
    off.engine_on = false;
    auto c = prop.propagate(off, b.t, b.x, coast_stop_after(setup, static_cast<double>(b.t)), observer);
    res.coast_end = {c.t, c.x, c.reason};
  }
  res.stats.add(prop.stats());
  State xe;
  for (int i = 0; i < kStateSize; ++i) xe[i] = static_cast<double>(res.coast_end.x[i]);
  res.circularisation = circularise(setup, xe);
  return res;
}

}  // namespace marsim
