#include "sim/flight/run.h"

#include <cmath>

namespace marsim {

RunResult run_flight(const FlightSetup& setup, StepObserver<double>* observer, const FrameSink* sink) {
  FlightSequencer<double> fs(setup);
  fs.set_observer(observer);
  std::vector<TaylorStepRecord> steps;
  std::vector<FlightEvent> events;
  fs.advance(HUGE_VAL, unframed_command(setup), nullptr, sink ? &steps : nullptr, sink ? &events : nullptr);
  if (sink) (*sink)(0.0, setup.x0, steps, events);
  return fs.result();
}

FlightResult<quad> run_reference(const FlightSetup& setup, double tolerance, const FrameSink* sink) {
  FlightSequencer<quad> fs(setup, reference_spec(tolerance));
  std::vector<TaylorStepRecord> steps;
  std::vector<FlightEvent> events;
  fs.advance(HUGE_VAL, unframed_command(setup), nullptr, sink ? &steps : nullptr, sink ? &events : nullptr);
  if (sink) (*sink)(0.0, setup.x0, steps, events);
  return fs.flight_result();
}

}  // namespace marsim
