// TSI against Boost.Odeint's RKF78 (and Dormand-Prince 8(7)) on the full Woolley ascent (burn and
// coast to apoapsis), on the thesis launch (ground speed 1e-5 km/s, FPA 89
// deg) and a 60 m/s, 75 deg launch, tolerances 1e-6 to 1e-15: steps,
// evaluations, wall time (best of repeated batches), end-state error against
// the float128 TSI reference. Prints the table, then the speed ratio on the
// 60 m/s launch at matched end-state error.
//
//   bench/tsi_vs_rkf78 [SCENARIO] [--quick]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "sim/flight/setup.h"
#include "sim/flight/run.h"

using namespace marsim;

namespace {

struct Row {
  std::string launch, method;
  double tol;
  long steps, rhs;
  double wall_s;
  double error;  // max relative position/velocity error at apoapsis
};

double rel_error(const FlightResult<double>& f, const FlightResult<quad>& ref) {
  double e = 0;
  for (int part = 0; part < 2; ++part) {
    double d = 0, n = 0;
    for (int i = 0; i < 3; ++i) {
      const double q = static_cast<double>(ref.coast_end.x[3 * part + i]);
      d += (f.coast_end.x[3 * part + i] - q) * (f.coast_end.x[3 * part + i] - q);
      n += q * q;
    }
    e = std::max(e, std::sqrt(d / n));
  }
  return e;
}

double time_run(const FlightSetup& s, double min_total_s) {
  // Best of 5 batches, each long enough to time reliably.
  int reps = 1;
  double best = HUGE_VAL;
  for (int batch = 0; batch < 5; ++batch) {
    while (true) {
      const auto t0 = std::chrono::steady_clock::now();
      for (int i = 0; i < reps; ++i) run_flight(s);
      const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (dt >= min_total_s / 5 || reps > (1 << 20)) {
        best = std::min(best, dt / reps);
        break;
      }
      reps *= 2;
    }
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  std::string path = std::string(MARSIM_SOURCE_DIR) + "/scenarios/mars_woolley.ini";
  bool quick = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--quick")) quick = true;
    else path = argv[i];
  }
  const double min_total = quick ? 0.05 : 0.5;
  struct Launch { const char* name; double speed, fpa; };
  const Launch launches[] = {{"thesis_1e-5kms_89deg", 0.01, 89.0}, {"60ms_75deg", 60.0, 75.0}};
  std::vector<Row> rows;
  std::printf("%-22s %-6s %8s %7s %9s %12s %12s\n", "launch", "method", "tol", "steps",
              "rhs_evals", "wall_us", "rel_error");
  for (const auto& l : launches) {
    Scenario sc = load_scenario(path, {"launch.ground_speed_m_s=" + std::to_string(l.speed),
                                       "launch.flight_path_deg=" + std::to_string(l.fpa)});
    FlightSetup base = prepare_flight(sc);
    const auto ref = run_reference(base, 1e-30);
    for (const char* method : {"tsi", "rkf78", "dopri87"}) {
      for (int e = 6; e <= 15; ++e) {
        FlightSetup s = base;
        s.scenario.integrator.method = method;
        s.scenario.integrator.tolerance = std::pow(10.0, -e);
        const RunResult r = run_flight(s);
        Row row{l.name, method, s.scenario.integrator.tolerance, r.flight.stats.steps,
                r.flight.stats.rhs_evals, time_run(s, min_total), rel_error(r.flight, ref)};
        rows.push_back(row);
        std::printf("%-22s %-6s %8.0e %7ld %9ld %12.1f %12.3e\n", row.launch.c_str(), method,
                    row.tol, row.steps, row.rhs, row.wall_s * 1e6, row.error);
        std::fflush(stdout);
      }
    }
  }
  // Matched error on the 60 m/s launch: the tightest error both reach.
  auto best_error = [&](const char* m) {
    double b = HUGE_VAL;
    for (const auto& r : rows)
      if (r.launch == "60ms_75deg" && r.method == m) b = std::min(b, r.error);
    return b;
  };
  auto fastest_within = [&](const char* m, double matched) {
    double t = HUGE_VAL;
    for (const auto& r : rows)
      if (r.launch == "60ms_75deg" && r.method == m && r.error <= matched) t = std::min(t, r.wall_s);
    return t;
  };
  // For reference: against Dormand-Prince 8(7), whose error estimate has no
  // blind spot on this problem (docs/tsi.md).
  const double matched_dp = std::max(best_error("tsi"), best_error("dopri87"));
  std::printf("tsi_vs_dopri87_speedup_at_matched_error: %.3f (error %.3e)\n",
              fastest_within("dopri87", matched_dp) / fastest_within("tsi", matched_dp), matched_dp);
  const double matched = std::max(best_error("tsi"), best_error("rkf78"));
  const double ratio = fastest_within("rkf78", matched) / fastest_within("tsi", matched);
  if (matched > 1e-9)
    std::printf("note: the tightest error both reach (%.3e) is looser than 1e-9\n", matched);
  std::printf("tsi_vs_rkf78_speedup_at_matched_error: %.3f (error %.3e)\n", ratio, matched);
  return 0;
}
