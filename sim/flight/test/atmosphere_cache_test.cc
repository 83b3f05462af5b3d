// The atmosphere cache (sim/scenario/atmosphere_cache.h): flights that share
// an atmosphere fit it once and fly exactly as with a fresh fit; anything
// the atmosphere depends on (its settings, the table's bytes, the planet)
// makes a new fit.
#include "sim/scenario/atmosphere_cache.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "sim/flight/run.h"

namespace marsim {
namespace {

const std::string kScenarios = std::string(MARSIM_SOURCE_DIR) + "/scenarios/";
const std::string kWoolley = kScenarios + "mars_woolley.ini";

FlightSetup setup(const std::vector<std::string>& sets, AtmosphereCache* cache,
                  const std::string& path = kWoolley) {
  return prepare_flight(load_scenario(path, sets), cache);
}

void expect_same_flight(const FlightSetup& a, const FlightSetup& b) {
  const RunResult ra = run_flight(a), rb = run_flight(b);
  EXPECT_EQ(ra.flight.stats.steps, rb.flight.stats.steps);
  for (int i = 0; i < 7; ++i) EXPECT_EQ(ra.flight.coast_end.x[i], rb.flight.coast_end.x[i]) << "component " << i;
  EXPECT_EQ(ra.flight.coast_end.t, rb.flight.coast_end.t);
}

void expect_same_profile(const atmosphere::Profile& a, const atmosphere::Profile& b) {
  ASSERT_EQ(a.sections.size(), b.sections.size());
  for (size_t i = 0; i < a.sections.size(); ++i) {
    const auto& sa = a.sections[i];
    const auto& sb = b.sections[i];
    EXPECT_EQ(sa.h_lo_m, sb.h_lo_m);
    EXPECT_EQ(sa.h_hi_m, sb.h_hi_m);
    EXPECT_EQ(sa.temperature_K.c, sb.temperature_K.c);
    EXPECT_EQ(sa.ln_density.c, sb.ln_density.c);
  }
}

// Cases of a sweep (other launch, vehicle, integrator) share the fit, and
// each flies to the bit as it does with its own fresh fit.
TEST(AtmosphereCache, CasesSharingTheAtmosphereFitOnceAndFlyToTheBit) {
  AtmosphereCache cache;
  const FlightSetup first = setup({"launch.flight_path_deg=88"}, &cache);
  EXPECT_EQ(cache.misses(), 1);
  EXPECT_EQ(cache.hits(), 0);
  const std::vector<std::string> other{"launch.flight_path_deg=87", "vehicle.thrust_N=3600",
                                       "integrator.tolerance=1e-10", "launch.longitude_deg=80"};
  const FlightSetup cached = setup(other, &cache);
  EXPECT_EQ(cache.hits(), 1);
  EXPECT_EQ(cached.grid, first.grid);  // the same fitted object
  const FlightSetup fresh = setup(other, nullptr);
  EXPECT_NE(fresh.grid, first.grid);
  expect_same_profile(*cached.atmosphere, *fresh.atmosphere);
  expect_same_flight(cached, fresh);
  expect_same_flight(first, setup({"launch.flight_path_deg=88"}, nullptr));
}

// Each setting the fit reads, and the planet's radius, make a new fit.
TEST(AtmosphereCache, EverySettingTheFitReadsMakesANewFit) {
  for (const std::string c : {"atmosphere.density_tol=0.03", "atmosphere.temperature_tol_K=2.5",
                              "atmosphere.density_dispersion=1", "planet.radius_m=3397000"}) {
    AtmosphereCache cache;
    const FlightSetup base = setup({}, &cache);
    const FlightSetup changed = setup({c}, &cache);
    EXPECT_EQ(cache.misses(), 2) << c;
    EXPECT_EQ(cache.hits(), 0) << c;
    EXPECT_NE(changed.grid, base.grid) << c;
  }
}

// A Monte Carlo over density seeds shares one fit: the seed is not in the
// key, each case's dispersed grid is made from the cached fit, to the bit as
// without the cache (a solo run), and another seed gives another grid.
TEST(AtmosphereCache, DensitySeedsShareOneFitAndDisperseAsWithoutTheCache) {
  AtmosphereCache seeds;
  const std::vector<std::string> one{"atmosphere.density_dispersion=1", "atmosphere.density_seed=1"};
  const std::vector<std::string> two{"atmosphere.density_dispersion=1", "atmosphere.density_seed=2"};
  const FlightSetup a = setup(one, &seeds);
  const FlightSetup b = setup(two, &seeds);
  const FlightSetup c = setup(one, &seeds);
  EXPECT_EQ(seeds.misses(), 1);
  EXPECT_EQ(seeds.hits(), 2);
  expect_same_profile(*a.atmosphere, *c.atmosphere);
  const FlightSetup fresh = setup(one, nullptr);
  expect_same_profile(*a.atmosphere, *fresh.atmosphere);
  expect_same_flight(a, fresh);
  bool differs = false;
  for (size_t i = 0; i < a.atmosphere->sections.size() && i < b.atmosphere->sections.size(); ++i)
    differs = differs || a.atmosphere->sections[i].ln_density.c != b.atmosphere->sections[i].ln_density.c;
  EXPECT_TRUE(differs);
}

// The key holds the table's bytes, not its name: a table changed on disk
// between two flights is fitted again.
TEST(AtmosphereCache, ATableChangedOnDiskIsFittedAgain) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("marsim_atm_cache_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path table = dir / "table.txt";
  fs::copy_file(std::string(MARSIM_SOURCE_DIR) + "/data/mars-gram/MarsGRAMNominal.txt", table,
                fs::copy_options::overwrite_existing);
  const std::vector<std::string> sets{"atmosphere.table=" + table.string()};
  AtmosphereCache cache;
  const FlightSetup before = setup(sets, &cache);
  // Other bytes (an empty line at the end), the same numbers.
  std::stringstream text;
  text << std::ifstream(table).rdbuf();
  const std::string original = text.str();
  std::ofstream(table, std::ios::app) << "\n";
  const FlightSetup after = setup(sets, &cache);
  EXPECT_EQ(cache.misses(), 2);
  EXPECT_NE(after.grid, before.grid);
  expect_same_profile(*after.atmosphere, *before.atmosphere);
  std::ofstream(table, std::ios::trunc) << original;
  const FlightSetup again = setup(sets, &cache);
  EXPECT_EQ(cache.hits(), 1);
  EXPECT_EQ(again.grid, before.grid);
  fs::remove_all(dir);
}

// A table the key cannot hold (an empty file) is not cached: the flight
// gets the error a fresh fit gives, every time.
TEST(AtmosphereCache, AnEmptyTableIsNotCachedAndGivesTheUncachedError) {
  namespace fs = std::filesystem;
  const fs::path table = fs::temp_directory_path() / ("marsim_empty_table_" + std::to_string(::getpid()) + ".txt");
  std::ofstream(table, std::ios::trunc).close();
  const std::vector<std::string> sets{"atmosphere.table=" + table.string()};
  EXPECT_EQ(AtmosphereCache::key_of(load_scenario(kWoolley, sets)), "");
  auto error_of = [&](AtmosphereCache* cache) {
    try {
      setup(sets, cache);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string fresh = error_of(nullptr);
  EXPECT_NE(fresh, "no error");
  AtmosphereCache cache;
  EXPECT_EQ(error_of(&cache), fresh);
  EXPECT_EQ(error_of(&cache), fresh);
  EXPECT_EQ(cache.size(), 0u);
  fs::remove(table);
}

// Bounded: a sweep over fit settings must not grow.
TEST(AtmosphereCache, KeepsAtMostItsBound) {
  AtmosphereCache cache;
  for (int i = 1; i <= AtmosphereCache::kMaxEntries + 2; ++i)
    setup({"atmosphere.density_tol=0.0" + std::to_string(i + 1)}, &cache);
  EXPECT_EQ(cache.misses(), AtmosphereCache::kMaxEntries + 2);
  EXPECT_LE(cache.size(), static_cast<size_t>(AtmosphereCache::kMaxEntries));
}

}  // namespace
}  // namespace marsim
