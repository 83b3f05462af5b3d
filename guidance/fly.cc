#include "guidance/fly.h"

#include <cmath>
#include <cstdio>

#include "guidance/guidance.h"
#include "sim/scenario/atmosphere_cache.h"
#include "sim/text/number_text.h"

namespace marsim::guidance {

namespace {

double frame_period_s(const Scenario& sc, double frames_s) {
  if (frames_s <= 0 && (sc.guidance.mode != GuidanceMode::kFixed || !sc.stages.empty()))
    frames_s = sc.guidance.period_s;
  return frames_s;
}

}  // namespace

RunResult fly_scenario(const FlightSetup& setup, double frames_s, StepObserver<double>* observer,
                       const FrameSink* sink) {
  const Scenario& sc = setup.scenario;
  frames_s = frame_period_s(sc, frames_s);
  if (frames_s <= 0) return run_flight(setup, observer, sink);
  Guidance g(sc);
  // A target out of reach comes in the command: the flight ends there,
  // target_unreachable, as the distributed integrator ends it.
  return run_framed(setup, frames_s, [&](double t, double p, const State& x) { return g.command(t, p, x); },
                    observer, sink);
}

SolveResult solve_key_for_apoapsis(const ScenarioText& scenario, const std::string& section_key, double target_km,
                                   const SolveOptions& options) {
  const std::string section = section_key.substr(0, section_key.find('.'));
  const std::string key = section_key.substr(section_key.find('.') + 1);
  const IniValue* v = scenario.value(section, key);
  if (!v) throw ConfigError(options.asked_by + " " + section_key + ": the scenario has no such key");
  const double x0 = std::stod(v->text);
  AtmosphereCache own;  // the trials share the atmosphere unless they vary it
  AtmosphereCache* atm = options.atmosphere ? options.atmosphere : &own;
  const FlightSetup base = prepare_flight(scenario.load(), atm);
  auto fly = [&](double x) {  // a trial: the key set in memory, no file read
    return fly_scenario(prepare_flight(scenario.load({section_key + "=" + significant_text(x, 17)}), atm), 0.0,
                        options.observer);
  };
  return solve_for_apoapsis(fly, [&](const RunResult& r) { return apoapsis_km(base, r); }, x0,
                            std::max(1e-3, std::abs(x0) * 1e-3), -HUGE_VAL, HUGE_VAL, target_km, options.trace);
}

}  // namespace marsim::guidance
