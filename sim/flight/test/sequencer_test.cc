// The flight sequencer flies unframed (one frame with no end) and framed
// flights with the same code: the two agree to the integrator's tolerance,
// a staged vehicle stages in both, and the float128 reference stages too.
#include "sim/flight/sequencer.h"

#include <gtest/gtest.h>

#include <array>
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

// Each accepted step is counted in the phase it starts in (the burn below
// the atmosphere table's top, above it, the coast), checked against the
// flight's own step polynomials as the distributed integrator publishes
// them: each one's start time and start state, classified here. The burn's
// and the coast's step lengths add up to their durations.
TEST(FlightSequencer, CountsEachStepInThePhaseItStartsIn) {
  for (const char* method : {"rkf78", "dopri87"}) {
    SCOPED_TRACE(method);
    const FlightSetup s = setup("mars_woolley.ini", {std::string("integrator.method=") + method});
    std::vector<TaylorStepRecord> steps;
    const FrameSink sink = [&](double, const State&, const std::vector<TaylorStepRecord>& frame,
                               const std::vector<FlightEvent>&) { steps.insert(steps.end(), frame.begin(), frame.end()); };
    const RunResult r = run_framed(s, 2.0, [&](double t_k, double period, const State&) {
      FrameCommand c = unframed_command(s);
      c.thrust.engine_on = t_k < s.scenario.burn.duration_s;
      if (!(s.scenario.burn.duration_s < t_k + period)) c.cutoff_t_s = -1;
      return c;
    }, nullptr, &sink);
    ASSERT_EQ(r.flight.ended_by, EndedBy::kApoapsis);
    std::array<PhaseSteps, kStepPhases> mine{};
    const double top_m = s.model.atmosphere->top_m();
    for (const auto& st : steps) {
      State x0{};
      for (int i = 0; i < kStateSize; ++i) x0[i] = st.coefficients[i * (st.order + 1)];
      const int p = st.t0_s >= r.flight.burnout.t ? 2 : std::sqrt(x0[0] * x0[0] + x0[1] * x0[1] + x0[2] * x0[2]) - s.model.planet.radius_m < top_m ? 0 : 1;
      mine[p].add(st.h_s);
    }
    const auto& got = r.flight.steps_by_phase;
    EXPECT_EQ(got[0].steps + got[1].steps + got[2].steps, r.flight.stats.steps);
    for (int p = 0; p < kStepPhases; ++p) {
      EXPECT_EQ(got[p].steps, mine[p].steps) << kStepPhaseNames[p];
      if (!got[p].steps) continue;
      EXPECT_NEAR(got[p].min_s, mine[p].min_s, 1e-9 * mine[p].max_s) << kStepPhaseNames[p];
      EXPECT_NEAR(got[p].max_s, mine[p].max_s, 1e-9 * mine[p].max_s) << kStepPhaseNames[p];
    }
    EXPECT_GT(got[0].steps, 0);  // Woolley burns out at 37 km, under the table's top
    EXPECT_EQ(got[1].steps, 0);
    EXPECT_NEAR(got[0].sum_s, r.flight.burnout.t, 1e-9);
    EXPECT_NEAR(got[2].sum_s, r.flight.coast_end.t - r.flight.burnout.t, 1e-6);
  }
}

}  // namespace
}  // namespace marsim
