// Fitted atmospheres kept across flights. A sweep's cases differ mostly in
// launch, vehicle and integrator, not in the atmosphere; reading the table
// and fitting its sections (a least-squares QR per section and candidate
// degree) costs several milliseconds a case, about ten times the flight.
// The cache keeps the site-independent part before the density dispersion
// (NominalAtmosphere: the fitted grid with its dispersion maps, or the
// stand-in's columns) under a key of everything it is made from: the
// tables' paths and bytes, the fit settings, the planet's mu and radius.
// Whether it is dispersed is in the key (a dispersed scenario's entry holds
// the dispersion maps); the dispersion itself (scale, seed, correlation
// length) is not: a Monte Carlo over density seeds shares one fit, and each
// case's dispersed grid is made from it the same way with or without the
// cache. A hit gives the very objects a fresh fit would equal, so flights
// are the same to the
// bit. Not in the key: the Mars-GRAM namelist beside a table, which
// read_table reads to check the table is whole (the check runs at the first
// fit); and a table rewritten while the process runs, between the key's
// read and the fit's, is kept under the bytes the key read.
//
// Not thread-safe (nor is Grid::at): one cache a thread.
#pragma once

#include <map>
#include <string>

#include "sim/scenario/atmosphere_setup.h"

namespace marsim {

class AtmosphereCache {
 public:
  // At most this many atmospheres are kept; a new one beyond clears them
  // (a sweep over tables or fit settings must not grow).
  static constexpr int kMaxEntries = 4;

  // The key of a scenario's atmosphere; empty when it cannot be made (an
  // unreadable table: the uncached path then reports the error).
  static std::string key_of(const Scenario& sc);

  const NominalAtmosphere* find(const std::string& key);
  void put(const std::string& key, NominalAtmosphere a);

  long hits() const { return hits_; }
  long misses() const { return misses_; }
  size_t size() const { return entries_.size(); }

 private:
  std::map<std::string, NominalAtmosphere> entries_;
  long hits_ = 0, misses_ = 0;
};

}  // namespace marsim
