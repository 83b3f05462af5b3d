// Flies a scenario through marsim's library API and prints where the coast
// ended: "apoapsis_km <altitude over the reference radius [km]>".
#include <cstdio>

#include "sim/flight/run.h"
#include "sim/flight/setup.h"
#include "sim/model/reference_frames.h"
#include "sim/scenario/scenario.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fly_apoapsis SCENARIO.ini\n");
    return 2;
  }
  try {
    const marsim::FlightSetup setup = marsim::prepare_flight(marsim::load_scenario(argv[1]));
    const marsim::RunResult run = marsim::run_flight(setup);
    const auto& end = run.flight.coast_end;
    const marsim::Derived d = marsim::derive(end.t, end.x, setup.scenario.planet, setup.model.atmosphere);
    std::printf("apoapsis_km %.17g\n", d.altitude_km);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fly_apoapsis: %s\n", e.what());
    return 2;
  }
  return 0;
}
