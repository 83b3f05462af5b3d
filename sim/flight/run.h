// Running a prepared flight with a named method: the integrators' factory,
// the float128 reference, and the summary of a run.
#pragma once

#include <boost/multiprecision/float128.hpp>
#include <memory>
#include <string>

#include "sim/flight/setup.h"

namespace marsim {

using quad = boost::multiprecision::float128;

struct RunResult {
  std::string method;
  double tolerance = 0.0;
  FlightResult<double> flight;
  double wall_s = 0.0;
};

// Method "tsi" or any Runge-Kutta name; tolerance and TSI options from the
// scenario's [integrator].
RunResult run_flight(const FlightSetup& setup, StepObserver<double>* observer = nullptr);

// TSI in quad precision (float128) at `tolerance`: the accuracy reference.
FlightResult<quad> run_reference(const FlightSetup& setup, double tolerance = 1e-28);

}  // namespace marsim
