#include "sim/scenario/atmosphere_setup.h"

#include <cstdint>
#include <vector>

#include "atmosphere/dispersion.h"
#include "atmosphere/dispersion_fit.h"
#include "atmosphere/fit.h"
#include "atmosphere/standin.h"
#include "atmosphere/table.h"
#include "sim/constants/constants.h"
#include "sim/scenario/atmosphere_cache.h"

namespace marsim {

namespace {

std::shared_ptr<const atmosphere::Profile> spline_of(const Scenario& sc, const atmosphere::Column& c) {
  return std::make_shared<atmosphere::Profile>(atmosphere::spline_profile(
      c, sc.atmosphere.stride, sc.planet.mu_m3_s2, sc.planet.radius_m, kGasConstantMars_J_kgK, kGammaMarsAir));
}

// The site-independent part under the scenario's density dispersion.
FlightAtmosphere disperse(const NominalAtmosphere& n, const Scenario& sc) {
  const atmosphere::DensityDispersion d{sc.atmosphere.density_dispersion, sc.atmosphere.density_correlation_km,
                                        static_cast<std::uint64_t>(sc.atmosphere.density_seed)};
  if (d.scale == 0.0) return n.undispersed;
  FlightAtmosphere a;
  if (n.grid) {
    a.grid = n.grid->dispersed(d);
  } else {
    atmosphere::Column c = n.columns.front();
    atmosphere::disperse_density(c, d);
    a.at_launch = spline_of(sc, c);
  }
  return a;
}

}  // namespace

NominalAtmosphere prepare_nominal_atmosphere(const Scenario& sc) {
  NominalAtmosphere n;
  // Every table's columns, one grid.
  for (const auto& t : sc.atmosphere.tables) {
    auto c = atmosphere::read_table(t);
    n.columns.insert(n.columns.end(), c.begin(), c.end());
  }
  if (sc.atmosphere.model == "spline") {
    n.undispersed.at_launch = spline_of(sc, n.columns.front());
    n.columns.resize(1);
    return n;
  }
  atmosphere::GridOptions go;
  go.fit.temperature.max_deviation = sc.atmosphere.temperature_tol_K;
  go.fit.temperature.max_std_dev = sc.atmosphere.temperature_tol_K / 10;
  go.fit.ln_density.max_deviation = sc.atmosphere.density_tol;
  go.fit.ln_density.max_std_dev = sc.atmosphere.density_tol / 10;
  go.mu_m3_s2 = sc.planet.mu_m3_s2;
  go.radius_m = sc.planet.radius_m;
  go.gas_constant_J_kgK = kGasConstantMars_J_kgK;
  go.gamma = kGammaMarsAir;
  // The dispersion maps (and the fit with headroom) only for a dispersed
  // scenario: an undispersed flight pays for one fit.
  n.grid = std::make_shared<const atmosphere::DispersibleGrid>(n.columns, go, sc.atmosphere.table,
                                                               sc.atmosphere.density_dispersion != 0.0);
  n.columns.clear();  // the grid keeps its own
  n.undispersed.grid = n.grid->nominal();
  return n;
}

FlightAtmosphere prepare_atmosphere(const Scenario& sc, AtmosphereCache* cache) {
  if (!sc.vehicle.drag || !sc.atmosphere.enabled) return {};
  FlightAtmosphere a;
  const std::string key = cache ? AtmosphereCache::key_of(sc) : std::string();
  if (const NominalAtmosphere* hit = cache ? cache->find(key) : nullptr) {
    a = disperse(*hit, sc);
  } else {
    NominalAtmosphere n = prepare_nominal_atmosphere(sc);
    a = disperse(n, sc);
    if (cache) cache->put(key, std::move(n));
  }
  if (a.grid) a.at_launch = a.grid->at(sc.launch.latitude_deg, sc.launch.longitude_deg).profile;
  return a;
}

}  // namespace marsim
