// A scenario's atmosphere made ready: the fitted grid (model = fit) or the
// stand-in spline, and the profile at the launch site. What the flight's
// setup (sim/flight/setup.h), the atmosphere server and the logger's
// trajectory need; it links no propagator.
#pragma once

#include <memory>
#include <vector>

#include "atmosphere/dispersion_fit.h"
#include "atmosphere/grid.h"
#include "atmosphere/profile.h"
#include "atmosphere/table.h"
#include "sim/scenario/scenario.h"

namespace marsim {

// Both null without drag.
struct FlightAtmosphere {
  std::shared_ptr<atmosphere::Grid> grid;
  std::shared_ptr<const atmosphere::Profile> at_launch;
};

// A scenario's atmosphere before its density dispersion, what the cache
// keeps: the grid's columns fitted, with the maps that disperse their fits
// (model = fit; atmosphere/dispersion_fit.h), or the table's columns
// (model = spline, splined again when dispersed); and the undispersed
// atmosphere.
struct NominalAtmosphere {
  std::shared_ptr<const atmosphere::DispersibleGrid> grid;
  std::vector<atmosphere::Column> columns;
  FlightAtmosphere undispersed;  // at_launch only for the spline
};

class AtmosphereCache;  // sim/scenario/atmosphere_cache.h

// The table read and fitted (errors as read_table's and the fit's).
NominalAtmosphere prepare_nominal_atmosphere(const Scenario& sc);

// With a cache, the atmosphere is fitted once for all the flights that share
// it (sweeps, the targeting solver); the same atmosphere, to the bit. A
// density dispersion is applied to the nominal fit per flight, the same way
// with or without a cache (docs/model.md, Density dispersions).
FlightAtmosphere prepare_atmosphere(const Scenario& sc, AtmosphereCache* cache = nullptr);

}  // namespace marsim
