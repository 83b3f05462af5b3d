// Cut-off on the target apoapsis (docs/guidance.md, Cut-off on the
// apoapsis): the engine stops when the osculating two-body apoapsis of the
// vehicle reaches the target, wherever in the poll that falls. The guidance
// sees the state only at the poll's start, so it flies a model of the
// coming period itself: gravity and thrust as the flight model has them, in
// vacuum, plus a constant acceleration it could not model (drag), taken
// from what its prediction of the last period missed. Pure; no LCM.
#pragma once

#include "sim/model/flight_model.h"

namespace marsim::guidance {

// The osculating two-body apoapsis radius of state x about mu [m]; +inf
// for an orbit that is not bound.
double apoapsis_radius_m(const State& x, double mu_m3_s2);

// The model the prediction flies: fm's planet and vehicle in vacuum, thrust
// `cmd`, plus the constant acceleration extra_I [m/s^2, in I].
struct CutoffModel {
  FlightModel vacuum;  // atmosphere null
  ThrustCommand cmd;
  Vec3<double> extra_I{0, 0, 0};
  double dry_mass_kg = 0;  // the burn ends when the mass reaches it
};

// x flown from t over dt_s by the model, in RK4 steps of at most h_s.
State predict_state(const CutoffModel& m, double t_s, const State& x, double dt_s, double h_s);

// The time in [t_s, t_s + horizon_s] at which the apoapsis radius reaches
// r_target_m (to 1e-6 s), flown by the model in RK4 steps of h_s; t_s when
// it already has; -1 when it does not within the horizon or before the
// propellant runs out.
double predict_apoapsis_cutoff_s(const CutoffModel& m, double t_s, const State& x, double horizon_s,
                                 double r_target_m, double h_s);

}  // namespace marsim::guidance
