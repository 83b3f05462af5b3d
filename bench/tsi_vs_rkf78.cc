// TSI against Boost.Odeint's RKF78 (and Dormand-Prince 8(7)) on full ascents
// (burn and coast to apoapsis) of both vehicles (Woolley, Benito), on the
// thesis launch (ground speed 1e-5 km/s, FPA 89 deg) and a 60 m/s, 75 deg
// launch, tolerances 1e-6 to 1e-15: steps, evaluations, time (the thread's
// CPU time, best of 5 batches), end-state error against the float128 TSI
// reference.
//
// Methods: tsi (the compiled kernels, Jorba-Zou's order), tsi-int (the
// interpreter), tsi-p10 and tsi-p12 (compiled, fixed orders), rkf78 as
// Odeint users run it (through the kinks, rk_knots = ignore), rkf78-loc
// (marsim's default: a crossed knot located by re-stepping), rkf78-kn
// (knot-aware: steps cut to end on the predicted knot, rk_knots = predict),
// dopri87 (knots located).
//
// Prints the table, the speed ratios at matched error (1e-9, 1e-12, the
// tightest both reach), ns per tape node and order of one Taylor sweep, the
// step anatomy at 1e-12 (where each method's steps go, which limit set
// TSI's), and last the ratio against the faster RKF78 variant on the Woolley 60 m/s
// launch at the tightest matched error.
//
//   bench/tsi_vs_rkf78 [SCENARIO ...] [--quick]
#include <algorithm>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "marsim/version.h"
#include "sim/flight/setup.h"
#include "sim/flight/run.h"
#include "sim/propagators/compiled/flight_series.h"
#include "sim/propagators/tsi_propagator.h"

using namespace marsim;

namespace {

struct Row {
  std::string vehicle, launch, method;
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

// The thread's CPU time [s]: on a shared machine, wall time mostly measures
// the other processes.
double cpu_now() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

template <class F>
double best_time(const F& run, double min_total_s) {
  // Best of 5 batches, each long enough to time reliably.
  int reps = 1;
  double best = HUGE_VAL;
  for (int batch = 0; batch < 5; ++batch) {
    while (true) {
      const double t0 = cpu_now();
      for (int i = 0; i < reps; ++i) run();
      const double dt = cpu_now() - t0;
      if (dt >= min_total_s / 5 || reps > (1 << 20)) {
        best = std::min(best, dt / reps);
        break;
      }
      reps *= 2;
    }
  }
  return best;
}

struct Method {
  const char* name;
  const char* integrator;
  const char* knots;  // rk_knots
  bool compiled;
  int order;  // TSI: 0 = Jorba-Zou's from the tolerance
};
const Method kMethods[] = {{"tsi", "tsi", "stop", true, 0},          {"tsi-int", "tsi", "stop", false, 0},
                           {"tsi-p10", "tsi", "stop", true, 10},     {"tsi-p12", "tsi", "stop", true, 12},
                           {"rkf78", "rkf78", "ignore", false, 0},   {"rkf78-loc", "rkf78", "stop", false, 0},
                           {"rkf78-kn", "rkf78", "predict", false, 0}, {"dopri87", "dopri87", "stop", false, 0}};

// The flight `base` flown by method m at tolerance tol.
FlightSetup with_method(const FlightSetup& base, const Method& m, double tol) {
  FlightSetup s = base;
  auto& ig = s.scenario.integrator;
  ig.method = m.integrator;
  ig.tolerance = tol;
  ig.tsi_compiled = m.compiled;
  ig.order = m.order;
  ig.rk_stop_at_knots = std::strcmp(m.knots, "ignore") != 0;
  ig.rk_predict_knots = std::strcmp(m.knots, "predict") == 0;
  return s;
}

// Time of one Taylor sweep set (all orders to p) of the burn tape in a
// section, compiled and interpreted, per computed node and order.
void per_node_figures(const FlightSetup& setup, double min_total) {
  const auto& atm = *setup.model.atmosphere;
  const atmosphere::Region& reg = atm.region(3);
  TapeShape shape;
  shape.engine_on = true;
  shape.temperature_degree = reg.temperature_K.degree;
  shape.density_degree = reg.ln_density.degree;
  auto tape = record_flight_tape<double>(setup.model, shape);
  std::vector<double> values;
  append_param_values<double>(values, reg, drag_coeffs(setup.model.drag, 2),
                              thrust_coeffs(setup.model.vehicle, setup.burn_command));
  for (int i = 0; i < tape->num_params(); ++i) tape->set_param(i, values[i]);
  int computed = 0;
  for (int i = tape->num_vars(); i < tape->size(); ++i)
    if (!tape->constant_series(i)) ++computed;
  computed += tape->num_vars();
  const double h = 0.5 * (atm.lower(3) + atm.upper(3)), r = setup.model.planet.radius_m + h;
  const State x{r * 0.6, r * 0.8, 0.0, -900.0, 1000.0, 700.0, 180.0};
  std::printf("\nper_sweep: burn tape in section 3 (degrees %d/%d), %d nodes, %d computed per order\n",
              shape.temperature_degree, shape.density_degree, tape->size(), computed);
  std::printf("%-6s %12s %12s %14s %14s %8s\n", "order", "compiled_us", "interp_us", "compiled_ns/no",
              "interp_ns/no", "speedup");
  for (int p : {10, 12, 16, 19}) {
    taylor::compiled::CompiledSeries cs;
    if (!cs.reset(setup.model, shape, *tape, p)) {
      std::printf("no kernel\n");
      return;
    }
    taylor::Series<double> s(tape.get(), p);
    double sink = 0;
    const double tc = best_time([&] { cs.compute(10.0, x.data(), p); sink += cs.coeffs(0)[p]; }, min_total);
    const double ti = best_time([&] { s.compute(10.0, x.data(), p); sink += s.coeffs(0)[p]; }, min_total);
    const double per = static_cast<double>(computed) * p;
    std::printf("%-6d %12.3f %12.3f %14.2f %14.2f %8.2f%s\n", p, tc * 1e6, ti * 1e6, tc * 1e9 / per,
                ti * 1e9 / per, ti / tc, sink == 12345.678 ? " " : "");
  }
}

// Where a flight's steps go: each accepted step counted by where it ends.
// Stretches: lift-off (the first 10 s), below 50 km, 50 km to the top of
// the atmosphere table (thin air, drag still on), above the table.
class StepAnatomy : public StepObserver<double> {
 public:
  static constexpr int kStretches = 4;
  StepAnatomy(double radius_m, double top_m) : radius_m_(radius_m), top_m_(top_m) {}
  void on_step(const double& t, const State& x) override {
    const double alt = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) - radius_m_;
    const int k = t < 10.0 ? 0 : alt < 50e3 ? 1 : alt < top_m_ ? 2 : 3;
    ++steps[k];
    // Lift-off: the step against the time flown so far (t0 = 0).
    if (k == 0 && t_prev_ > 0) liftoff_ratios.push_back((t - t_prev_) / t_prev_);
    t_prev_ = t;
  }
  long steps[kStretches] = {0, 0, 0, 0};
  std::vector<double> liftoff_ratios;

 private:
  double radius_m_, top_m_, t_prev_ = 0;
};

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Step anatomy of each method at one tolerance: where the steps go, and for
// TSI which limit set them (the state's step rule, the drag or Mach series'
// own convergence, an event or knot ending the step).
void step_anatomy(const FlightSetup& base, const std::string& vehicle, const char* launch, double tol) {
  for (const Method& m : kMethods) {
    const std::string name = m.name;
    if (name != "tsi" && name != "rkf78-loc" && name != "rkf78-kn" && name != "dopri87") continue;
    const FlightSetup s = with_method(base, m, tol);
    StepAnatomy a(s.model.planet.radius_m, s.model.atmosphere ? s.model.atmosphere->top_m() : 0.0);
    const RunResult r = run_flight(s, &a);
    const auto& st = r.flight.stats;
    std::printf("%-14s %-22s %-9s %7ld %8ld %8ld %8ld %8ld %7ld", vehicle.c_str(), launch, m.name,
                st.steps, a.steps[0], a.steps[1], a.steps[2], a.steps[3], st.event_steps);
    if (name == "tsi")
      std::printf(" %6ld %6ld %6ld %8.3f", st.steps - st.event_steps - st.drag_limited_steps - st.mach_limited_steps,
                  st.drag_limited_steps, st.mach_limited_steps, median(a.liftoff_ratios));
    std::printf("\n");
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (marsim::answer_version(argc, argv, "tsi_vs_rkf78")) return 0;
  constexpr const char* kUsage =
      "usage: tsi_vs_rkf78 [--quick] [SCENARIO.ini ...]\n"
      "  TSI against RKF78 on each scenario (default: mars_woolley, mars_benito) at two launches:\n"
      "  steps, right-hand-side evaluations, CPU time and error against the float128 reference;\n"
      "  --quick: shorter timings. --help, --version\n";
  if (marsim::answer_help(argc, argv, kUsage)) return 0;
  std::vector<std::string> paths;
  bool quick = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--quick")) quick = true;
    else if (argv[i][0] == '-') {
      std::fprintf(stderr, "tsi_vs_rkf78: unknown option %s\n%s", argv[i], kUsage);
      return 2;
    } else paths.push_back(argv[i]);
  }
  if (paths.empty())
    for (const char* s : {"mars_woolley.ini", "mars_benito.ini"})
      paths.push_back(std::string(MARSIM_SOURCE_DIR) + "/scenarios/" + s);
  const double min_total = quick ? 0.05 : 0.5;
  struct Launch { const char* name; double speed, fpa; };
  const Launch launches[] = {{"thesis_1e-5kms_89deg", 0.01, 89.0}, {"60ms_75deg", 60.0, 75.0}};
  std::vector<Row> rows;
  std::printf("%-14s %-22s %-9s %8s %7s %9s %12s %12s\n", "vehicle", "launch", "method", "tol",
              "steps", "rhs_evals", "cpu_us", "rel_error");
  const long fallbacks0 = taylor::compiled::CompiledSeries::num_fallbacks();
  struct Flown { FlightSetup setup; std::string vehicle; const char* launch; };
  std::vector<Flown> flown;  // for the step anatomy after the tables
  std::vector<std::string> vehicles;
  for (const auto& path : paths) {
    for (const auto& l : launches) {
      Scenario sc = load_scenario(path, {"launch.ground_speed_m_s=" + std::to_string(l.speed),
                                         "launch.flight_path_deg=" + std::to_string(l.fpa)});
      const std::string vehicle = sc.name;
      if (std::find(vehicles.begin(), vehicles.end(), vehicle) == vehicles.end())
        vehicles.push_back(vehicle);
      FlightSetup base = prepare_flight(sc);
      const auto ref = run_reference(base, 1e-30);
      flown.push_back({base, vehicle, l.name});
      if (vehicle == vehicles.front() && std::string(l.name) == "60ms_75deg")
        per_node_figures(base, min_total), std::printf("\n");
      for (const Method& m : kMethods) {
        for (int e = 6; e <= 15; ++e) {
          const FlightSetup s = with_method(base, m, std::pow(10.0, -e));
          const RunResult r = run_flight(s);
          Row row{vehicle, l.name, m.name, s.scenario.integrator.tolerance, r.flight.stats.steps,
                  r.flight.stats.rhs_evals, best_time([&] { run_flight(s); }, min_total),
                  rel_error(r.flight, ref)};
          rows.push_back(row);
          std::printf("%-14s %-22s %-9s %8.0e %7ld %9ld %12.1f %12.3e\n", vehicle.c_str(), l.name,
                      m.name, row.tol, row.steps, row.rhs, row.wall_s * 1e6, row.error);
          std::fflush(stdout);
        }
      }
    }
  }
  if (taylor::compiled::CompiledSeries::num_fallbacks() != fallbacks0)
    std::printf("note: some TSI tapes ran on the interpreter (no kernel for their shape)\n");

  auto best_error = [&](const std::string& v, const std::string& l, const std::string& m) {
    double b = HUGE_VAL;
    for (const auto& r : rows)
      if (r.vehicle == v && r.launch == l && r.method == m) b = std::min(b, r.error);
    return b;
  };
  auto fastest_within = [&](const std::string& v, const std::string& l, const std::string& m,
                            double matched) {
    double t = HUGE_VAL;
    for (const auto& r : rows)
      if (r.vehicle == v && r.launch == l && r.method == m && r.error <= matched)
        t = std::min(t, r.wall_s);
    return t;
  };
  // Ratio peer time / TSI time at error E (both must reach it).
  auto ratio = [&](const std::string& v, const std::string& l, const std::string& peer,
                   const std::string& tsi, double e) {
    const double a = fastest_within(v, l, peer, e), b = fastest_within(v, l, tsi, e);
    return std::isfinite(a) && std::isfinite(b) ? a / b : NAN;
  };
  std::printf("\nspeedup at matched error (peer time / tsi time; tightest: the tightest error both reach)\n");
  std::printf("%-14s %-22s %-10s %9s %9s %9s %11s\n", "vehicle", "launch", "peer", "at_1e-9",
              "at_1e-12", "tightest", "(error)");
  for (const auto& v : vehicles)
    for (const auto& l : launches)
      for (const char* peer : {"rkf78", "rkf78-loc", "rkf78-kn", "dopri87", "tsi-int", "tsi-p10", "tsi-p12"}) {
        const double tight = std::max(best_error(v, l.name, "tsi"), best_error(v, l.name, peer));
        std::printf("%-14s %-22s %-10s %9.3f %9.3f %9.3f %11.3e\n", v.c_str(), l.name, peer,
                    ratio(v, l.name, peer, "tsi", 1e-9), ratio(v, l.name, peer, "tsi", 1e-12),
                    ratio(v, l.name, peer, "tsi", tight), tight);
      }
  // Compiled against the interpreter, tolerance by tolerance (same steps).
  std::printf("\ncompiled vs interpreter, end to end (interpreter time / compiled time)\n");
  for (const auto& v : vehicles)
    for (const auto& l : launches) {
      std::printf("%-14s %-22s", v.c_str(), l.name);
      for (const auto& r : rows)
        if (r.vehicle == v && r.launch == l.name && r.method == "tsi")
          for (const auto& q : rows)
            if (q.vehicle == v && q.launch == l.name && q.method == "tsi-int" && q.tol == r.tol)
              std::printf(" %.2f", q.wall_s / r.wall_s);
      std::printf("\n");
    }

  std::printf("\nstep anatomy at tol 1e-12: steps ending in each stretch (liftoff: t < 10 s; "
              "dense: below 50 km; thin: 50 km to the table's top; above), event-ended steps; TSI:\n"
              "the steps each limit set (state: the state's step rule, or an end time such as cut-off; drag series; "
              "Mach series), and at lift-off the median step / time flown\n");
  std::printf("%-14s %-22s %-9s %7s %8s %8s %8s %8s %7s %6s %6s %6s %8s\n", "vehicle", "launch", "method",
              "steps", "liftoff", "dense", "thin", "above", "events", "state", "drag", "mach", "h/t");
  for (const auto& f : flown) step_anatomy(f.setup, f.vehicle, f.launch, 1e-12);

  // Headline: the first vehicle's 60 m/s launch, against the faster RKF78
  // variant at the tightest error both reach.
  const std::string hv = vehicles.front(), hl = "60ms_75deg";
  const double matched_dp = std::max(best_error(hv, hl, "tsi"), best_error(hv, hl, "dopri87"));
  std::printf("\ntsi_vs_dopri87_speedup_at_matched_error: %.3f (error %.3e)\n",
              fastest_within(hv, hl, "dopri87", matched_dp) / fastest_within(hv, hl, "tsi", matched_dp),
              matched_dp);
  // The tightest error TSI and some RKF78 variant reach; there, the fastest
  // RKF78 run of any variant.
  double rk_error = HUGE_VAL;
  for (const char* peer : {"rkf78", "rkf78-loc", "rkf78-kn"})
    rk_error = std::min(rk_error, best_error(hv, hl, peer));
  const double matched = std::max(best_error(hv, hl, "tsi"), rk_error);
  double best_rk = HUGE_VAL;
  for (const char* peer : {"rkf78", "rkf78-loc", "rkf78-kn"})
    best_rk = std::min(best_rk, fastest_within(hv, hl, peer, matched));
  if (matched > 1e-9)
    std::printf("note: the tightest error both reach (%.3e) is looser than 1e-9\n", matched);
  std::printf("tsi_vs_rkf78_speedup_at_matched_error: %.3f (error %.3e)\n",
              best_rk / fastest_within(hv, hl, "tsi", matched), matched);
  return 0;
}
