// marsim-solo: one scenario, one process. Prints a readable summary; writes
// the summary JSON and the trajectory CSV on request; compares two methods;
// solves for the thrust elevation that reaches a target apoapsis.
#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "marsim/version.h"
#include "exit_codes.h"
#include "output_file.h"
#include "atmosphere/table.h"
#include "guidance/fly.h"
#include "guidance/guidance.h"
#include "sim/flight/sequencer.h"
#include "sim/model/reference_frames.h"
#include "sim/propagators/rk_propagator.h"
#include "sim/flight/run.h"
#include "sim/flight/solve.h"
#include "sim/flight/console.h"
#include "sim/flight/summary.h"
#include "sim/flight/trajectory_csv.h"
#include "sim/workshop/workshop.h"
#include "exit_codes.h"

namespace po = boost::program_options;
using namespace marsim;

namespace {

constexpr int kExitConfig = exit_code::kBadInput;
constexpr int kExitFailure = exit_code::kFailure;
constexpr int kExitIo = exit_code::kIo;

// The summary JSON, written whole under a temporary name, then renamed.
template <class Write>
void write_json_file(const std::string& path, Write&& write) {
  std::ostringstream js;
  write(js);
  output::OutputFile f(path);
  f.write(js.str());
  f.commit();
}

}  // namespace

int main(int argc, char** argv) {
  if (answer_version(argc, argv, "marsim-solo")) return 0;
  std::string scenario_path, integrator, summary_json, trajectory_csv, compare, solve, target;
  double tol = 0, frames_s = 0, sample_s = 1.0;
  std::vector<std::string> sets;
  po::options_description opts("marsim-solo SCENARIO [options]");
  opts.add_options()
      ("help,h", "this help")
      ("version", "print the version")
      ("scenario", po::value(&scenario_path), "scenario file (INI)")
      ("integrator", po::value(&integrator), "tsi|rkf45|rkf56|rkf78|dopri87|rk4|euler")
      ("tol", po::value(&tol), "tolerance (overrides [integrator] tolerance)")
      ("set", po::value(&sets)->composing(), "override a key: section.key=value (repeatable)")
      ("summary-json", po::value(&summary_json), "write the summary JSON here")
      ("trajectory-csv", po::value(&trajectory_csv), "write the trajectory CSV here (docs/trajectory.md)")
      ("sample-s", po::value(&sample_s), "trajectory.csv: a row every S seconds of the dense output, plus every event; 0: every step (default 1)")
      ("compare", po::value(&compare), "also run METHOD and compare the end states")
      ("reference", "also run the float128 TSI reference and print the relative errors")
      ("solve", po::value(&solve), "solve for a variable: eps_deg, or any section.key of the scenario")
      ("target", po::value(&target), "target of --solve: apoapsis_km=<km>")
      ("no-wall-time", "write \"wall_s\": null so repeated runs compare byte for byte")
      ("check", "only read and check the scenario (and its table); exit 0 or 2")
      ("frames", po::value(&frames_s), "fly in lockstep frames of this period [s], as the distributed run does");
  po::positional_options_description pos;
  pos.add("scenario", 1);
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(argc, argv).options(opts).positional(pos).run(), vm);
    po::notify(vm);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "marsim-solo: %s\n", e.what());
    return kExitConfig;
  }
  if (vm.count("help") || scenario_path.empty()) {
    std::cout << opts << "\n";
    return vm.count("help") ? 0 : kExitConfig;
  }
  if (!integrator.empty()) sets.push_back("integrator.method=" + integrator);
  if (vm.count("tol")) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", tol);
    sets.push_back(std::string("integrator.tolerance=") + buf);
  }

  // The workshop's exercises (decay, shm) are scenarios of their own kind.
  try {
    Ini ini = Ini::parse_file(scenario_path);
    for (const auto& o : sets) ini.set(o);
    if (is_workshop_scenario(ini)) {
      const WorkshopProblem p = parse_workshop(ini);
      if (vm.count("check")) return 0;  // read and checked; not run
      // An earlier run's results go first: a failed run leaves none behind.
      if (!trajectory_csv.empty()) output::remove_result(trajectory_csv);
      if (!summary_json.empty()) output::remove_result(summary_json);
      const auto rows = run_workshop(p);
      print_workshop(p, rows);
      if (!trajectory_csv.empty()) {
        output::OutputFile f(trajectory_csv);
        write_workshop_csv(f.get(), p, rows);
        f.commit();
      }
      if (!summary_json.empty())
        write_json_file(summary_json, [&](std::ostream& out) { write_workshop_json(out, p, rows); });
      return 0;
    }
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "marsim-solo: %s\n", e.what());
    return kExitConfig;
  } catch (const output::OutputError& e) {
    std::fprintf(stderr, "marsim-solo: %s\n", e.what());
    return kExitIo;
  }

  FlightSetup setup;
  try {
    setup = prepare_flight(load_scenario(scenario_path, sets));
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "marsim-solo: %s\n", e.what());
    return kExitConfig;
  } catch (const atmosphere::TableError& e) {
    std::fprintf(stderr, "marsim-solo: atmosphere table: %s\n", e.what());
    return kExitConfig;
  }

  if (vm.count("check")) {
    try {
      guidance::Guidance gd(setup.scenario);  // the guidance's own checks
    } catch (const ConfigError& e) {
      std::fprintf(stderr, "marsim-solo: %s\n", e.what());
      return kExitConfig;
    }
    return 0;
  }
  bool off_plan = false;
  try {
    RunResult run;
    // What --solve is doing: each trial as it ends, on stderr.
    const SolveTrace trace = [&](int n, double x, double apo_km) {
      std::fprintf(stderr, "solve: trial %d: %s = %.12g -> apoapsis %.6f km\n", n, solve.c_str(), x, apo_km);
    };
    if (!solve.empty() && solve != "eps_deg") {
      // Any number of the scenario ("section.key"), e.g. a guidance target:
      // each trial flies the scenario with that key set.
      if (target.rfind("apoapsis_km=", 0) != 0 || solve.find('.') == std::string::npos) {
        std::fprintf(stderr, "marsim-solo: --solve section.key --target apoapsis_km=<km>\n");
        return kExitConfig;
      }
      const double km = std::stod(target.substr(target.find('=') + 1));
      const SolveResult sol = guidance::solve_key_for_apoapsis(scenario_path, sets, solve, km, guidance::SolveOptions{trace});
      std::printf("solved: %s = %.12g reaches apoapsis %.6f km MOLA (target %g km) with %d simulations\n",
                  solve.c_str(), sol.value, sol.apoapsis_km, km, sol.simulations);
      char buf[48];
      std::snprintf(buf, sizeof buf, "%.17g", sol.value);
      sets.push_back(solve + "=" + buf);
      setup = prepare_flight(load_scenario(scenario_path, sets));
    } else if (!solve.empty()) {
      if (target.rfind("apoapsis_km=", 0) != 0) {
        std::fprintf(stderr, "marsim-solo: --solve eps_deg --target apoapsis_km=<km>\n");
        return kExitConfig;
      }
      const double km = std::stod(target.substr(target.find('=') + 1));
      SolveResult sol = solve_eps_for_apoapsis(setup, km, trace);
      setup.scenario.burn.eps_deg = sol.value;
      setup.burn_command.eps_rad = sol.value * kDegToRad;
      std::printf("solved: eps_T = %.12f deg reaches apoapsis %.6f km MOLA (target %g km)\n",
                  sol.value, sol.apoapsis_km, km);
      print_validation(setup, sol);
    }
    // An earlier run's results go first: a failed run leaves none behind.
    if (!summary_json.empty()) output::remove_result(summary_json);
    std::unique_ptr<output::OutputFile> csv;
    std::unique_ptr<TrajectoryCsv> traj;
    std::unique_ptr<TrajectoryStepRows> step_rows;
    if (!trajectory_csv.empty()) {
      if (!(sample_s >= 0) || !std::isfinite(sample_s)) {
        std::fprintf(stderr, "marsim-solo: --sample-s %g: must be a finite number >= 0 [s]\n", sample_s);
        return kExitConfig;
      }
      csv = std::make_unique<output::OutputFile>(trajectory_csv);
      traj = std::make_unique<TrajectoryCsv>(csv->get(), setup.scenario.planet, setup.model.atmosphere, sample_s);
      traj->start(setup.x0);
      // Runge-Kutta has no dense output: its rows are its step ends.
      if (setup.scenario.integrator.method != "tsi") step_rows = std::make_unique<TrajectoryStepRows>(*traj);
      const FrameSink sink = [&](double t, const State& x, const std::vector<TaylorStepRecord>& steps,
                                 const std::vector<FlightEvent>& events) { traj->frame(t, x, steps, events); };
      run = guidance::fly_scenario(setup, frames_s, step_rows.get(), &sink);
    } else {
      run = guidance::fly_scenario(setup, frames_s);
    }
    if (csv) csv->commit();
    print_summary(setup, run);
    if (!summary_json.empty()) {
      SummaryOptions so;
      so.wall_time = !vm.count("no-wall-time");
      write_json_file(summary_json, [&](std::ostream& out) { write_summary_json(out, setup, run, so); });
    }
    if (!compare.empty()) {
      FlightSetup other = setup;
      other.scenario.integrator.method = compare;
      if (compare != "tsi" && !is_rk_method(compare)) {
        std::fprintf(stderr, "marsim-solo: --compare: unknown method '%s'\n", compare.c_str());
        return kExitConfig;
      }
      RunResult b = run_flight(other);
      print_summary(other, b);
      print_compare(run, b);
    }
    if (vm.count("reference")) {
      print_reference_errors(run, run_reference(setup));
    }
    if (!planned(setup.scenario.coast, run.flight.ended_by)) {
      off_plan = true;
      std::fprintf(stderr, "marsim-solo: %s: the flight ended by %s, not as the scenario plans%s%s\n",
                   scenario_path.c_str(), to_string(run.flight.ended_by), run.flight.end_detail.empty() ? "" : ": ",
                   run.flight.end_detail.c_str());
    }
  } catch (const SolveFailure& e) {
    std::fprintf(stderr, "marsim-solo: --solve %s: %s\n", solve.c_str(), e.what());
    return exit_code::kOffPlan;
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "marsim-solo: %s\n", e.what());
    return kExitConfig;
  } catch (const output::OutputError& e) {
    std::fprintf(stderr, "marsim-solo: %s\n", e.what());
    return kExitIo;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "marsim-solo: %s\n", e.what());
    return kExitFailure;
  }
  return off_plan ? exit_code::kOffPlan : exit_code::kOk;
}
