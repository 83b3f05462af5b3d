// marsim-solo: one scenario, one process. Prints a readable summary; writes
// the summary JSON and the trajectory CSV on request; compares two methods;
// solves for the thrust elevation that reaches a target apoapsis.
#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "atmosphere/table.h"
#include "guidance/fly.h"
#include "guidance/guidance.h"
#include "sim/flight/sequencer.h"
#include "sim/model/reference_frames.h"
#include "sim/propagators/rk_propagator.h"
#include "sim/flight/run.h"
#include "sim/flight/solve.h"
#include "sim/flight/summary.h"
#include "sim/workshop/workshop.h"

namespace po = boost::program_options;
using namespace marsim;

namespace {

constexpr int kExitConfig = 2;
constexpr int kExitFailure = 1;

void print_point(const char* label, const PhaseEnd<double>& p, const FlightSetup& s) {
  const Derived d = derive(p.t, p.x, s.scenario.planet, s.model.atmosphere);
  std::printf("  %-10s t = %10.3f s  h = %9.3f km  V = %8.2f m/s  FPA = %8.4f deg  m = %8.3f kg  (%s)\n",
              label, p.t, d.altitude_km, d.inertial_speed_m_s, d.flight_path_deg, p.x[6],
              to_string(p.reason));
}

void print_summary(const FlightSetup& s, const RunResult& r) {
  const auto& f = r.flight;
  std::printf("%s: %s, tolerance %g\n", s.scenario.name.c_str(), r.method.c_str(), r.tolerance);
  print_point("burn-out", f.burnout, s);
  print_point(s.scenario.coast.until == CoastUntil::kApoapsis ? "apoapsis" : "coast end",
              f.coast_end, s);
  std::printf("  ascent propellant %.4f kg; circularisation dV %.4f m/s (plane change %.4f deg), "
              "propellant %.4f kg\n",
              s.scenario.vehicle.mass_kg - f.burnout.x[6], f.circularisation.dv_m_s,
              f.circularisation.plane_change_deg, f.circularisation.propellant_kg);
  std::printf("  steps %ld, rejected %ld, rhs evaluations %ld, event-ended steps %ld, wall %.6f s\n",
              f.stats.steps, f.stats.rejected, f.stats.rhs_evals, f.stats.event_steps, r.wall_s);
}

void print_compare(const RunResult& a, const RunResult& b) {
  std::printf("comparison %s vs %s (thesis 6.3.6): difference a-b and quotient a/b\n",
              a.method.c_str(), b.method.c_str());
  const char* names[] = {"x", "y", "z", "vx", "vy", "vz", "m"};
  for (int which = 0; which < 2; ++which) {
    const auto& pa = which == 0 ? a.flight.burnout : a.flight.coast_end;
    const auto& pb = which == 0 ? b.flight.burnout : b.flight.coast_end;
    std::printf("  %s (t %.9f vs %.9f s)\n", which == 0 ? "burn-out" : "coast end", pa.t, pb.t);
    for (int i = 0; i < kStateSize; ++i)
      std::printf("    %-2s %24.16e %24.16e  diff %11.3e  quotient %.16f\n", names[i], pa.x[i],
                  pb.x[i], pa.x[i] - pb.x[i], pb.x[i] != 0 ? pa.x[i] / pb.x[i] : NAN);
  }
}

void print_validation(const FlightSetup& s, const SolveResult& sol) {
  const auto& rep = s.scenario.reported;
  const auto& f = sol.run.flight;
  const Derived d = derive(f.burnout.t, f.burnout.x, s.scenario.planet, s.model.atmosphere);
  const double mdot_prop = s.scenario.vehicle.mass_flow_kg_s() * s.burn_end_s;
  std::printf("validation of %s against %s\n", s.scenario.name.c_str(),
              rep.source.empty() ? "(no source)" : rep.source.c_str());
  std::printf("  %-32s %14s %14s\n", "quantity", "given", "computed");
  auto row = [](const char* name, std::optional<double> given, double computed) {
    if (given) std::printf("  %-32s %14.4f %14.4f\n", name, *given, computed);
    else std::printf("  %-32s %14s %14.4f\n", name, "-", computed);
  };
  row("thrust elevation eps_T [deg]", rep.eps_deg, sol.value);
  row("thrust azimuth psi_T [deg]", rep.psi_deg, s.scenario.burn.psi_deg);
  row("propellant [kg]", rep.propellant_kg, s.scenario.vehicle.mass_kg - f.burnout.x[6]);
  std::printf("  %-32s %14s %14.4f\n", "  T/(g0 Isp) x burn time [kg]", "", mdot_prop);
  row("burn-out FPA [deg]", rep.burnout_fpa_deg, d.flight_path_deg);
  row("circularisation dV [m/s]", rep.circularisation_dv_m_s, f.circularisation.dv_m_s);
  row("ascent time [s]", rep.ascent_time_s, f.coast_end.t);
  std::printf("  apoapsis reached %.6f km MOLA with %d simulations\n", sol.apoapsis_km,
              sol.simulations);
}

}  // namespace

int main(int argc, char** argv) {
  std::string scenario_path, integrator, summary_json, trajectory_csv, compare, solve, target;
  double tol = 0, frames_s = 0;
  std::vector<std::string> sets;
  po::options_description opts("marsim-solo SCENARIO [options]");
  opts.add_options()
      ("help,h", "this help")
      ("scenario", po::value(&scenario_path), "scenario file (INI)")
      ("integrator", po::value(&integrator), "tsi|rkf45|rkf56|rkf78|dopri87|rk4|euler")
      ("tol", po::value(&tol), "tolerance (overrides [integrator] tolerance)")
      ("set", po::value(&sets)->composing(), "override a key: section.key=value (repeatable)")
      ("summary-json", po::value(&summary_json), "write the summary JSON here")
      ("trajectory-csv", po::value(&trajectory_csv), "write one CSV row per step here")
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
      const auto rows = run_workshop(p);
      double max_err = 0;
      for (const auto& r : rows)
        for (size_t i = 0; i < r.numeric.size(); ++i)
          max_err = std::max(max_err, std::abs(r.numeric[i] - r.analytic[i]));
      const auto& last = rows.back();
      std::printf("%s: %s, %zu steps to t = %g\n", p.name.c_str(), p.method.c_str(), rows.size() - 1, last.t);
      for (size_t i = 0; i < last.numeric.size(); ++i)
        std::printf("  %s = %.15g (analytic %.15g, error %.3e)\n", i == 0 ? (p.kind == "decay" ? "N" : "x") : "v",
                    last.numeric[i], last.analytic[i], last.numeric[i] - last.analytic[i]);
      std::printf("  largest error along the way %.3e\n", max_err);
      if (!trajectory_csv.empty()) {
        std::FILE* f = std::fopen(trajectory_csv.c_str(), "w");
        if (!f) { std::fprintf(stderr, "marsim-solo: cannot write %s\n", trajectory_csv.c_str()); return kExitFailure; }
        std::fprintf(f, p.kind == "decay" ? "t,n,n_analytic\n" : "t,x,v,x_analytic,v_analytic\n");
        for (const auto& r : rows) {
          std::fprintf(f, "%.17g", r.t);
          for (double v : r.numeric) std::fprintf(f, ",%.17g", v);
          for (double v : r.analytic) std::fprintf(f, ",%.17g", v);
          std::fprintf(f, "\n");
        }
        std::fclose(f);
      }
      if (!summary_json.empty()) {
        std::ofstream out(summary_json);
        out << "{\n  \"schema\": \"marsim.workshop.v1\",\n  \"scenario\": \"" << p.name << "\",\n  \"integrator\": \""
            << p.method << "\",\n  \"steps\": " << rows.size() - 1 << ",\n  \"t_end\": " << fmt17(last.t)
            << ",\n  \"final\": [";
        for (size_t i = 0; i < last.numeric.size(); ++i) out << (i ? ", " : "") << fmt17(last.numeric[i]);
        out << "],\n  \"analytic\": [";
        for (size_t i = 0; i < last.analytic.size(); ++i) out << (i ? ", " : "") << fmt17(last.analytic[i]);
        out << "],\n  \"max_error\": " << fmt17(max_err) << "\n}\n";
      }
      return 0;
    }
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "marsim-solo: %s\n", e.what());
    return kExitConfig;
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
  try {
    RunResult run;
    if (!solve.empty() && solve != "eps_deg") {
      // Any number of the scenario ("section.key"), e.g. a guidance target:
      // each trial flies the scenario with that key set.
      if (target.rfind("apoapsis_km=", 0) != 0 || solve.find('.') == std::string::npos) {
        std::fprintf(stderr, "marsim-solo: --solve section.key --target apoapsis_km=<km>\n");
        return kExitConfig;
      }
      const double km = std::stod(target.substr(target.find('=') + 1));
      const std::string section = solve.substr(0, solve.find('.')), key = solve.substr(solve.find('.') + 1);
      Ini ini = Ini::parse_file(scenario_path);
      for (const auto& o : sets) ini.set(o);
      const IniValue* v = ini.find(section, key);
      if (!v) {
        std::fprintf(stderr, "marsim-solo: --solve %s: the scenario has no such key\n", solve.c_str());
        return kExitConfig;
      }
      const double x0 = std::stod(v->text);
      auto fly = [&](double x) {
        char buf[48];
        std::snprintf(buf, sizeof buf, "%.17g", x);
        auto s2 = sets;
        s2.push_back(solve + "=" + buf);
        return guidance::fly_scenario(prepare_flight(load_scenario(scenario_path, s2)));
      };
      const SolveResult sol = solve_for_apoapsis(
          fly, [&](const RunResult& r) { return apoapsis_km(setup, r); }, x0,
          std::max(1e-3, std::abs(x0) * 1e-3), -HUGE_VAL, HUGE_VAL, km);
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
      SolveResult sol = solve_eps_for_apoapsis(setup, km);
      setup.scenario.burn.eps_deg = sol.value;
      setup.burn_command.eps_rad = sol.value * kDegToRad;
      std::printf("solved: eps_T = %.12f deg reaches apoapsis %.6f km MOLA (target %g km)\n",
                  sol.value, sol.apoapsis_km, km);
      print_validation(setup, sol);
    }
    std::FILE* csv = nullptr;
    std::unique_ptr<CsvTrajectory> traj;
    if (!trajectory_csv.empty()) {
      csv = std::fopen(trajectory_csv.c_str(), "w");
      if (!csv) {
        std::fprintf(stderr, "marsim-solo: cannot write %s\n", trajectory_csv.c_str());
        return kExitFailure;
      }
      traj = std::make_unique<CsvTrajectory>(csv, setup);
      traj->start(setup.x0);
    }
    run = guidance::fly_scenario(setup, frames_s, traj.get());
    if (csv) std::fclose(csv);
    print_summary(setup, run);
    if (!summary_json.empty()) {
      std::ofstream out(summary_json);
      if (!out) {
        std::fprintf(stderr, "marsim-solo: cannot write %s\n", summary_json.c_str());
        return kExitFailure;
      }
      SummaryOptions so;
      so.wall_time = !vm.count("no-wall-time");
      write_summary_json(out, setup, run, so);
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
      auto ref = run_reference(setup);
      std::printf("float128 TSI reference: relative error of %s\n", run.method.c_str());
      for (int which = 0; which < 2; ++which) {
        const auto& p = which == 0 ? run.flight.burnout : run.flight.coast_end;
        const auto& q = which == 0 ? ref.burnout : ref.coast_end;
        double dr = 0, rr = 0, dv = 0, vv = 0;
        for (int i = 0; i < 3; ++i) {
          const double qr = static_cast<double>(q.x[i]), qv = static_cast<double>(q.x[i + 3]);
          dr += (p.x[i] - qr) * (p.x[i] - qr); rr += qr * qr;
          dv += (p.x[i + 3] - qv) * (p.x[i + 3] - qv); vv += qv * qv;
        }
        std::printf("  %-10s position %.3e  velocity %.3e  time %.3e s\n",
                    which == 0 ? "burn-out" : "coast end", std::sqrt(dr / rr), std::sqrt(dv / vv),
                    p.t - static_cast<double>(q.t));
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "marsim-solo: %s\n", e.what());
    return kExitFailure;
  }
  return 0;
}
