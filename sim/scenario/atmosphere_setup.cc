#include "sim/scenario/atmosphere_setup.h"

#include <cstdint>
#include <vector>

#include "atmosphere/dispersion.h"
#include "atmosphere/fit.h"
#include "atmosphere/standin.h"
#include "atmosphere/table.h"
#include "sim/constants/constants.h"
#include "sim/scenario/atmosphere_cache.h"

namespace marsim {

namespace {

// The site-independent part: the fitted grid (model = fit), or the
// stand-in spline as the profile everywhere.
FlightAtmosphere fit_atmosphere(const Scenario& sc) {
  FlightAtmosphere a;
  // Every table's columns, one grid.
  std::vector<atmosphere::Column> columns;
  for (const auto& t : sc.atmosphere.tables) {
    auto c = atmosphere::read_table(t);
    columns.insert(columns.end(), c.begin(), c.end());
  }
  const atmosphere::DensityDispersion dispersion{sc.atmosphere.density_dispersion,
                                                 sc.atmosphere.density_correlation_km,
                                                 static_cast<std::uint64_t>(sc.atmosphere.density_seed)};
  for (auto& c : columns) atmosphere::disperse_density(c, dispersion);
  const double r_star = kGasConstantMars_J_kgK;
  if (sc.atmosphere.model == "spline") {
    a.at_launch = std::make_shared<atmosphere::Profile>(atmosphere::spline_profile(
        columns.front(), sc.atmosphere.stride, sc.planet.mu_m3_s2, sc.planet.radius_m, r_star,
        kGammaMarsAir));
  } else {
    atmosphere::GridOptions go;
    go.fit.temperature.max_deviation = sc.atmosphere.temperature_tol_K;
    go.fit.temperature.max_std_dev = sc.atmosphere.temperature_tol_K / 10;
    go.fit.ln_density.max_deviation = sc.atmosphere.density_tol;
    go.fit.ln_density.max_std_dev = sc.atmosphere.density_tol / 10;
    go.mu_m3_s2 = sc.planet.mu_m3_s2;
    go.radius_m = sc.planet.radius_m;
    go.gas_constant_J_kgK = r_star;
    go.gamma = kGammaMarsAir;
    a.grid = std::make_shared<atmosphere::Grid>(columns, go, sc.atmosphere.table);
  }
  return a;
}

}  // namespace

FlightAtmosphere prepare_atmosphere(const Scenario& sc, AtmosphereCache* cache) {
  if (!sc.vehicle.drag || !sc.atmosphere.enabled) return {};
  FlightAtmosphere a;
  const std::string key = cache ? AtmosphereCache::key_of(sc) : std::string();
  if (const FlightAtmosphere* hit = cache ? cache->find(key) : nullptr) {
    a = *hit;
  } else {
    a = fit_atmosphere(sc);
    if (cache) cache->put(key, a);
  }
  if (a.grid) a.at_launch = a.grid->at(sc.launch.latitude_deg, sc.launch.longitude_deg).profile;
  return a;
}

}  // namespace marsim
