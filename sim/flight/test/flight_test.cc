// The flight model under TSI, Runge-Kutta and the float128 reference:
// invariants of a Kepler coast, the launch conversion, and agreement of the
// methods on the Woolley ascent.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <unistd.h>

#include "sim/flight/setup.h"
#include "sim/model/reference_frames.h"
#include "sim/propagators/rk_propagator.h"
#include "sim/flight/run.h"
#include "sim/flight/solve.h"
#include "sim/propagators/tsi_propagator.h"
#include "testing/text_files.h"

namespace marsim {
namespace {

const std::string kWoolley = std::string(MARSIM_SOURCE_DIR) + "/scenarios/mars_woolley.ini";

double energy(const State& x, double mu) {
  const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
  return 0.5 * (x[3] * x[3] + x[4] * x[4] + x[5] * x[5]) - mu / r;
}
Vec3<double> momentum(const State& x) {
  return cross(Vec3<double>{x[0], x[1], x[2]}, Vec3<double>{x[3], x[4], x[5]});
}

TEST(KeplerCoast, TsiConservesEnergyAndAngularMomentumOverTenOrbits) {
  FlightModel fm;  // vacuum, engine off
  const double mu = fm.planet.mu_m3_s2;
  // An inclined ellipse: periapsis 200 km, apoapsis 2000 km.
  const double rp = fm.planet.radius_m + 200e3, ra = fm.planet.radius_m + 2000e3;
  const double a = 0.5 * (rp + ra);
  const double vp = std::sqrt(mu * (2 / rp - 1 / a));
  const double inc = 0.7;
  const State x0{rp, 0, 0, 0, vp * std::cos(inc), vp * std::sin(inc), 100.0};
  const double period = 2 * kPi * std::sqrt(a * a * a / mu);
  TsiOptions opt;
  opt.tolerance = 1e-15;
  TsiPropagator<double> tsi(fm, opt);
  StopRequest stop;
  stop.t_end_s = 10 * period;
  stop.at_impact = false;
  const auto end = tsi.propagate(ThrustCommand{}, 0.0, x0, stop, nullptr);
  ASSERT_EQ(end.reason, StopReason::kTime);
  const double e0 = energy(x0, mu), e1 = energy(end.x, mu);
  EXPECT_LT(std::abs((e1 - e0) / e0), 1e-12);
  const auto h0 = momentum(x0), h1 = momentum(end.x);
  EXPECT_LT(norm(h1 - h0) / norm(h0), 1e-12);
  // Ten periods later the vehicle is back at periapsis.
  EXPECT_LT(std::hypot(end.x[0] - x0[0], end.x[1] - x0[1], end.x[2] - x0[2]) / rp, 1e-10);
  EXPECT_LT(tsi.stats().steps, 400);
}

TEST(Drag, CoefficientThroughTheKnotsOfTheSpec) {
  // (M, C_D) = (0, 0.2), (0.5, 0.2), (1.0, 0.4), (1.3, 0.57), (2.5, 0.4),
  // (4.0, 0.3), constant beyond (docs/model.md).
  const DragTable d;
  const double knots[][2] = {{0, 0.2}, {0.5, 0.2}, {1.0, 0.4}, {1.3, 0.57}, {2.5, 0.4}, {4.0, 0.3}};
  for (const auto& k : knots) EXPECT_NEAR(d.eval(k[0]), k[1], 1e-15) << k[0];
  EXPECT_NEAR(d.eval(0.75), 0.3, 1e-15);   // halfway between 0.5 and 1.0
  EXPECT_NEAR(d.eval(1.9), 0.485, 1e-15);  // halfway between 1.3 and 2.5
  EXPECT_EQ(d.eval(9.0), 0.3);
  // Continuous at every knot: both segments meet there.
  for (int j = 1; j < DragTable::kKnots; ++j) {
    const double m = d.mach[j];
    EXPECT_NEAR(d.c0(j - 1) + d.c1(j - 1) * m, d.c0(j) + d.c1(j) * m, 1e-15) << m;
  }
}

TEST(Launch, ConversionGivesTheRequestedGroundVelocity) {
  LaunchSite s{20.0, 74.5, -0.6, 60.0, 75.0, 45.0};
  Planet p;
  const State x = launch_state(s, p, 100.0);
  const Derived d = derive(0.0, x, p, nullptr);
  EXPECT_NEAR(d.latitude_deg, 20.0, 1e-12);
  EXPECT_NEAR(d.longitude_deg, 74.5, 1e-12);
  EXPECT_NEAR(d.altitude_km, -0.6, 1e-9);
  EXPECT_NEAR(d.ground_speed_m_s, 60.0, 1e-9);
  EXPECT_NEAR(d.flight_path_deg, 75.0, 1e-9);
  EXPECT_NEAR(d.heading_deg, 45.0, 1e-9);
  // Inertial speed adds the surface rotation Omega R cos(lat) eastward.
  const Vec3<double> vg = ground_velocity(x, p);
  const Vec3<double> v{x[3], x[4], x[5]};
  EXPECT_NEAR(norm(v - vg), p.omega_rad_s * (p.radius_m - 600) * std::cos(20 * kDegToRad), 1e-9);
}

TEST(Thrust, GimbalAnglesPointAsTheSpecSays) {
  // At a state with V_G east and horizontal, eps_T > 0 tilts thrust up and
  // psi_T > 0 yaws it to the right of the velocity (south).
  FlightModel fm;
  fm.vehicle.thrust_N = 1000;
  fm.vehicle.isp_s = 300;
  fm.planet.omega_rad_s = 0;
  const State x{fm.planet.radius_m, 0, 0, 0, 100.0, 0, 100.0};
  auto accel = [&](double eps, double psi) {
    ThrustCommand c;
    c.engine_on = true;
    c.eps_rad = eps;
    c.psi_rad = psi;
    State dx;
    flight_rhs<double>(fm, c, 0.0, x.data(), dx.data());
    const double g = fm.planet.mu_m3_s2 / (x[0] * x[0]);
    return Vec3<double>{dx[3] + g, dx[4], dx[5]};  // thrust only (r along +x)
  };
  const auto up = accel(0.3, 0.0);
  EXPECT_NEAR(up.x, 10.0 * std::sin(0.3), 1e-12);  // radial = up
  EXPECT_NEAR(up.y, 10.0 * std::cos(0.3), 1e-12);  // east = along V_G
  const auto right = accel(0.0, 0.3);
  EXPECT_NEAR(right.z, -10.0 * std::sin(0.3), 1e-12);  // south is -z here
}

TEST(Thrust, TurningAttitudeReachesTheCommandAtTheFrameEnd) {
  // Constant angular acceleration from pitch 90 deg at rest to 80 deg in
  // dt = 2 s: alpha = 2 (theta_cmd - theta)/dt^2 (docs/guidance.md, Attitude dynamics).
  FlightModel fm;
  fm.planet.omega_rad_s = 0;
  fm.planet.mu_m3_s2 = 0;
  fm.vehicle.thrust_N = 1000;
  fm.vehicle.isp_s = 300;
  ThrustCommand c;
  c.engine_on = true;
  c.mode = ThrustMode::kAttitude;
  c.turning = true;
  c.t_ref_s = 10.0;
  c.pitch_rad = 90 * kDegToRad;
  c.azimuth_rad = 90 * kDegToRad;
  c.pitch_accel = 2 * ((80 - 90) * kDegToRad) / 4.0;
  const State x{fm.planet.radius_m, 0, 0, 0, 0, 0, 100.0};
  State dx;
  flight_rhs<double>(fm, c, 12.0, x.data(), dx.data());
  // Up is +x, east is +y here: pitch 80 deg above the horizon, eastward.
  EXPECT_NEAR(std::atan2(dx[3], dx[4]) * kRadToDeg, 80.0, 1e-12);
  flight_rhs<double>(fm, c, 11.0, x.data(), dx.data());
  EXPECT_NEAR(std::atan2(dx[3], dx[4]) * kRadToDeg, 87.5, 1e-12);  // a quarter of the way at half time
  // TSI expands the time-dependent direction (sin, cos of a polynomial in t)
  // and agrees with Dormand-Prince over the frame.
  TsiOptions o;
  o.tolerance = 1e-14;
  TsiPropagator<double> tsi(fm, o);
  RkOptions ro;
  ro.tolerance = 1e-14;
  auto dp = make_rk_propagator("dopri87", fm, ro);
  StopRequest stop;
  stop.t_end_s = 12.0;
  stop.at_impact = false;
  const auto a = tsi.propagate(c, 10.0, x, stop, nullptr);
  const auto b = dp->propagate(c, 10.0, x, stop, nullptr);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(a.x[i], b.x[i], 1e-9 * std::max(1.0, std::abs(b.x[i]))) << i;
}

FlightSetup woolley(const std::vector<std::string>& sets) {
  return prepare_flight(load_scenario(kWoolley, sets));
}

double rel(const StateT<double>& a, const StateT<quad>& b, int from, int to) {
  double d = 0, n = 0;
  for (int i = from; i < to; ++i) {
    const double q = static_cast<double>(b[i]);
    d += (a[i] - q) * (a[i] - q);
    n += q * q;
  }
  return std::sqrt(d / n);
}

TEST(Woolley, TsiRkf78AndQuadReferenceAgreeOn60msLaunch) {
  FlightSetup s = woolley({"launch.ground_speed_m_s=60", "launch.flight_path_deg=75",
                           "integrator.tolerance=1e-14"});
  s.scenario.integrator.method = "tsi";
  const RunResult tsi = run_flight(s);
  s.scenario.integrator.method = "rkf78";
  const RunResult rkf = run_flight(s);
  const auto ref = run_reference(s, 1e-28);
  for (int part = 0; part < 2; ++part) {
    const int a = 3 * part, b = 3 * part + 3;
    double d = 0, n = 0;
    for (int i = a; i < b; ++i) {
      d += std::pow(tsi.flight.burnout.x[i] - rkf.flight.burnout.x[i], 2);
      n += std::pow(rkf.flight.burnout.x[i], 2);
    }
    EXPECT_LT(std::sqrt(d / n), 1e-8) << (part ? "velocity" : "position");
    EXPECT_LT(rel(tsi.flight.burnout.x, ref.burnout.x, a, b), 1e-8);
    EXPECT_LT(rel(rkf.flight.burnout.x, ref.burnout.x, a, b), 1e-8);
  }
  EXPECT_NEAR(tsi.flight.burnout.x[6], static_cast<double>(ref.burnout.x[6]), 1e-10);
  EXPECT_EQ(tsi.flight.coast_end.reason, StopReason::kApoapsis);
  EXPECT_NEAR(tsi.flight.coast_end.t, static_cast<double>(ref.coast_end.t), 1e-6);
}

TEST(Woolley, TsiAndRkf78AgreeThroughTheFittedAtmosphereAsThroughTheSpline) {
  auto diff = [](const char* model) {
    FlightSetup s = woolley({"launch.ground_speed_m_s=60", "launch.flight_path_deg=75",
                             "integrator.tolerance=1e-14", std::string("atmosphere.model=") + model});
    const RunResult tsi = run_flight(s);
    s.scenario.integrator.method = "rkf78";
    const RunResult rkf = run_flight(s);
    double d = 0, n = 0;
    for (int i = 0; i < 3; ++i) {
      d += std::pow(tsi.flight.coast_end.x[i] - rkf.flight.coast_end.x[i], 2);
      n += std::pow(rkf.flight.coast_end.x[i], 2);
    }
    return std::sqrt(d / n);
  };
  const double fitted = diff("fit"), spline = diff("spline");
  std::printf("TSI - RKF78 at apoapsis, 1e-14: fitted atmosphere %.3e, stand-in spline %.3e\n",
              fitted, spline);
  EXPECT_LT(fitted, 1e-10);
  EXPECT_LT(spline, 1e-10);
}

TEST(Atmosphere, TablesInSeveralFilesFormOneGrid) {
  // The shipped column copied to latitudes 10 and 30 in two files: a grid of
  // two identical columns, so the blend at any latitude is the column itself.
  const std::string src = std::string(MARSIM_SOURCE_DIR) + "/data/mars-gram/MarsGRAMNominal.txt";
  const std::string text = marsim::test::read_text(src);
  std::vector<std::string> files;
  for (const char* lat : {"10.00", "30.00"}) {
    std::string t = text;
    for (size_t at = t.find("  18.44  "); at != std::string::npos; at = t.find("  18.44  ", at + 1))
      t.replace(at + 2, 5, lat);
    files.push_back(::testing::TempDir() + "marsim_grid_" + lat + "_" + std::to_string(::getpid()) + ".txt");
    std::ofstream(files.back()) << t;
  }
  FlightSetup two = woolley({"atmosphere.table=" + files[0] + ", " + files[1], "launch.latitude_deg=20"});
  ASSERT_TRUE(two.grid);
  EXPECT_EQ(two.grid->latitudes().size(), 2u);
  FlightSetup one = woolley({"launch.latitude_deg=20"});
  const RunResult a = run_flight(two), b = run_flight(one);
  EXPECT_NEAR(a.flight.coast_end.t, b.flight.coast_end.t, 1e-6);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a.flight.coast_end.x[i], b.flight.coast_end.x[i], 1e-3);
  for (const auto& f : files) std::remove(f.c_str());
}

TEST(Woolley, QuadReferenceIsConverged) {
  // The reference at 1e-28 and 1e-32 agree far below what double reaches.
  FlightSetup s = woolley({});
  const auto a = run_reference(s, 1e-26), b = run_reference(s, 1e-30);
  for (int i = 0; i < kStateSize; ++i) {
    const quad d = abs(a.coast_end.x[i] - b.coast_end.x[i]);
    EXPECT_LT(static_cast<double>(d), 1e-14 * std::max(1.0, std::abs(static_cast<double>(b.coast_end.x[i]))));
  }
}

TEST(Woolley, ThesisLaunchIsIllConditionedButEveryMethodConverges) {
  // Ground speed 1e-5 km/s at FPA 89 deg: the velocity direction turns in the
  // first seconds, so local errors there are amplified by the rest of the
  // ascent. Each method at 1e-12 stays within 1e-6 of the reference at
  // apoapsis; the figures go in the closing note (bench/tsi_vs_rkf78).
  FlightSetup s = woolley({"integrator.tolerance=1e-12"});
  const auto ref = run_reference(s, 1e-28);
  for (const char* m : {"tsi", "rkf78", "dopri87"}) {
    s.scenario.integrator.method = m;
    const RunResult r = run_flight(s);
    const double e = rel(r.flight.coast_end.x, ref.coast_end.x, 0, 3);
    std::printf("thesis launch, %s at 1e-12: apoapsis position error %.3e\n", m, e);
    EXPECT_LT(e, 1e-6) << m;
  }
  // TSI's thesis pre-phase option (1 s of RKF78 at 1e-15) gives the same flight.
  s.scenario.integrator.method = "tsi";
  s.scenario.integrator.prephase_s = 1.0;
  const RunResult pre = run_flight(s);
  EXPECT_LT(rel(pre.flight.coast_end.x, ref.coast_end.x, 0, 3), 1e-6);
}

TEST(Woolley, ScottMartiniRuleAgreesWithJorbaZou) {
  FlightSetup s = woolley({"launch.ground_speed_m_s=60", "launch.flight_path_deg=75",
                           "integrator.tolerance=1e-13"});
  const RunResult jz = run_flight(s);
  s.scenario.integrator.step_rule = taylor::StepRule::kScottMartini;
  const RunResult sm = run_flight(s);
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(sm.flight.coast_end.x[i], jz.flight.coast_end.x[i], 1e-9 * 4e6);
  s.scenario.integrator.order = 12;  // fixed order
  const RunResult k12 = run_flight(s);
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(k12.flight.coast_end.x[i], jz.flight.coast_end.x[i], 1e-9 * 4e6);
}

TEST(Woolley, TsiEndsStepsOnKnotsAndBounds) {
  // Every C_D knot and section bound the flight crosses ends a step: TSI's
  // event-ended steps are at least the number of regime changes along the way.
  FlightSetup s = woolley({"launch.ground_speed_m_s=60", "launch.flight_path_deg=75"});
  struct Count : StepObserver<double> {
    const FlightModel* fm;
    Regime last{};
    int changes = 0;
    bool first = true;
    void on_step(const double& t, const State& x) override {
      State dx;
      Regime r;
      flight_rhs<double>(*fm, ThrustCommand{}, t, x.data(), dx.data(), &r);
      if (!first && !(r == last)) ++changes;
      first = false;
      last = r;
    }
  } count;
  count.fm = &s.model;
  const RunResult r = run_flight(s, &count);
  EXPECT_GT(count.changes, 10);
  EXPECT_GE(r.flight.stats.event_steps, count.changes);
}

TEST(Woolley, TsiCountsTheStepsItsDragAndMachSeriesCut) {
  // Without drag no step is cut by the drag or Mach series; with it, at
  // 1e-12, the Mach series cuts steps short of the knots it approaches
  // (the benchmark's step anatomy; on the full tape: this flight's such
  // steps are beyond Mach 4, where the constant-C_D tape's Mach bound has
  // no temperature polynomial in it and cuts none, below), and no step is
  // counted twice.
  const std::vector<std::string> launch = {"launch.ground_speed_m_s=60", "launch.flight_path_deg=75",
                                           "integrator.tolerance=1e-12"};
  FlightSetup s = woolley(launch);
  const IntegratorStats with = run_flight(s).flight.stats;
  EXPECT_LE(with.event_steps + with.drag_limited_steps + with.mach_limited_steps, with.steps);
  std::vector<std::string> vacuum = launch;
  vacuum.push_back("vehicle.drag=off");
  const IntegratorStats without = run_flight(woolley(vacuum)).flight.stats;
  EXPECT_EQ(without.drag_limited_steps, 0);
  EXPECT_EQ(without.mach_limited_steps, 0);
  EXPECT_LT(without.steps, with.steps);
  // Runge-Kutta has no such limits.
  s.scenario.integrator.method = "rkf78";
  const IntegratorStats rk = run_flight(s).flight.stats;
  EXPECT_EQ(rk.drag_limited_steps + rk.mach_limited_steps, 0);

  // A cap on the step shorter than either series' limit sets every step the
  // events leave alone: none is counted as drag- or Mach-limited, and the
  // burn's 100 s take at least 100 / cap steps.
  TsiOptions o;
  o.tolerance = 1e-12;
  o.max_step_s = 0.05;
  TsiPropagator<double> capped(s.model, o);
  StopRequest stop;
  stop.t_end_s = 100.0;
  const Stop<double> end = capped.propagate(s.burn_command, 0.0, s.x0, stop, nullptr);
  EXPECT_EQ(end.reason, StopReason::kTime);
  EXPECT_GE(capped.stats().steps, 2000);
  EXPECT_EQ(capped.stats().drag_limited_steps, 0);
  EXPECT_EQ(capped.stats().mach_limited_steps, 0);
  // Uncapped over the same 100 s, on the full tape, the Mach series does
  // cut steps; on the constant-C_D tape beyond Mach 4 fewer or none.
  o.max_step_s = HUGE_VAL;
  o.flat_drag = false;
  TsiPropagator<double> free(s.model, o);
  free.propagate(s.burn_command, 0.0, s.x0, stop, nullptr);
  EXPECT_GT(free.stats().mach_limited_steps, 0);
  o.flat_drag = true;
  TsiPropagator<double> flat(s.model, o);
  flat.propagate(s.burn_command, 0.0, s.x0, stop, nullptr);
  EXPECT_GT(flat.stats().flat_drag_steps, 0);
  EXPECT_LT(flat.stats().mach_limited_steps, free.stats().mach_limited_steps);
}

TEST(Solve, ThrustElevationReachesTheTargetApoapsis) {
  FlightSetup s = woolley({"burn.eps_deg=-0.3"});
  const SolveResult sol = solve_eps_for_apoapsis(s, 390.0);
  // An independent flight at the solved angle reaches 390 km.
  EXPECT_NEAR(apoapsis_for_eps(s, sol.value), 390.0, 1e-3);
  EXPECT_NEAR(sol.apoapsis_km, 390.0, 1e-3);
  // The apoapsis grows with the elevation, so a slightly higher angle overshoots.
  EXPECT_GT(apoapsis_for_eps(s, sol.value + 1e-3), 390.0);
  EXPECT_LT(apoapsis_for_eps(s, sol.value - 1e-3), 390.0);
  EXPECT_LT(sol.simulations, 60);
}

TEST(Circularisation, DeltaVAndPropellant) {
  FlightSetup s = woolley({"target.inclination_deg=10", "target.plane_change=on"});
  // A state at apoapsis with horizontal speed 3000 m/s in the equatorial plane.
  const double r = s.scenario.planet.radius_m + 390e3;
  const State x{r, 0, 0, 0, 3000, 0, 65.0};
  const Circularisation c = circularise(s, x);
  const double v2 = std::sqrt(s.scenario.planet.mu_m3_s2 / r), di = 10 * kDegToRad;
  const double dv = std::sqrt(3000.0 * 3000 + v2 * v2 - 2 * 3000 * v2 * std::cos(di));
  EXPECT_NEAR(c.dv_m_s, dv, 1e-9);
  EXPECT_NEAR(c.propellant_kg, 65.0 * (1 - std::exp(-dv / (kG0_m_s2 * 256))), 1e-12);
}

// --solve's progress: every trial is told, with its input and apoapsis, as
// many as the result counts (a linear "apoapsis" 2 x + 1, root at x = 2).
TEST(Solve, TraceTellsEveryTrial) {
  double last_x = 0;
  std::vector<std::pair<double, double>> told;
  const SolveResult sol = solve_for_apoapsis(
      [&](double x) { last_x = x; return RunResult{}; }, [&](const RunResult&) { return 2 * last_x + 1; },
      0.0, 0.5, -10, 10, 5.0, [&](int n, double x, double apo) {
        EXPECT_EQ(n, static_cast<int>(told.size()) + 1);
        told.emplace_back(x, apo);
      });
  EXPECT_NEAR(sol.value, 2.0, 1e-12);
  ASSERT_EQ(static_cast<int>(told.size()) + 1, sol.simulations);  // the last flight, at the solution, is no trial
  for (const auto& [x, apo] : told) EXPECT_EQ(apo, 2 * x + 1);
}

}  // namespace
}  // namespace marsim

