// Every flight ends, and says why (docs/model.md, Phases): impact is an
// outcome, caps end flights that would not, a non-finite state never
// leaves the sequencer, and the targeting solver says what its trials did.
#include "sim/flight/ending.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sim/flight/run.h"
#include "sim/flight/solve.h"

namespace marsim {
namespace {

const std::string kScenarios = std::string(MARSIM_SOURCE_DIR) + "/scenarios/";

FlightSetup setup(const std::string& name, const std::vector<std::string>& sets = {}) {
  return prepare_flight(load_scenario(kScenarios + name, sets));
}

double altitude_m(const FlightSetup& s, const State& x) {
  return std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) - s.scenario.planet.radius_m;
}

bool finite(const State& x) {
  for (double v : x)
    if (!std::isfinite(v)) return false;
  return true;
}

// A vertical shot from the surface of a non-rotating planet in vacuum,
// engine off, until impact: it comes down where it started (1 m below, the
// impact level) at the speed energy conservation gives, as planned.
TEST(Ending, BallisticFlightPlannedToImpactEndsThereAtTheEnergyOfItsStart) {
  const double v0 = 1000.0;
  const FlightSetup s = setup("coast_only.ini", {"launch.altitude_km=0", "launch.flight_path_deg=90",
                                                 "launch.ground_speed_m_s=1000", "planet.omega_rad_s=0",
                                                 "coast.until=impact"});
  const RunResult r = run_flight(s);
  const auto& f = r.flight;
  EXPECT_EQ(f.ended_by, EndedBy::kImpact);
  EXPECT_TRUE(planned(s.scenario.coast, f.ended_by));
  EXPECT_FALSE(f.circularised);
  EXPECT_NEAR(altitude_m(s, f.coast_end.x), -1.0, 1e-6);
  const double mu = s.scenario.planet.mu_m3_s2, R = s.scenario.planet.radius_m;
  const double v_expected = std::sqrt(v0 * v0 + 2 * mu * (1 / (R - 1.0) - 1 / R));
  const auto& x = f.coast_end.x;
  EXPECT_NEAR(std::sqrt(x[3] * x[3] + x[4] * x[4] + x[5] * x[5]), v_expected, 1e-6);
}

// Altitude [m] of a vertical burn from rest in uniform gravity g, t s into
// it: h = v_e (t - (m/mdot) ln(m0/m)) - g t^2/2, m = m0 - mdot t.
double vertical_burn_altitude_m(double v_e, double m0, double mdot, double g, double t) {
  const double m = m0 - mdot * t;
  return v_e * (t - m / mdot * std::log(m0 / m)) - 0.5 * g * t * t;
}

// Woolley flown straight up (attitude mode, pitch 90 deg) from rest in
// vacuum over a non-rotating planet of radius 1e6 km (the reader's largest) with Mars's
// surface gravity (g varies by 4e-6 over the climb, so the uniform-gravity
// formulas hold to about 1e-4 s), launch altitude 0 (the sphere of the
// ground, docs/model.md, Phases, item 4).
std::vector<std::string> vertical_launch_sets(double thrust_N, double burn_s) {
  const double R = 1e9, g = 4.282837e13 / (3396.0e3 * 3396.0e3);
  char mu[64], r[64], thrust[64], burn[64];
  std::snprintf(mu, sizeof mu, "planet.mu_m3_s2=%.17g", g * R * R);
  std::snprintf(r, sizeof r, "planet.radius_m=%.17g", R);
  std::snprintf(thrust, sizeof thrust, "vehicle.thrust_N=%.17g", thrust_N);
  std::snprintf(burn, sizeof burn, "burn.duration_s=%.17g", burn_s);
  return {mu, r, thrust, burn, "planet.omega_rad_s=0", "vehicle.drag=off", "launch.altitude_km=0",
          "launch.ground_speed_m_s=0", "burn.mode=attitude", "burn.pitch_deg=90", "burn.azimuth_deg=90",
          "coast.until=impact"};
}

// Thrust cut at t1 = 10 s: the vehicle rises, falls back and ends `impact`
// 1 m below the pad at t1 + (v1 + sqrt(v1^2 + 2 g (h1 + 1))) / g.
TEST(Ending, VerticalLaunchCutOffFallsBackToThePadAtTheBallisticTime) {
  const double t1 = 10.0;
  const FlightSetup s = setup("mars_woolley.ini", vertical_launch_sets(3560.0, t1));
  const RunResult r = run_flight(s);
  const auto& sc = s.scenario;
  const double g = sc.planet.mu_m3_s2 / (sc.planet.radius_m * sc.planet.radius_m);
  const double v_e = kG0_m_s2 * sc.vehicle.isp_s, mdot = sc.vehicle.mass_flow_kg_s(), m0 = sc.vehicle.mass_kg;
  const double h1 = vertical_burn_altitude_m(v_e, m0, mdot, g, t1);
  const double v1 = v_e * std::log(m0 / (m0 - mdot * t1)) - g * t1;
  EXPECT_EQ(r.flight.ended_by, EndedBy::kImpact);
  EXPECT_FALSE(r.flight.ended_in_burn);
  EXPECT_NEAR(r.flight.burnout.t, t1, 1e-9);
  EXPECT_NEAR(altitude_m(s, r.flight.burnout.x), h1, 1e-3);
  EXPECT_NEAR(altitude_m(s, r.flight.coast_end.x), -1.0, 1e-4);
  EXPECT_NEAR(r.flight.coast_end.t, t1 + (v1 + std::sqrt(v1 * v1 + 2 * g * (h1 + 1.0))) / g, 1e-3);
}

// Thrust below the weight (500 N on 992 N): the vehicle sinks from the pad
// under its burning engine and ends `impact` in the burn, 1 m down, when
// h(t) of the formula above reaches -1 m (1.05 s), not at -10 km MOLA after
// about 100 s of burning underground (102.7 s on Mars), as before issue 21.
TEST(Ending, ThrustBelowTheWeightSinksOneMetreAndEndsImpactInTheBurn) {
  const FlightSetup s = setup("mars_woolley.ini", vertical_launch_sets(500.0, 142.5));
  const RunResult r = run_flight(s);
  const auto& sc = s.scenario;
  const double g = sc.planet.mu_m3_s2 / (sc.planet.radius_m * sc.planet.radius_m);
  const double v_e = kG0_m_s2 * sc.vehicle.isp_s, mdot = sc.vehicle.mass_flow_kg_s(), m0 = sc.vehicle.mass_kg;
  double lo = 0.0, hi = 10.0;  // h(t) + 1 changes sign once in (0, 10] s
  for (int k = 0; k < 100; ++k) {
    const double mid = 0.5 * (lo + hi);
    (vertical_burn_altitude_m(v_e, m0, mdot, g, mid) > -1.0 ? lo : hi) = mid;
  }
  EXPECT_EQ(r.flight.ended_by, EndedBy::kImpact);
  EXPECT_TRUE(r.flight.ended_in_burn);
  EXPECT_NEAR(altitude_m(s, r.flight.coast_end.x), -1.0, 1e-4);
  EXPECT_NEAR(r.flight.coast_end.t, lo, 1e-4);
  EXPECT_NEAR(sc.vehicle.mass_kg - r.flight.coast_end.x[6], mdot * lo, 1e-6);
}

// Woolley with 4x the reference area: drag brings it back below the launch
// altitude before burn-out, so the coast never sees a downward crossing.
// It used to report an "apoapsis" at -3.4 km and a circularisation.
TEST(Ending, BurnOutBelowTheSurfaceIsAnImpactWithoutCircularisation) {
  const FlightSetup s = setup("mars_woolley.ini", {"vehicle.reference_area_m2=9.079"});
  const RunResult r = run_flight(s);
  EXPECT_EQ(r.flight.ended_by, EndedBy::kImpact);
  EXPECT_FALSE(planned(s.scenario.coast, r.flight.ended_by));
  EXPECT_FALSE(r.flight.circularised);
  EXPECT_LT(altitude_m(s, r.flight.coast_end.x), s.scenario.launch.altitude_km * 1e3);
  EXPECT_TRUE(std::isnan(apoapsis_km(s, r)) || apoapsis_km(s, r) < -1e8);
}

// The velocity vertical under gimbal-mode thrust: the thrust angles are
// undefined and the steps collapse. It ran for minutes.
TEST(Ending, VerticalVelocityUnderGimbalThrustStallsAndSaysWhy) {
  for (const char* method : {"tsi", "rkf45"}) {
    SCOPED_TRACE(method);
    const FlightSetup s = setup("mars_woolley.ini", {"launch.flight_path_deg=60", "burn.eps_deg=10",
                                                     std::string("integrator.method=") + method});
    const RunResult r = run_flight(s);
    EXPECT_FALSE(planned(s.scenario.coast, r.flight.ended_by));
    EXPECT_TRUE(r.flight.ended_in_burn);
    EXPECT_TRUE(finite(r.flight.coast_end.x));
    if (r.flight.ended_by == EndedBy::kStalled) {
      EXPECT_NE(r.flight.end_detail.find("vertical"), std::string::npos);
    }
  }
}

TEST(Ending, StepCapEndsTheFlightAfterExactlyThatManySteps) {
  const FlightSetup s = setup("mars_woolley.ini", {"integrator.max_steps=50"});
  const RunResult r = run_flight(s);
  EXPECT_EQ(r.flight.ended_by, EndedBy::kStepCap);
  EXPECT_EQ(r.flight.stats.steps, 50);
  EXPECT_TRUE(r.flight.ended_in_burn);  // Woolley's burn takes about 60 TSI steps
  EXPECT_FALSE(r.flight.circularised);
}

// RK4 at a fixed 1e-5 s takes 14 million steps to Woolley's burn-out; the
// wall-clock cap ends it.
TEST(Ending, WallClockCapEndsAFlightThatWouldTakeTooLong) {
  const FlightSetup s = setup("mars_woolley.ini", {"integrator.method=rk4", "integrator.fixed_step_s=1e-5",
                                                   "integrator.max_wall_s=0.05", "integrator.max_steps=1e12"});
  const RunResult r = run_flight(s);
  EXPECT_EQ(r.flight.ended_by, EndedBy::kWallCap);
  EXPECT_GT(r.flight.stats.steps, 256);
  EXPECT_TRUE(r.flight.ended_in_burn);
}

// Thrust of 8.5e305 N (the scenario reader refuses it; set here behind its
// back): the acceleration overflows. The flight ends at the last finite
// state, naming the quantity; NaN never leaves the sequencer.
TEST(Ending, NonFiniteStateEndsTheFlightAtTheLastFiniteOne) {
  FlightSetup s = setup("mars_woolley.ini");
  s.scenario.vehicle.thrust_N = s.model.vehicle.thrust_N = 8.5e305;
  const RunResult r = run_flight(s);
  EXPECT_EQ(r.flight.ended_by, EndedBy::kNonFinite) << r.flight.end_detail;
  EXPECT_TRUE(finite(r.flight.coast_end.x));
  EXPECT_FALSE(r.flight.end_detail.empty());
}

// The escape guard: a coast to the apoapsis cut at 300 s after lift-off
// (the apoapsis is at 1404 s) is not a planned end and gets no circularisation.
TEST(Ending, MaxTimeBeforeTheApoapsisIsNotThePlan) {
  const FlightSetup s = setup("mars_woolley.ini", {"coast.max_time_s=300"});
  const RunResult r = run_flight(s);
  EXPECT_EQ(r.flight.ended_by, EndedBy::kMaxTime);
  EXPECT_EQ(r.flight.coast_end.t, 300.0);
  EXPECT_FALSE(r.flight.circularised);
  EXPECT_GT(apoapsis_km(s, r), 1e8);  // still rising: above any target
}

TEST(Ending, PlannedEndsAreTheScenariosOwn) {
  CoastSpec c;
  c.until = CoastUntil::kApoapsis;
  EXPECT_TRUE(planned(c, EndedBy::kApoapsis));
  EXPECT_FALSE(planned(c, EndedBy::kImpact));
  EXPECT_FALSE(planned(c, EndedBy::kMaxTime));
  c.until = CoastUntil::kDuration;
  EXPECT_TRUE(planned(c, EndedBy::kTime));
  c.until = CoastUntil::kImpact;
  EXPECT_TRUE(planned(c, EndedBy::kImpact));
  EXPECT_FALSE(planned(c, EndedBy::kApoapsis));
}

// At a launch FPA of 60 deg every trial comes down (or stalls): the solver
// gives up after its bounded walk and says so. It never returned.
TEST(Ending, SolveWithoutASolutionSaysWhatEveryTrialDid) {
  const FlightSetup s = setup("mars_woolley.ini", {"launch.flight_path_deg=60"});
  try {
    solve_eps_for_apoapsis(s, 390.0);
    FAIL() << "a solution was found";
  } catch (const SolveFailure& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("no solution in [-10, 10]"), std::string::npos) << m;
    EXPECT_NE(m.find("impact"), std::string::npos) << m;
  }
}

// A launch from rest (attitude-mode guidance allows it): the airspeed's
// Taylor series does not exist at 0, and TSI's first step was NaN. It
// now starts with 0.01 s of RKF78 and agrees with an RKF78 flight.
TEST(Ending, TsiLaunchFromRestThroughTheAirAgreesWithRkf78) {
  const FlightSetup tsi = setup("mars_woolley.ini", {"launch.ground_speed_m_s=0", "burn.mode=attitude",
                                                     "burn.pitch_deg=80", "burn.azimuth_deg=90",
                                                     "coast.until=time_s=200"});
  FlightSetup rk = tsi;
  rk.scenario.integrator.method = "rkf78";
  const RunResult a = run_flight(tsi), b = run_flight(rk);
  ASSERT_EQ(a.flight.ended_by, EndedBy::kTime) << a.flight.end_detail;
  ASSERT_EQ(b.flight.ended_by, EndedBy::kTime) << b.flight.end_detail;
  // Both at 1e-12, amplified over 200 s of powered flight: within 1e-8 of
  // |r| (3.6 km of 3,600 km would be a NaN's or a wrong start's mark).
  const double r = std::sqrt(b.flight.coast_end.x[0] * b.flight.coast_end.x[0] +
                             b.flight.coast_end.x[1] * b.flight.coast_end.x[1] +
                             b.flight.coast_end.x[2] * b.flight.coast_end.x[2]);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a.flight.coast_end.x[i], b.flight.coast_end.x[i], 1e-8 * r);
}

}  // namespace
}  // namespace marsim
