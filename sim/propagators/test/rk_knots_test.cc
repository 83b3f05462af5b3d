// Runge-Kutta at the model's knots (atmosphere section bounds, C_D Mach
// segment bounds) and at the request's stops: a located knot ends its step
// within the event slack (1e-6 s) of the true crossing, computed here
// independently by bisection in time on a separate tight integration; the
// stops (altitude, apoapsis) are still located exactly; and the slack costs
// fewer evaluations than locating each knot to rounding.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "sim/flight/run.h"
#include "sim/flight/setup.h"
#include "sim/propagators/rk_propagator.h"

namespace marsim {
namespace {


FlightSetup woolley_60ms(const std::vector<std::string>& more = {}) {
  std::vector<std::string> sets = {"launch.ground_speed_m_s=60", "launch.flight_path_deg=75"};
  sets.insert(sets.end(), more.begin(), more.end());
  return prepare_flight(load_scenario(std::string(MARSIM_SOURCE_DIR) + "/scenarios/mars_woolley.ini", sets));
}

Regime regime_of(const FlightModel& fm, const ThrustCommand& cmd, double t, const State& x) {
  State dx;
  Regime r;
  flight_rhs<double>(fm, cmd, t, x.data(), dx.data(), &r);
  return r;
}

double altitude_of(const FlightModel& fm, const State& x) {
  return std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) - fm.planet.radius_m;
}

struct Recorder : StepObserver<double> {
  std::vector<double> t_s;
  std::vector<State> x;
  void on_step(const double& t, const State& s) override {
    t_s.push_back(t);
    x.push_back(s);
  }
};

// The state at t_s from (t0_s, x0) by DOPRI87 at 1e-14 through any knot
// (rk_knots = ignore): an integration that shares nothing with the
// knot location under test.
State reference_state(const FlightSetup& s, double t0_s, const State& x0, double t_s) {
  RkOptions o;
  o.tolerance = 1e-14;
  o.stop_at_knots = false;
  o.initial_step_s = std::max(1e-9, 0.1 * (t_s - t0_s));
  auto p = make_rk_propagator("dopri87", s.model, o);
  StopRequest stop;
  stop.t_end_s = t_s;
  stop.at_impact = false;
  return p->propagate(s.burn_command, t0_s, x0, stop, nullptr).x;
}

// The first time in (t0_s, t1_s] the regime leaves the one at (t0_s, x0),
// by bisection to 1e-10 s.
double crossing_time_s(const FlightSetup& s, double t0_s, const State& x0, double t1_s) {
  const Regime r0 = regime_of(s.model, s.burn_command, t0_s, x0);
  double lo = t0_s, hi = t1_s;
  while (hi - lo > 1e-10) {
    const double mid = 0.5 * (lo + hi);
    const State xm = reference_state(s, t0_s, x0, mid);
    if (regime_of(s.model, s.burn_command, mid, xm) == r0) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}

// The burn of the Woolley 60 m/s launch by `method` at 1e-12 with the
// Runge-Kutta default rk_knots = stop: every step's end.
Recorder located_burn(const FlightSetup& s, const char* method) {
  RkOptions o;
  o.tolerance = 1e-12;
  auto p = make_rk_propagator(method, s.model, o);
  Recorder rec;
  rec.on_step(0.0, s.x0);
  StopRequest stop;
  stop.t_end_s = s.burn_end_s;
  EXPECT_EQ(p->propagate(s.burn_command, 0.0, s.x0, stop, &rec).reason, StopReason::kTime) << method;
  return rec;
}

class LocatedKnots : public ::testing::TestWithParam<const char*> {};

TEST_P(LocatedKnots, EndTheirStepWithinTheSlackOfTheTrueCrossing) {
  const FlightSetup s = woolley_60ms();
  const Recorder rec = located_burn(s, GetParam());
  int knots = 0;
  double worst_s = 0;
  for (size_t i = 1; i < rec.t_s.size(); ++i) {
    const double t0 = rec.t_s[i - 1], t1 = rec.t_s[i];
    if (regime_of(s.model, s.burn_command, t0, rec.x[i - 1]) ==
        regime_of(s.model, s.burn_command, t1, rec.x[i]))
      continue;
    // The knot was crossed in (t0, t1]: the step ended just after it, or
    // the previous one just before it (then this step starts on it).
    const double tc = crossing_time_s(s, t0, rec.x[i - 1], t1);
    const double miss_s = std::min(tc - t0, t1 - tc);
    worst_s = std::max(worst_s, miss_s);
    EXPECT_LE(miss_s, 1.05 * kKnotSlack_s) << GetParam() << ": knot at t = " << tc << " s, steps end at "
                                           << t0 << " and " << t1;
    ++knots;
  }
  EXPECT_GE(knots, 8) << "the burn crosses section bounds and C_D knots";
  std::printf("%s: %d knots, worst miss %.3g s\n", GetParam(), knots, worst_s);
}

TEST_P(LocatedKnots, AreNeverCrossedInsideAStep) {
  // Inside each step (beyond the slack at either end) the regime does not
  // change. A step that starts just short of a bound (the slack) and
  // crosses the next one too must end on that next one, not skip it.
  const FlightSetup s = woolley_60ms();
  const Recorder rec = located_burn(s, GetParam());
  const double margin_s = 1.5 * kKnotSlack_s;
  int checked = 0;
  for (size_t i = 1; i < rec.t_s.size(); ++i) {
    const double t0 = rec.t_s[i - 1], t1 = rec.t_s[i];
    if (t1 - t0 < 4 * margin_s) continue;
    const double ta = t0 + margin_s, tb = t1 - margin_s;
    const Regime ra = regime_of(s.model, s.burn_command, ta, reference_state(s, t0, rec.x[i - 1], ta));
    const Regime rb = regime_of(s.model, s.burn_command, tb, reference_state(s, t0, rec.x[i - 1], tb));
    EXPECT_TRUE(ra == rb) << GetParam() << ": the step from " << t0 << " to " << t1 << " s crosses a knot inside";
    ++checked;
  }
  EXPECT_GT(checked, 20);
}

INSTANTIATE_TEST_SUITE_P(RkMethods, LocatedKnots, ::testing::Values("rkf78", "dopri87", "rkf56", "rkf45"));

TEST(RkStops, AreLocatedExactlyNotWithinTheKnotSlack) {
  const FlightSetup s = woolley_60ms();
  const double level_m = 20e3;
  for (const char* method : {"rkf78", "dopri87"}) {
    RkOptions o;
    o.tolerance = 1e-12;
    auto p = make_rk_propagator(method, s.model, o);
    StopRequest stop;
    stop.at_altitude = true;
    stop.altitude_m = level_m;
    stop.altitude_direction = +1;
    const Stop<double> end = p->propagate(s.burn_command, 0.0, s.x0, stop, nullptr);
    ASSERT_EQ(end.reason, StopReason::kAltitude) << method;
    State dx;
    flight_rhs<double>(s.model, s.burn_command, end.t, end.x.data(), dx.data());
    const double r = level_m + s.model.planet.radius_m;
    const double climb_m_s = (end.x[0] * dx[0] + end.x[1] * dx[1] + end.x[2] * dx[2]) / r;
    // The knot slack would allow climb x 1e-6 s (about 0.1 mm here); the
    // stop is on the level to rounding of the step's end time.
    const double miss_s = std::abs(altitude_of(s.model, end.x) - level_m) / climb_m_s;
    EXPECT_LT(miss_s, 1e-3 * kKnotSlack_s) << method;
  }
}

TEST(RkStops, ApoapsisIsLocatedExactly) {
  for (const char* method : {"rkf78", "dopri87"}) {
    FlightSetup s = woolley_60ms({"integrator.tolerance=1e-12"});
    s.scenario.integrator.method = method;
    const RunResult r = run_flight(s);
    ASSERT_EQ(r.flight.coast_end.reason, StopReason::kApoapsis) << method;
    const State& x = r.flight.coast_end.x;
    State dx;
    flight_rhs<double>(s.model, ThrustCommand{}, r.flight.coast_end.t, x.data(), dx.data());
    // d(r.v)/dt = v.v + r.a
    double rv = 0, rate = 0;
    for (int i = 0; i < 3; ++i) {
      rv += x[i] * x[i + 3];
      rate += x[i + 3] * x[i + 3] + x[i] * dx[i + 3];
    }
    EXPECT_LT(std::abs(rv / rate), 1e-3 * kKnotSlack_s) << method;
  }
}

TEST(RkKnots, TheSlackCutsTheLocatedRkf78sEvaluations) {
  // Woolley 60 m/s at 1e-15: 4,745 evaluations when each knot was located
  // to rounding (docs/tsi.md before the slack), about 3,200 with it.
  FlightSetup s = woolley_60ms({"integrator.tolerance=1e-15"});
  s.scenario.integrator.method = "rkf78";
  const RunResult located = run_flight(s);
  EXPECT_LT(located.flight.stats.rhs_evals, 4000);
  // Knots still end steps: as many event-ended steps as the knot-aware mode
  // has, give or take a few (both cross the same bounds and knots).
  s.scenario.integrator.rk_predict_knots = true;
  const RunResult aware = run_flight(s);
  EXPECT_GT(located.flight.stats.event_steps, aware.flight.stats.event_steps / 2);
}

}  // namespace
}  // namespace marsim
