// The closed-loop ascent law against closed forms, its phases, the lunar
// ascent it flies, and the configurations it refuses.
#include <gtest/gtest.h>

#include <cmath>

#include "guidance/fly.h"
#include "guidance/guidance.h"
#include "sim/model/reference_frames.h"

namespace marsim::guidance {
namespace {

const std::string kDir = std::string(MARSIM_SOURCE_DIR) + "/scenarios";

TEST(TimeToGo, SecondOrderFormAgainstTheRocketEquation) {
  // Exact: |v_go| = v_e ln(tau / (tau - t)), so t = tau (1 - exp(-q)), q = v_go/v_e.
  const double v_e = 3030, tau = 919.02;
  for (double q : {0.01, 0.1, 0.3}) {
    const double exact = tau * (1 - std::exp(-q));
    const double approx = time_to_go(q * v_e, v_e, tau);
    // The second-order form drops tau q^3/6 - tau q^4/24 + ...
    EXPECT_NEAR(approx - exact, -tau * (q * q * q / 6 - q * q * q * q / 24), tau * std::pow(q, 5) / 100) << q;
  }
}

TEST(LinearSteering, IntegratedExactlyReachesTheRadialTargets) {
  // Straight line, constant gravity g and constant mass flow: the radial
  // acceleration is (A + B t)/(tau - t); integrate it numerically (RK4, fine
  // steps) and compare r, rdot at t_go with the targets.
  struct Case { double r0, rdot0, r_d, rdot_d, t_go, tau; };
  for (const Case c : {Case{0, 0, 18288, 5.9436, 370, 919.02}, Case{1000, 30, 15000, -2, 200, 500},
                       Case{0, 12, 500, 0, 60, 150}}) {
    double A, B;
    linear_steering(c.r0, c.rdot0, c.r_d, c.rdot_d, c.t_go, c.tau, 1.0 /* no limit */, true, A, B);
    // The spec's closed forms of the gains.
    const double L = std::log(1 - c.t_go / c.tau), d12 = c.tau + c.t_go / L;
    EXPECT_NEAR(-L * (A + B * d12), c.rdot_d - c.rdot0, 1e-9 * std::max(1.0, std::abs(c.rdot_d - c.rdot0)));
    EXPECT_NEAR(c.r0 + c.rdot0 * c.t_go + A * (c.t_go + (c.tau - c.t_go) * L) +
                    B * (c.tau * (c.tau - c.t_go) * L + c.t_go * (2 * c.tau - c.t_go) / 2),
                c.r_d, 1e-7 * std::max(1.0, c.r_d));
    auto acc = [&](double t) { return (A + B * t) / (c.tau - t); };
    double r = c.r0, v = c.rdot0;
    const int n = 20000;
    const double h = c.t_go / n;
    for (int i = 0; i < n; ++i) {
      const double t = i * h;
      const double k1v = acc(t), k1r = v;
      const double k2v = acc(t + h / 2), k2r = v + h / 2 * k1v;
      const double k3v = acc(t + h / 2), k3r = v + h / 2 * k2v;
      const double k4v = acc(t + h), k4r = v + h * k3v;
      r += h / 6 * (k1r + 2 * k2r + 2 * k3r + k4r);
      v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    }
    EXPECT_NEAR(r, c.r_d, 1e-6 * std::max(1.0, c.r_d));
    EXPECT_NEAR(v, c.rdot_d, 1e-8 * std::max(1.0, std::abs(c.rdot_d)) + 1e-8);
  }
}

TEST(LinearSteering, BLimitedAndPositionControlOff) {
  double A, B;
  const double tau = 500, t_go = 100, b_min = -0.3048 * tau;
  const double L = std::log(1 - t_go / tau), d12 = tau + t_go / L;
  // A target far above asks for a steep early push: B limited to B_min, and
  // A recomputed from the speed condition.
  linear_steering(0, 0, 1e6, 0, t_go, tau, b_min, true, A, B);
  EXPECT_EQ(B, b_min);
  EXPECT_NEAR(A, (0.0 - 0.0) / L - b_min * d12, 1e-9);
  // A target below: B would be positive; limited to 0.
  linear_steering(0, 0, -1e6, 0, t_go, tau, b_min, true, A, B);
  EXPECT_EQ(B, 0.0);
  // Without position control, only the speed condition: B = 0.
  linear_steering(0, 3, 1000, 5, 100, 500, -1e9, false, A, B);
  EXPECT_EQ(B, 0.0);
  EXPECT_NEAR(-L * A, 5.0 - 3.0, 1e-12);
}

FlightSetup lunar() { return prepare_flight(load_scenario(kDir + "/lunar_ascent.ini")); }

TEST(LunarAscent, PhasesInOrder) {
  FlightSetup s = lunar();
  Guidance g(s.scenario);
  std::vector<AscentPhase> seen;
  double rise_end = -1;
  const RunResult r = run_framed(s, 2.0, [&](double t, double p, const State& x) {
    const FrameCommand c = g.command(t, p, x);
    const AscentPhase ph = g.last_ascent().phase;
    if (seen.empty() || seen.back() != ph) {
      seen.push_back(ph);
      if (ph == AscentPhase::kMainBurn) {
        rise_end = t;
        const Derived d = derive(t, x, s.scenario.planet, nullptr);
        EXPECT_GT(d.radial_speed_m_s, 12.19);
      }
    }
    return c;
  });
  const std::vector<AscentPhase> want{AscentPhase::kVerticalRise, AscentPhase::kMainBurn,
                                      AscentPhase::kNoPositionControl, AscentPhase::kCutoff,
                                      AscentPhase::kCoast};
  EXPECT_EQ(seen, want);
  EXPECT_GE(rise_end, 10.0);
  EXPECT_LE(rise_end, 16.0);
  (void)r;
}

TEST(LunarAscent, CutoffOnTheInsertionTarget) {
  FlightSetup s = lunar();
  Guidance g(s.scenario);
  const RunResult r = run_framed(s, 2.0, [&](double t, double p, const State& x) { return g.command(t, p, x); });
  const auto& b = r.flight.burnout;
  const Derived d = derive(b.t, b.x, s.scenario.planet, nullptr);
  std::printf("lunar insertion: t = %.3f s, altitude %.3f m, radial %.4f m/s, horizontal %.4f m/s, mass %.3f kg\n",
              b.t, d.altitude_km * 1e3, d.radial_speed_m_s, d.horizontal_speed_m_s, b.x[6]);
  EXPECT_NEAR(d.altitude_km * 1e3, 18288.0, 50.0);
  EXPECT_NEAR(d.radial_speed_m_s, 5.9436, 0.5);
  EXPECT_NEAR(d.horizontal_speed_m_s, 1679.2956, 0.5);
  // Propellant burnt is mdot times the burn time, exactly.
  const double mdot = s.scenario.vehicle.mass_flow_kg_s();
  EXPECT_NEAR(s.scenario.vehicle.mass_kg - b.x[6], mdot * b.t, 1e-6);
  // The coast stays in orbit for 10 000 s.
  EXPECT_NEAR(r.flight.coast_end.t, b.t + 10000, 1e-6);
  const Derived e = derive(r.flight.coast_end.t, r.flight.coast_end.x, s.scenario.planet, nullptr);
  EXPECT_GT(e.altitude_km, 10.0);
}

TEST(GuidanceConfig, RejectsWhatCannotFly) {
  // A target below the surface.
  EXPECT_THROW(load_scenario(kDir + "/lunar_ascent.ini", {"guidance.target_altitude_km=-1"}), ConfigError);
  // A profile whose times go back.
  EXPECT_THROW(load_scenario(kDir + "/mars_woolley.ini",
                             {"guidance.mode=profile", "guidance.profile=0 0 0; 10 -1 0; 5 -2 0"}),
               ConfigError);
  try {
    load_scenario(kDir + "/mars_woolley.ini", {"guidance.mode=profile", "guidance.profile=0 0 0; 10 -1 0; 5 -2 0"});
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("[guidance] profile: times must increase"), std::string::npos) << e.what();
  }
  // A target the propellant cannot reach.
  const Scenario heavy = load_scenario(kDir + "/lunar_ascent.ini", {"vehicle.dry_mass_kg=4500"});
  EXPECT_THROW(Guidance g(heavy), ConfigError);
}

TEST(GuidanceConfig, UnreachableInFlightEndsWithAReason) {
  // Enough propellant on paper, not with a small engine against lunar
  // gravity: time to go outgrows the mass left, and the guidance says so.
  // The flight ends there, at the start of the frame whose poll gave up,
  // target_unreachable and not planned, with the guidance's reason.
  FlightSetup s = prepare_flight(load_scenario(kDir + "/lunar_ascent.ini", {"vehicle.dry_mass_kg=1400",
                                                                           "guidance.target_horizontal_speed_m_s=3500"}));
  Guidance g(s.scenario);
  std::vector<double> polls_s;
  const RunResult r = run_framed(s, 2.0, [&](double t, double p, const State& x) {
    polls_s.push_back(t);
    return g.command(t, p, x);
  });
  EXPECT_EQ(r.flight.ended_by, EndedBy::kTargetUnreachable);
  EXPECT_STREQ(to_string(r.flight.ended_by), "target_unreachable");
  EXPECT_FALSE(planned(s.scenario.coast, r.flight.ended_by));
  EXPECT_EQ(r.flight.end_detail, g.failure());
  EXPECT_NE(r.flight.end_detail.find("out of reach"), std::string::npos) << r.flight.end_detail;
  ASSERT_FALSE(polls_s.empty());
  EXPECT_EQ(r.flight.coast_end.t, polls_s.back());  // the frame that gave up was not flown
  EXPECT_EQ(std::fmod(polls_s.back(), 2.0), 0.0);
  EXPECT_FALSE(r.flight.circularised);
  // fly_scenario, marsim-solo's flight, ends it the same way, to the bit.
  const RunResult f = fly_scenario(s);
  EXPECT_EQ(f.flight.ended_by, EndedBy::kTargetUnreachable);
  EXPECT_EQ(f.flight.coast_end.t, r.flight.coast_end.t);
  EXPECT_EQ(f.flight.coast_end.x, r.flight.coast_end.x);
}

}  // namespace
}  // namespace marsim::guidance

namespace marsim::guidance {
namespace {

RunResult fly_staging(const char* name) { return fly_scenario(prepare_flight(load_scenario(kDir + "/" + name))); }

double speed(const State& x) { return std::sqrt(x[3] * x[3] + x[4] * x[4] + x[5] * x[5]); }

TEST(Staging, FinalSpeedsAgainstTsiolkovsky) {
  const double v_e = kG0_m_s2 * 300;
  const double m_p1 = 500000, m_d1 = m_p1 * (1 / 0.9 - 1);
  const RunResult one = fly_staging("staging_one.ini");
  const double want_one = v_e * std::log((m_p1 + m_d1) / m_d1);
  EXPECT_NEAR(speed(one.flight.burnout.x) / want_one, 1.0, 1e-9);
  EXPECT_NEAR(want_one, 6774.2, 0.05);  // the workshop's figure
  ASSERT_EQ(one.flight.stages.size(), 1u);
  EXPECT_NEAR(one.flight.stages[0].t_burn_s, m_p1 / 290.0, 1e-6);

  const double m_p = 250000, m_d = 27777.7778;
  const RunResult two = fly_staging("staging_two.ini");
  const double dv1 = v_e * std::log((2 * m_p + 2 * m_d) / (m_p + 2 * m_d));
  const double dv2 = v_e * std::log((m_p + m_d) / m_d);
  EXPECT_NEAR(speed(two.flight.burnout.x) / (dv1 + dv2), 1.0, 1e-9);
  EXPECT_NEAR(dv1 + dv2, 8533.0, 0.05);
  ASSERT_EQ(two.flight.stages.size(), 2u);
  EXPECT_NEAR(two.flight.stages[0].dv_m_s / dv1, 1.0, 1e-9);
  EXPECT_NEAR(two.flight.stages[1].dv_m_s / dv2, 1.0, 1e-9);
  EXPECT_NEAR(two.flight.stages[0].t_burn_s, m_p / 290.0, 1e-6);
}

TEST(GuidedMars, ReachesTheTargetApoapsisAndInclination) {
  FlightSetup s = prepare_flight(load_scenario(kDir + "/mars_guided.ini"));
  const RunResult r = fly_scenario(s);
  ASSERT_EQ(r.flight.coast_end.reason, StopReason::kApoapsis);
  const auto& a = r.flight.coast_end;
  const double apo_km = (std::sqrt(a.x[0] * a.x[0] + a.x[1] * a.x[1] + a.x[2] * a.x[2]) - s.scenario.planet.radius_m) / 1e3;
  const double inc = inclination_deg(a.x);
  std::printf("guided Mars ascent: cut-off t = %.3f s, apoapsis %.4f km at t = %.2f s, inclination %.4f deg, "
              "circularisation %.3f m/s (%.3f kg)\n", r.flight.burnout.t, apo_km, a.t, inc,
              r.flight.circularisation.dv_m_s, r.flight.circularisation.propellant_kg);
  EXPECT_NEAR(apo_km, 390.0, 1.0);
  EXPECT_NEAR(inc, 45.0, 0.1);
  // The guidance, not the propellant, ended the burn.
  EXPECT_LT(r.flight.burnout.t, 142.5);
  EXPECT_GT(r.flight.burnout.x[6], s.scenario.vehicle.dry_mass_kg);
}

// A pointing error is added to every commanded attitude, the command
// itself unchanged: the same poll with and without it differs by exactly
// the error (the law sees the same state).
TEST(GuidedMars, PointingErrorOffsetsEveryCommandedAttitude) {
  FlightSetup s = prepare_flight(load_scenario(kDir + "/mars_guided.ini"));
  FlightSetup e = prepare_flight(load_scenario(kDir + "/mars_guided.ini", {"guidance.pointing_error_pitch_deg=0.5",
                                                                           "guidance.pointing_error_azimuth_deg=-0.25"}));
  Guidance a(s.scenario), b(e.scenario);
  State x = s.x0;
  int checked = 0;
  for (double t : {0.0, 2.0, 4.0, 20.0}) {  // vertical rise, then the law (same state each time)
    const FrameCommand ca = a.command(t, 2.0, x), cb = b.command(t, 2.0, x);
    if (!ca.thrust.engine_on || ca.thrust.mode != ThrustMode::kAttitude) continue;
    ++checked;
    EXPECT_NEAR(cb.thrust.pitch_rad - ca.thrust.pitch_rad, 0.5 * kDegToRad, 1e-15) << t;
    EXPECT_NEAR(cb.thrust.azimuth_rad - ca.thrust.azimuth_rad, -0.25 * kDegToRad, 1e-15) << t;
  }
  EXPECT_GT(checked, 0);
  const RunResult ra = fly_scenario(s), rb = fly_scenario(e);
  EXPECT_NE(ra.flight.coast_end.x[0], rb.flight.coast_end.x[0]);
}

TEST(Profile, InterpolatesTheAnglesLinearlyInTime) {
  const Scenario sc = load_scenario(kDir + "/mars_woolley.ini",
                                    {"guidance.mode=profile", "guidance.profile=0 -0.2 0; 50 -1.2 0.5; 100 -1.2 1.5"});
  Guidance g(sc);
  const State x{};
  auto eps = [&](double t) { return g.command(t, 2.0, x).thrust.eps_rad * kRadToDeg; };
  auto psi = [&](double t) { return g.command(t, 2.0, x).thrust.psi_rad * kRadToDeg; };
  EXPECT_NEAR(eps(0), -0.2, 1e-12);
  EXPECT_NEAR(eps(25), -0.7, 1e-12);
  EXPECT_NEAR(psi(75), 1.0, 1e-12);
  EXPECT_NEAR(eps(120), -1.2, 1e-12);  // held after the last point
  EXPECT_TRUE(g.command(100, 2.0, x).thrust.engine_on);
  EXPECT_FALSE(g.command(144, 2.0, x).thrust.engine_on);  // past the burn time
  // The same table as attitudes: pitch and azimuth.
  const Scenario sa = load_scenario(kDir + "/mars_woolley.ini",
                                    {"guidance.mode=profile", "guidance.profile_mode=attitude",
                                     "guidance.profile=0 90 90; 20 70 80"});
  Guidance ga(sa);
  const FrameCommand c = ga.command(10, 2.0, x);
  EXPECT_EQ(c.thrust.mode, ThrustMode::kAttitude);
  EXPECT_NEAR(c.thrust.pitch_rad * kRadToDeg, 80.0, 1e-12);
  EXPECT_NEAR(c.thrust.azimuth_rad * kRadToDeg, 85.0, 1e-12);
}

TEST(Staging, StageMassesMustAddUp) {
  EXPECT_THROW(load_scenario(kDir + "/staging_two.ini", {"vehicle.mass_kg=1000"}), ConfigError);
  EXPECT_THROW(load_scenario(kDir + "/staging_two.ini", {"vehicle.stage_dry_kg=1"}), ConfigError);
}

}  // namespace
}  // namespace marsim::guidance
