// The phases of an ascent (docs/model.md, Phases): burn, coast, circularisation,
// flown with any propagator.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "atmosphere/grid.h"
#include "atmosphere/profile.h"
#include "sim/flight/ending.h"
#include "sim/flight/table_coverage.h"
#include "sim/propagators/propagator.h"
#include "sim/scenario/atmosphere_setup.h"
#include "sim/scenario/scenario.h"

namespace marsim {

// A scenario made ready to fly: the model (owning its atmosphere), the
// initial state and the burn command.
struct FlightSetup {
  Scenario scenario;
  std::shared_ptr<atmosphere::Grid> grid;  // fitted columns (model = fit)
  std::shared_ptr<const atmosphere::Profile> atmosphere;  // at the launch site
  FlightModel model;
  State x0;
  ThrustCommand burn_command;
  double burn_end_s = 0.0;  // min(burn duration, propellant exhaustion)
  StopRequest coast_stop;
};


// With a cache, the atmosphere is fitted once for all the flights that share
// it (sweeps, the targeting solver); the same setup, to the bit.
FlightSetup prepare_flight(const Scenario& sc, AtmosphereCache* cache = nullptr);

// The coast's stop request once the burn ended at t_burnout.
StopRequest coast_stop_after(const FlightSetup& setup, double t_burnout);

template <class S>
struct PhaseEnd {
  S t;
  StateT<S> x;
  StopReason reason;
};

struct Circularisation {
  double dv_m_s = 0.0;
  double propellant_kg = 0.0;
  double plane_change_deg = 0.0;
  double mass_after_kg = 0.0;
};

struct StageResult {
  double dv_m_s = 0;     // v_e ln(m_start / m_end) of its burn
  double t_burn_s = 0;   // how long it burnt
  double t_separation_s = 0;
};

// The accepted steps of one phase of a flight: how many, and their lengths
// [s]. A step belongs to the phase it starts in.
struct PhaseSteps {
  long steps = 0;
  double sum_s = 0, min_s = HUGE_VAL, max_s = 0;
  void add(double h_s) {
    ++steps;
    sum_s += h_s;
    min_s = std::min(min_s, h_s);
    max_s = std::max(max_s, h_s);
  }
  double mean_s() const { return steps ? sum_s / steps : NAN; }
};

// The phases steps are counted by: the burn below the atmosphere table's top
// (in the atmosphere), the burn above it (or any burn without a table), the
// coast. Circularisation is an impulse: it takes no step.
enum class StepPhase { kBurnInAtmosphere = 0, kBurnAboveAtmosphere = 1, kCoast = 2 };
inline constexpr int kStepPhases = 3;
inline constexpr const char* kStepPhaseNames[kStepPhases] = {"burn_atm", "burn_vac", "coast"};

template <class S>
struct FlightResult {
  std::vector<StageResult> stages;  // multi-stage vehicles
  int stages_separated = 0;         // spent stages dropped (their dry mass gone)
  PhaseEnd<S> burnout;
  PhaseEnd<S> coast_end;  // the apoapsis (or altitude, time) of the coast; the end state
  Circularisation circularisation;  // only when circularised
  EndedBy ended_by = EndedBy::kTime;
  std::string end_detail;       // what ended it, in words (caps, non-finite, impact)
  bool ended_in_burn = false;   // burnout is then the end state, not a burn-out
  bool circularised = false;
  TableCoverage above_table;    // how much of the flight was above the atmosphere table's top
  IntegratorStats stats;
  std::array<PhaseSteps, kStepPhases> steps_by_phase{};  // stats.steps, phase by phase
};

// The impulsive burn to the circular orbit at x (with the plane change to
// the target inclination when asked), its propellant by Tsiolkovsky.
Circularisation circularise(const FlightSetup& setup, const State& x);

}  // namespace marsim
