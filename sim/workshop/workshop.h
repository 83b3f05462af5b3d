// The workshop's integration exercises as scenarios (scenarios/decay.ini,
// scenarios/shm.ini): radioactive decay of Pu-238 and simple harmonic
// motion, with Euler, RK4 or TSI, against their analytic solutions.
#pragma once

#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

#include "sim/scenario/ini.h"

namespace marsim {

struct WorkshopProblem {
  std::string name;
  std::string kind;        // decay or shm
  std::string method;      // euler, rk4, tsi
  double step_s = 1.0;     // euler, rk4 (for decay: years)
  double tolerance = 1e-15;  // tsi
  double t_end = 0.0;
  // decay: N' = -lambda N, lambda = ln 2 / half_life
  double half_life = 87.7, n0 = 1.0;
  // shm: x'' = -omega^2 x
  double omega = 1.0, x0 = 1.0, v0 = 0.0;
};

// True when the scenario file is a workshop problem ([scenario] problem).
bool is_workshop_scenario(Ini& ini);
WorkshopProblem parse_workshop(Ini& ini);
// Every key of a workshop scenario, by section: what parse_workshop asks
// for (it refuses to ask outside it) and docs/scenarios.md documents.
const KeyTable& workshop_scenario_keys();

struct WorkshopRow {
  double t;
  std::vector<double> numeric, analytic;
};

// Integrates and returns one row per step (and the start).
std::vector<WorkshopRow> run_workshop(const WorkshopProblem& p);

// The console summary, the CSV (one row per step) and the summary JSON
// (schema marsim.workshop.v1) of a run.
void print_workshop(const WorkshopProblem& p, const std::vector<WorkshopRow>& rows);
void write_workshop_csv(std::FILE* f, const WorkshopProblem& p, const std::vector<WorkshopRow>& rows);
void write_workshop_json(std::ostream& out, const WorkshopProblem& p, const std::vector<WorkshopRow>& rows);

}  // namespace marsim
