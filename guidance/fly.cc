#include "guidance/fly.h"

#include <stdexcept>

#include "guidance/guidance.h"

namespace marsim::guidance {

RunResult fly_scenario(const FlightSetup& setup, double frames_s, StepObserver<double>* observer) {
  const Scenario& sc = setup.scenario;
  if (frames_s <= 0 && (sc.guidance.mode != GuidanceMode::kFixed || !sc.stages.empty()))
    frames_s = sc.guidance.period_s;
  if (frames_s <= 0) return run_flight(setup, observer);
  Guidance g(sc);
  return run_framed(setup, frames_s, [&](double t, double p, const State& x) {
    const FrameCommand c = g.command(t, p, x);
    if (!g.failure().empty()) throw std::runtime_error("guidance: " + g.failure());
    return c;
  }, observer);
}

}  // namespace marsim::guidance
