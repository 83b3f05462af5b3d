// A scenario's atmosphere made ready: the fitted grid (model = fit) or the
// stand-in spline, and the profile at the launch site. What the flight's
// setup (sim/flight/setup.h), the atmosphere server and the logger's
// trajectory need; it links no propagator.
#pragma once

#include <memory>

#include "atmosphere/grid.h"
#include "atmosphere/profile.h"
#include "sim/scenario/scenario.h"

namespace marsim {

// Both null without drag.
struct FlightAtmosphere {
  std::shared_ptr<atmosphere::Grid> grid;
  std::shared_ptr<const atmosphere::Profile> at_launch;
};

class AtmosphereCache;  // sim/scenario/atmosphere_cache.h

// With a cache, the atmosphere is fitted once for all the flights that share
// it (sweeps, the targeting solver); the same atmosphere, to the bit.
FlightAtmosphere prepare_atmosphere(const Scenario& sc, AtmosphereCache* cache = nullptr);

}  // namespace marsim
