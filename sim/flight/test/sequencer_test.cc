// The flight sequencer flies unframed (one frame with no end) and framed
// flights with the same code: the two agree to the integrator's tolerance,
// a staged vehicle stages in both, and the float128 reference stages too.
#include "sim/flight/sequencer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/flight/run.h"

namespace marsim {
namespace {

const std::string kScenarios = std::string(MARSIM_SOURCE_DIR) + "/scenarios/";

FlightSetup setup(const std::string& name, const std::vector<std::string>& sets = {}) {
  return prepare_flight(load_scenario(kScenarios + name, sets));
}

// The scenario's fixed burn, one frame at a time (what the guidance
// process commands in fixed mode).
RunResult fly_in_frames(const FlightSetup& s, double period_s) {
  return run_framed(s, period_s, [&](double t_k, double period, const State&) {
    FrameCommand c = unframed_command(s);
    c.thrust.engine_on = t_k < s.scenario.burn.duration_s;
    if (!(s.scenario.burn.duration_s < t_k + period)) c.cutoff_t_s = -1;
    return c;
  });
}

double relative_distance(const State& a, const State& b, int first) {
  double d = 0, n = 0;
  for (int i = first; i < first + 3; ++i) {
    d += (a[i] - b[i]) * (a[i] - b[i]);
    n += b[i] * b[i];
  }
  return std::sqrt(d / n);
}

// Frames cut the steps at every frame boundary, so framed and unframed
// flights differ by the integrators' local errors, amplified over the
// ascent by ~1e2 (docs/tsi.md): at tolerance 1e-12, burn-out within 1e-12
// and apoapsis within 1e-10 (relative). A lost frame, a cut-off or a phase
// change at the wrong time moves them by far more.
TEST(FlightSequencer, FramedAndUnframedFlightsAgreeToTheTolerance) {
  for (const char* method : {"tsi", "dopri87"}) {
    SCOPED_TRACE(method);
    const FlightSetup s = setup("mars_woolley.ini", {std::string("integrator.method=") + method,
                                                     "integrator.tolerance=1e-12"});
    const RunResult one = run_flight(s), framed = fly_in_frames(s, 2.0);
    EXPECT_EQ(one.flight.burnout.t, framed.flight.burnout.t);
    EXPECT_LT(relative_distance(one.flight.burnout.x, framed.flight.burnout.x, 0), 1e-12);
    EXPECT_LT(relative_distance(one.flight.burnout.x, framed.flight.burnout.x, 3), 1e-12);
    EXPECT_EQ(one.flight.coast_end.reason, StopReason::kApoapsis);
    EXPECT_EQ(framed.flight.coast_end.reason, StopReason::kApoapsis);
    EXPECT_LT(relative_distance(one.flight.coast_end.x, framed.flight.coast_end.x, 0), 1e-10);
    EXPECT_LT(relative_distance(one.flight.coast_end.x, framed.flight.coast_end.x, 3), 1e-10);
    EXPECT_NEAR(one.flight.coast_end.t, framed.flight.coast_end.t, 1e-6);
    // Framed flights take more steps (every frame boundary ends one).
    EXPECT_GT(framed.flight.stats.steps, one.flight.stats.steps);
  }
}

// Gravity-free staging (the workshop's comparison): each stage gains
// v_e ln(m_start / m_end), unframed, framed, and in float128.
TEST(FlightSequencer, StagesUnframedFramedAndInQuadPrecision) {
  const FlightSetup s = setup("staging_two.ini");
  ASSERT_EQ(s.scenario.stages.size(), 2u);
  const double v_e = kG0_m_s2 * s.scenario.vehicle.isp_s;
  const RunResult one = run_flight(s), framed = fly_in_frames(s, s.scenario.guidance.period_s);
  const FlightResult<quad> ref = run_reference(s);
  double m = s.scenario.vehicle.mass_kg;
  for (size_t j = 0; j < s.scenario.stages.size(); ++j) {
    const auto& st = s.scenario.stages[j];
    double m_end = m - st.propellant_kg;
    const double dv = v_e * std::log(m / m_end);
    for (const auto* r : {&one.flight, &framed.flight}) {
      ASSERT_EQ(r->stages.size(), s.scenario.stages.size());
      EXPECT_NEAR(r->stages[j].dv_m_s, dv, 1e-9 * dv);
    }
    ASSERT_EQ(ref.stages.size(), s.scenario.stages.size());
    EXPECT_NEAR(ref.stages[j].dv_m_s, dv, 1e-12 * dv);
    m = m_end - st.dry_kg;
  }
  const double m_final = s.scenario.stages.back().dry_kg;
  EXPECT_NEAR(one.flight.burnout.x[6], m_final, 1e-9);
  EXPECT_NEAR(static_cast<double>(ref.burnout.x[6]), m_final, 1e-9);
}

}  // namespace
}  // namespace marsim
