// One case of a sweep flown in this process: its scenario read with the
// case's overrides, flown (angles fixed) or re-solved for the target
// apoapsis, optionally against the float128 reference, and made one CSV
// row. Never throws for a failing flight: the row says how it ended.
#pragma once

#include <cmath>
#include <future>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "sim/scenario/atmosphere_cache.h"
#include "sim/flight/setup.h"
#include "sim/model/flight_model.h"
#include "study/cases.h"

namespace marsim::study {

// The columns of a sweep's CSV, units in the names.
std::vector<std::string> csv_columns(const SweepSpec& sp);
// The columns that hold times: they differ run to run, all others never.
bool is_timing_column(const std::string& name);

struct CaseRow {
  long index = 0;
  bool ok = true;        // ended as the scenario planned
  std::string ended_by;
  std::string csv;       // the row, no newline
  double wall_s = 0;     // the flight's integration time
  double total_propellant_kg = NAN;  // ascent and circularisation; NaN without a flight
};

// The float128 reference end state of each flight, computed once by
// whichever case asks first. The key is the case's overrides without the
// [integrator] ones (the reference has its own integrator), so every
// method, tolerance and TSI order of a point shares one reference.
class ReferenceCache {
 public:
  struct End {
    bool ok = false;
    State x{};
    std::string error;
  };
  template <class F>
  End get(const std::string& key, F compute);

 private:
  std::mutex mutex_;
  std::map<std::string, std::shared_future<End>> ends_;
};

// atm: the worker's atmosphere cache (sim/scenario/atmosphere_cache.h; one a
// thread), or null to fit each case's atmosphere afresh.
// flown: when given, the setup the row's flight flew (solve mode: at the
// solved value), for timing that flight again (--timing interleaved);
// empty when the case has no flight.
CaseRow run_case(const SweepSpec& sp, const Case& c, ReferenceCache* refs, AtmosphereCache* atm = nullptr,
                 std::optional<FlightSetup>* flown = nullptr);

// Flies the sweep's nominal case (study/nominal.h) once and keeps its
// total_propellant_kg for every row's d_propellant_kg; nothing without a
// nominal. Throws ConfigError when the nominal does not end as planned.
void fly_nominal(SweepSpec* sp);

// CSV field quoting (RFC 4180): quoted when it holds a comma, quote or newline.
std::string csv_field(const std::string& s);
// A row's fields, as csv_field wrote them; false for a row it cannot have
// written (a quote left open or inside a field, a line break).
bool csv_split(const std::string& row, std::vector<std::string>* fields);

template <class F>
ReferenceCache::End ReferenceCache::get(const std::string& key, F compute) {
  std::promise<End> mine;
  std::shared_future<End> fut;
  bool compute_here = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = ends_.find(key);
    if (it == ends_.end()) {
      fut = mine.get_future().share();
      ends_.emplace(key, fut);
      compute_here = true;
    } else {
      fut = it->second;
    }
  }
  if (compute_here) mine.set_value(compute());
  return fut.get();
}

}  // namespace marsim::study
