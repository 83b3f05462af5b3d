// marsim's library API in one program (docs/api.md): read a scenario, make
// the flight ready, fly it as marsim-solo does (its guidance in the loop)
// and write the run summary (summary.json, docs/summary.md).
//
//   fly_scenario SCENARIO.ini [SUMMARY.json]    (no SUMMARY.json: on stdout)
//
// The summary has "wall_s": null, so it is marsim-solo's
// `SCENARIO --no-wall-time --summary-json PATH` byte for byte.
// Exit codes as marsim-solo's (docs/exit-codes.md): 0 a flight as planned,
// 2 a bad scenario or atmosphere table (the message names the file, line
// and key), 3 a flight that ended otherwise than planned, 1 anything else.
#include <cstdio>
#include <exception>
#include <fstream>
#include <iostream>

#include "atmosphere/table.h"        // atmosphere::TableError
#include "guidance/fly.h"            // guidance::fly_scenario
#include "sim/flight/ending.h"       // planned, to_string(EndedBy)
#include "sim/flight/summary.h"      // write_summary_json
#include "sim/scenario/scenario.h"   // load_scenario, ConfigError

namespace {

// Writes the summary to path, or to stdout when path is null; false when it
// could not be written.
bool write_summary(const char* path, const marsim::FlightSetup& setup, const marsim::RunResult& run) {
  marsim::SummaryOptions options;
  options.wall_time = false;  // "wall_s": null: the same bytes every run
  if (path == nullptr) {
    marsim::write_summary_json(std::cout, setup, run, options);
    return static_cast<bool>(std::cout.flush());
  }
  std::ofstream out(path);
  marsim::write_summary_json(out, setup, run, options);
  out.close();
  return static_cast<bool>(out);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: fly_scenario SCENARIO.ini [SUMMARY.json]\n");
    return 2;
  }
  try {
    // 1. The scenario file, every key checked (ConfigError names file:line and key).
    const marsim::Scenario scenario = marsim::load_scenario(argv[1]);
    // 2. Ready to fly: the atmosphere fitted, the launch state, the burn command.
    const marsim::FlightSetup setup = marsim::prepare_flight(scenario);
    // 3. The flight: burn, coast, circularisation, with the scenario's guidance.
    const marsim::RunResult run = marsim::guidance::fly_scenario(setup);
    // 4. The summary.
    if (!write_summary(argc == 3 ? argv[2] : nullptr, setup, run)) {
      std::fprintf(stderr, "fly_scenario: cannot write %s\n", argc == 3 ? argv[2] : "the summary");
      return 1;
    }
    if (!marsim::planned(setup.scenario.coast, run.flight.ended_by)) {
      std::fprintf(stderr, "fly_scenario: the flight ended by %s, not as planned: %s\n",
                   marsim::to_string(run.flight.ended_by), run.flight.end_detail.c_str());
      return 3;
    }
    return 0;
  } catch (const marsim::ConfigError& e) {
    std::fprintf(stderr, "fly_scenario: %s\n", e.what());
    return 2;
  } catch (const marsim::atmosphere::TableError& e) {
    std::fprintf(stderr, "fly_scenario: atmosphere table: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fly_scenario: %s\n", e.what());
    return 1;
  }
}
