// marsim-solo: one scenario, one process. Prints a readable summary; writes
// the summary JSON and the trajectory CSV on request; compares two methods;
// solves for the thrust elevation that reaches a target apoapsis.
#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "marsim/version.h"
#include "sim/isa/isa.h"
#include "exit_codes.h"
#include "logger/trajectory/output_file.h"
#include "atmosphere/table.h"
#include "guidance/fly.h"
#include "guidance/guidance.h"
#include "sim/flight/sequencer.h"
#include "sim/model/reference_frames.h"
#include "sim/propagators/methods.h"
#include "sim/propagators/rk_propagator.h"
#include "sim/flight/run.h"
#include "sim/flight/solve.h"
#include "sim/flight/console.h"
#include "sim/flight/summary.h"
#include "logger/trajectory/trajectory_csv.h"
#include "sim/text/number_text.h"
#include "sim/workshop/workshop.h"

namespace po = boost::program_options;
using namespace marsim;

namespace {

constexpr int kExitConfig = exit_code::kBadInput;
constexpr int kExitFailure = exit_code::kFailure;
constexpr int kExitIo = exit_code::kIo;
const std::string kIntegratorHelp = method_names("|");  // tsi|rkf45|...

// The summary JSON, written whole under a temporary name, then renamed.
template <class Write>
void write_json_file(const std::string& path, Write&& write) {
  std::ostringstream js;
  write(js);
  output::OutputFile f(path);
  f.write(js.str());
  f.commit();
}

struct SoloOptions {
  std::string scenario_path, integrator, isa, summary_json, trajectory_csv, reference_csv, compare, solve, target;
  double tol = 0, frames_s = 0, sample_s = 1.0;
  std::vector<std::string> sets;  // every override: --set, then --integrator and --tol
  bool check = false, reference = false, wall_time = true;
};

// The command line into o; returns an exit code, or -1 to run.
int parse_options(int argc, char** argv, SoloOptions& o) {
  po::options_description opts("marsim-solo SCENARIO [options]");
  opts.add_options()
      ("help,h", "this help")
      ("version", "print the version")
      ("scenario", po::value(&o.scenario_path), "scenario file (INI)")
      ("integrator", po::value(&o.integrator), kIntegratorHelp.c_str())
      ("tol", po::value(&o.tol), "tolerance (overrides [integrator] tolerance)")
      ("isa", po::value(&o.isa), "instruction set the propagators run in: auto|baseline|x86-64-v3|x86-64-v4 (overrides [integrator] isa)")
      ("set", po::value(&o.sets)->composing(), "override a key: section.key=value (repeatable)")
      ("summary-json", po::value(&o.summary_json), "write the summary JSON here")
      ("trajectory-csv", po::value(&o.trajectory_csv), "write the trajectory CSV here (docs/trajectory.md)")
      ("sample-s", po::value(&o.sample_s), "trajectory.csv: a row every S seconds of the dense output, plus every event; 0: every step (default 1)")
      ("compare", po::value(&o.compare), "also run METHOD and compare the end states")
      ("reference", "also run the float128 TSI reference and print the relative errors")
      ("reference-csv", po::value(&o.reference_csv), "also run the float128 TSI reference and write its trajectory CSV here (--sample-s applies)")
      ("solve", po::value(&o.solve), "solve for a variable: eps_deg, or any section.key of the scenario")
      ("target", po::value(&o.target), "target of --solve: apoapsis_km=<km>")
      ("no-wall-time", "write \"wall_s\": null so repeated runs compare byte for byte")
      ("check", "only read and check the scenario (and its table); exit 0 or 2")
      ("frames", po::value(&o.frames_s), "fly in lockstep frames of this period [s], as the distributed run does");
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
  if (vm.count("help") || o.scenario_path.empty()) {
    std::cout << opts << "\n";
    return vm.count("help") ? 0 : kExitConfig;
  }
  if (!o.integrator.empty()) o.sets.push_back("integrator.method=" + o.integrator);
  if (vm.count("isa")) {
    if (const std::string why = isa::option_error(o.isa); !why.empty()) {
      std::fprintf(stderr, "marsim-solo: %s\n", why.c_str());
      return kExitConfig;
    }
    o.sets.push_back("integrator.isa=" + o.isa);
  }
  if (vm.count("tol")) {
    o.sets.push_back("integrator.tolerance=" + significant_text(o.tol, 17));
  }
  o.check = vm.count("check") > 0;
  o.reference = vm.count("reference") > 0;
  o.wall_time = !vm.count("no-wall-time");
  return -1;
}

// The workshop's exercises (decay, shm) are scenarios of their own kind:
// one is run here whole. Returns its exit code, or nothing for a flight.
std::optional<int> run_if_workshop(const SoloOptions& o) {
  try {
    Ini ini = Ini::parse_file(o.scenario_path);
    for (const auto& s : o.sets) ini.set(s);
    if (!is_workshop_scenario(ini)) return std::nullopt;
    const WorkshopProblem p = parse_workshop(ini);
    if (o.check) return 0;  // read and checked; not run
    // An earlier run's results go first: a failed run leaves none behind.
    if (!o.trajectory_csv.empty()) output::remove_result(o.trajectory_csv);
    if (!o.summary_json.empty()) output::remove_result(o.summary_json);
    const auto rows = run_workshop(p);
    print_workshop(p, rows);
    if (!o.trajectory_csv.empty()) {
      output::OutputFile f(o.trajectory_csv);
      write_workshop_csv(f.get(), p, rows);
      f.commit();
    }
    if (!o.summary_json.empty())
      write_json_file(o.summary_json, [&](std::ostream& out) { write_workshop_json(out, p, rows); });
    return 0;
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "marsim-solo: %s\n", e.what());
    return kExitConfig;
  } catch (const output::OutputError& e) {
    std::fprintf(stderr, "marsim-solo: %s\n", e.what());
    return kExitIo;
  }
}

// The flight as the scenario says; returns an exit code, or -1 to fly.
int prepare(const SoloOptions& o, FlightSetup& setup) {
  try {
    setup = prepare_flight(load_scenario(o.scenario_path, o.sets));
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "marsim-solo: %s\n", e.what());
    return kExitConfig;
  } catch (const atmosphere::TableError& e) {
    std::fprintf(stderr, "marsim-solo: atmosphere table: %s\n", e.what());
    return kExitConfig;
  }
  return -1;
}

// --check: the scenario is read; the guidance's own checks remain.
int check_guidance(const FlightSetup& setup) {
  try {
    guidance::Guidance gd(setup.scenario);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "marsim-solo: %s\n", e.what());
    return kExitConfig;
  }
  return 0;
}

// --solve: the flight re-made with the solved value. Returns an exit code
// for a malformed --target, or -1 to fly.
int solve_if_asked(SoloOptions& o, FlightSetup& setup) {
  if (o.solve.empty()) return -1;
  // What --solve is doing: each trial as it ends, on stderr.
  const SolveTrace trace = [&](int n, double x, double apo_km) {
    std::fprintf(stderr, "solve: trial %d: %s = %.12g -> apoapsis %.6f km\n", n, o.solve.c_str(), x, apo_km);
  };
  if (o.solve != "eps_deg") {
    // Any number of the scenario ("section.key"), e.g. a guidance target:
    // each trial flies the scenario with that key set.
    if (o.target.rfind("apoapsis_km=", 0) != 0 || o.solve.find('.') == std::string::npos) {
      std::fprintf(stderr, "marsim-solo: --solve section.key --target apoapsis_km=<km>\n");
      return kExitConfig;
    }
    const double km = std::stod(o.target.substr(o.target.find('=') + 1));
    const ScenarioText text = ScenarioText::read(o.scenario_path).with(o.sets);  // read once for every trial
    const SolveResult sol = guidance::solve_key_for_apoapsis(text, o.solve, km, guidance::SolveOptions{trace});
    std::printf("solved: %s = %.12g reaches apoapsis %.6f km MOLA (target %g km) with %d simulations\n",
                o.solve.c_str(), sol.value, sol.apoapsis_km, km, sol.simulations);
    o.sets.push_back(o.solve + "=" + significant_text(sol.value, 17));
    setup = prepare_flight(text.load({o.sets.back()}));
    return -1;
  }
  if (o.target.rfind("apoapsis_km=", 0) != 0) {
    std::fprintf(stderr, "marsim-solo: --solve eps_deg --target apoapsis_km=<km>\n");
    return kExitConfig;
  }
  const double km = std::stod(o.target.substr(o.target.find('=') + 1));
  SolveResult sol = solve_eps_for_apoapsis(setup, km, trace);
  setup.scenario.burn.eps_deg = sol.value;
  setup.burn_command.eps_rad = sol.value * kDegToRad;
  std::printf("solved: eps_T = %.12f deg reaches apoapsis %.6f km MOLA (target %g km)\n", sol.value,
              sol.apoapsis_km, km);
  print_validation(setup, sol);
  return -1;
}

// Flies the scenario into *run, with --trajectory-csv its rows as they come.
// Returns an exit code for a bad --sample-s, or -1 when flown.
int fly_recording(const SoloOptions& o, const FlightSetup& setup, RunResult* run) {
  if (o.trajectory_csv.empty()) {
    *run = guidance::fly_scenario(setup, o.frames_s);
    return -1;
  }
  if (!(o.sample_s >= 0) || !std::isfinite(o.sample_s)) {
    std::fprintf(stderr, "marsim-solo: --sample-s %g: must be a finite number >= 0 [s]\n", o.sample_s);
    return kExitConfig;
  }
  output::OutputFile csv(o.trajectory_csv);
  TrajectoryCsv traj(csv.get(), setup.scenario.planet, setup.model.atmosphere, o.sample_s);
  traj.start(setup.x0);
  const FrameSink sink = [&](double t, const State& x, const std::vector<TaylorStepRecord>& steps,
                             const std::vector<FlightEvent>& events) { traj.frame(t, x, steps, events); };
  *run = guidance::fly_scenario(setup, o.frames_s, nullptr, &sink);
  csv.commit();
  return -1;
}

// --reference-csv: the float128 reference's trajectory, in trajectory.csv's
// layout, sampled from its Taylor steps (coefficients rounded to double).
void write_reference_csv(const SoloOptions& o, const FlightSetup& setup) {
  if (o.reference_csv.empty()) return;
  output::OutputFile csv(o.reference_csv);
  TrajectoryCsv traj(csv.get(), setup.scenario.planet, setup.model.atmosphere, o.sample_s);
  traj.start(setup.x0);
  const FrameSink sink = [&](double t, const State& x, const std::vector<TaylorStepRecord>& steps,
                             const std::vector<FlightEvent>& events) { traj.frame(t, x, steps, events); };
  run_reference(setup, 1e-28, &sink);
  csv.commit();
}

// --compare: the same flight by another method, and the two end states.
// Returns an exit code for an unknown method, or -1.
int compare_if_asked(const SoloOptions& o, const FlightSetup& setup, const RunResult& run) {
  if (o.compare.empty()) return -1;
  FlightSetup other = setup;
  other.scenario.integrator.method = o.compare;
  if (o.compare != "tsi" && !is_rk_method(o.compare)) {
    std::fprintf(stderr, "marsim-solo: --compare: unknown method '%s'\n", o.compare.c_str());
    return kExitConfig;
  }
  RunResult b = run_flight(other);
  print_summary(other, b);
  print_compare(run, b);
  return -1;
}

// Flies (after --solve), reports and writes the results; returns the exit code.
int fly(SoloOptions& o, FlightSetup& setup) {
  try {
    if (int rc = solve_if_asked(o, setup); rc >= 0) return rc;
    // An earlier run's results go first: a failed run leaves none behind.
    if (!o.summary_json.empty()) output::remove_result(o.summary_json);
    RunResult run;
    if (int rc = fly_recording(o, setup, &run); rc >= 0) return rc;
    print_summary(setup, run);
    warn_above_table("marsim-solo", setup, run);
    if (!o.summary_json.empty()) {
      SummaryOptions so;
      so.wall_time = o.wall_time;
      write_json_file(o.summary_json, [&](std::ostream& out) { write_summary_json(out, setup, run, so); });
    }
    if (int rc = compare_if_asked(o, setup, run); rc >= 0) return rc;
    if (o.reference) print_reference_errors(run, run_reference(setup));
    write_reference_csv(o, setup);
    if (planned(setup.scenario.coast, run.flight.ended_by)) return exit_code::kOk;
    std::fprintf(stderr, "marsim-solo: %s: the flight ended by %s, not as the scenario plans%s%s\n",
                 o.scenario_path.c_str(), to_string(run.flight.ended_by), run.flight.end_detail.empty() ? "" : ": ",
                 run.flight.end_detail.c_str());
    return exit_code::kOffPlan;
  } catch (const SolveFailure& e) {
    std::fprintf(stderr, "marsim-solo: --solve %s: %s\n", o.solve.c_str(), e.what());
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
}

}  // namespace

int main(int argc, char** argv) {
  if (answer_version(argc, argv, "marsim-solo")) {  // and the instruction set a run would use
    std::printf("%s\n", isa::version_line().c_str());
    return 0;
  }
  SoloOptions o;
  if (int rc = parse_options(argc, argv, o); rc >= 0) return rc;
  if (std::optional<int> rc = run_if_workshop(o)) return *rc;
  FlightSetup setup;
  if (int rc = prepare(o, setup); rc >= 0) return rc;
  if (o.check) return check_guidance(setup);
  return fly(o, setup);
}
