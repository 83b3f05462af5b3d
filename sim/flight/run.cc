#include "sim/flight/run.h"

#include <cmath>

namespace marsim {

RunResult run_flight(const FlightSetup& setup, StepObserver<double>* observer) {
  FlightSequencer<double> fs(setup);
  fs.set_observer(observer);
  fs.advance(HUGE_VAL, unframed_command(setup), nullptr, nullptr, nullptr);
  return fs.result();
}

FlightResult<quad> run_reference(const FlightSetup& setup, double tolerance) {
  FlightSequencer<quad> fs(setup, reference_spec(tolerance));
  fs.advance(HUGE_VAL, unframed_command(setup), nullptr, nullptr, nullptr);
  return fs.flight_result();
}

}  // namespace marsim
