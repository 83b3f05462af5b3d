// The apoapsis cut-off: the osculating apoapsis against the vis-viva closed
// form, the predicted cut-off time against the state flown to it, and a
// guided Mars ascent that cuts off on its apoapsis whatever the poll.
#include <gtest/gtest.h>

#include <cmath>

#include "guidance/cutoff.h"
#include "guidance/fly.h"
#include "sim/model/reference_frames.h"

namespace marsim::guidance {
namespace {

const std::string kDir = std::string(MARSIM_SOURCE_DIR) + "/scenarios";
constexpr double kMu = 4.2828e13, kR0 = 3.5e6;  // Mars-like [m^3/s^2], a radius [m]

TEST(ApoapsisRadius, VisVivaFromPeriapsisAndCircularAndEscape) {
  const double v_c = std::sqrt(kMu / kR0);
  for (double f : {1.0, 1.05, 1.2}) {
    // At periapsis r_p with speed v_p: r_a = r_p / (2 mu / (r_p v_p^2) - 1).
    const double v_p = f * v_c;
    const State x{kR0, 0, 0, 0, v_p * std::cos(0.3), v_p * std::sin(0.3), 100};
    EXPECT_NEAR(apoapsis_radius_m(x, kMu), kR0 / (2 * kMu / (kR0 * v_p * v_p) - 1), 1e-6) << f;
  }
  const State escape{kR0, 0, 0, 0, 1.01 * std::sqrt(2 * kMu / kR0), 0, 100};
  EXPECT_TRUE(std::isinf(apoapsis_radius_m(escape, kMu)));
}

// Thrust along the local horizontal from a circular orbit: the time the
// prediction returns is where the state flown there (finer steps) has the
// target apoapsis, and 1 ms before it is still short of it.
TEST(ApoapsisCutoff, ThePredictedTimeIsWhereTheFlownStateReachesTheTarget) {
  CutoffModel m;
  m.vacuum.planet.mu_m3_s2 = kMu;
  m.vacuum.planet.radius_m = 3.3962e6;
  m.vacuum.planet.omega_rad_s = 0;
  m.vacuum.vehicle.thrust_N = 3560;
  m.vacuum.vehicle.isp_s = 256;
  m.vacuum.vehicle.mass_kg = 100;
  m.vacuum.vehicle.drag = false;
  m.dry_mass_kg = 50;
  m.cmd.engine_on = true;
  m.cmd.mode = ThrustMode::kAttitude;
  m.cmd.pitch_rad = 0;
  m.cmd.azimuth_rad = 90 * kDegToRad;  // east, along the velocity
  m.extra_I = {0, -0.05, 0};           // a drag-like deceleration
  const State x{kR0, 0, 0, 0, std::sqrt(kMu / kR0), 0, 80};
  const double target = kR0 + 30e3;
  const double t_c = predict_apoapsis_cutoff_s(m, 10.0, x, 2.0, target, 0.1);
  ASSERT_GT(t_c, 10.0);
  ASSERT_LT(t_c, 12.0);
  EXPECT_NEAR(apoapsis_radius_m(predict_state(m, 10.0, x, t_c - 10.0, 1e-3), kMu), target, 1.0);
  EXPECT_LT(apoapsis_radius_m(predict_state(m, 10.0, x, t_c - 10.0 - 1e-3, 1e-3), kMu), target);
  // Out of the horizon: none; already there: now.
  EXPECT_EQ(predict_apoapsis_cutoff_s(m, 10.0, x, 0.2 * (t_c - 10.0), target, 0.1), -1);
  EXPECT_EQ(predict_apoapsis_cutoff_s(m, 10.0, x, 2.0, kR0 - 1.0, 0.1), 10.0);
}

// The guided Mars ascent with the apoapsis cut-off, at a thrust 3 % low
// (the burn lasts longer than the nominal 142.5 s) and 2 % high: the burn
// ends on the osculating apoapsis asked for, inside a poll, with
// propellant left.
TEST(ApoapsisCutoff, GuidedMarsAscentCutsOffOnItsApoapsisAtAnyThrust) {
  for (double thrust : {3453.2, 3631.2}) {
    const std::vector<std::string> sets{"burn.duration_s=1000", "vehicle.dry_mass_kg=55.33",
                                        "guidance.cutoff_apoapsis_km=390", "vehicle.thrust_N=" + std::to_string(thrust)};
    const FlightSetup s = prepare_flight(load_scenario(kDir + "/mars_guided.ini", sets));
    const RunResult r = fly_scenario(s);
    const State& xb = r.flight.burnout.x;
    EXPECT_NEAR(apoapsis_radius_m(xb, s.scenario.planet.mu_m3_s2) - s.scenario.planet.radius_m, 390e3, 100.0) << thrust;
    EXPECT_GT(xb[6], 55.33 + 1.0) << thrust;
    EXPECT_NE(std::fmod(r.flight.burnout.t, 2.0), 0.0) << thrust;
    if (thrust < 3560) {
      EXPECT_GT(r.flight.burnout.t, 142.5);
    }
  }
}

}  // namespace
}  // namespace marsim::guidance
