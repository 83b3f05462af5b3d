#include "sim/flight/recorded.h"

#include <cmath>
#include <memory>

#include "sim/model/reference_frames.h"

namespace marsim {

RunResult run_recorded(const FlightSetup& setup, double period_s, const GuidanceFunction& guidance,
                       const FrameSink& sink, StepObserver<double>* observer) {
  FlightSequencer<double> fs(setup);
  fs.set_observer(observer);
  std::vector<TaylorStepRecord> steps;
  std::vector<FlightEvent> events;
  if (period_s <= 0) {
    const State x0 = fs.x();
    fs.advance(HUGE_VAL, unframed_command(setup), nullptr, &steps, &events);
    sink(0.0, x0, steps, events);
    return fs.result();
  }
  for (long k = 0; !fs.ended(); ++k) {
    const double t_k = fs.t();
    const State x_k = fs.x();
    const FrameCommand cmd = guidance(t_k, period_s, x_k);
    std::shared_ptr<const atmosphere::Profile> atm;
    if (setup.grid) {
      const Derived d = derive(t_k, x_k, setup.scenario.planet, nullptr);
      atm = setup.grid->at(d.latitude_deg, d.longitude_deg).profile;
    }
    steps.clear();
    events.clear();
    fs.advance(frame_time(k + 1, period_s), cmd, atm.get(), &steps, &events);
    sink(t_k, x_k, steps, events);
  }
  return fs.result();
}

}  // namespace marsim
