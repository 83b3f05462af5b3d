// bench/tsi_vs_rkf78's figures beside the speed ratios: the build header,
// compiled against interpreted TSI, a sweep set's cost per node, the step
// anatomy, a sweep's cases per second, and a burn step against the
// machine's multiply-add peak.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "sim/ensemble/ensemble.h"
#include "sim/scenario/atmosphere_cache.h"
#include "sim/flight/run.h"
#include "sim/isa/isa.h"
#include "sim/propagators/compiled/flight_series.h"
#include "sim/propagators/tsi_propagator.h"
#include "sim/taylor/step_control.h"
#include "study/cases.h"
#include "study/run_case.h"
#include "study/sweep_file.h"
#include "tsi_vs_rkf78.h"

namespace marsim::bench {

using timing::Configuration;
using timing::ProtocolResult;

namespace {

// The instruction set this file (and the rest of the tree, the baseline
// copy of the propagators included) was compiled for.
const char* rk_side_isa() {
#if defined(__AVX512F__)
  return "AVX-512 (FMA, AVX2)";
#elif defined(__AVX2__) && defined(__FMA__)
  return "x86-64-v3 level (FMA, AVX2)";
#elif defined(__FMA__)
  return "FMA";
#else
  return "baseline (no FMA, no AVX2)";
#endif
}

}  // namespace

void print_header(const Options& opt) {
  if (opt.quick)
    std::printf("QUICK RUN (--quick): %zu tolerances, %d rounds x %d repeats, batches >= %.0f ms, without the "
                "peers dopri87-kn and rkf56; figures are indicative only\n",
                opt.tol_exponents.size(), opt.timing.rounds, opt.timing.repeats, opt.timing.min_batch_s * 1e3);
  std::printf("build: the tree compiled with '%s': %s (the propagators once more for each other ISA built)\n",
              MARSIM_BENCH_CXX_FLAGS, rk_side_isa());
  std::printf("build: TSI kernels compiled with '%s %s' (on top of the flags above)\n", MARSIM_BENCH_CXX_FLAGS,
              MARSIM_BENCH_KERNEL_FLAGS);
  std::printf("isa: both sides (the propagators, RK and TSI, and the kernels) run in %s (--isa; %s); the "
              "per-node and step-peak parts, which call the engine directly, run in the baseline\n",
              opt.isa.c_str(), isa::version_line().c_str());
  std::printf("timing: thread CPU time; each flight's configurations warmed once, then timed round-robin "
              "(interleaved) in batches >= %.0f ms; minimum of %d rounds; %d repeats (spread = max/min - 1 "
              "of the repeats' minima)\n\n",
              opt.timing.min_batch_s * 1e3, opt.timing.rounds, opt.timing.repeats);
}

void print_compiled_vs_interpreter(const std::vector<Flight>& flights) {
  std::printf("\ncompiled vs interpreter, end to end (interpreter time / compiled time, tolerance by tolerance)\n");
  for (const Flight& f : flights) {
    if (std::none_of(f.points.begin(), f.points.end(), [](const Point& p) { return p.method == "tsi-int"; }))
      continue;
    std::printf("%-14s %-22s", f.vehicle.c_str(), f.launch.c_str());
    for (const Point& r : f.points)
      if (r.method == "tsi")
        for (const Point& q : f.points)
          if (q.method == "tsi-int" && q.tol == r.tol) std::printf(" %.2f", q.best_s / r.best_s);
    std::printf("\n");
  }
}

namespace {

// The burn tape in atmosphere section 3, its parameters set.
std::unique_ptr<taylor::Tape<double>> burn_tape(const FlightSetup& setup, TapeShape& shape) {
  const auto& atm = *setup.model.atmosphere;
  const atmosphere::Region& reg = atm.region(3);
  shape.engine_on = true;
  shape.temperature_degree = reg.temperature_K.degree;
  shape.density_degree = reg.ln_density.degree;
  auto tape = record_flight_tape<double>(setup.model, shape);
  std::vector<double> values;
  append_param_values<double>(values, reg, drag_coeffs(setup.model.drag, 2),
                              thrust_coeffs(setup.model.vehicle, setup.burn_command));
  for (int i = 0; i < tape->num_params(); ++i) tape->set_param(i, values[i]);
  return tape;
}

int computed_nodes(const taylor::Tape<double>& tape) {
  int computed = tape.num_vars();
  for (int i = tape.num_vars(); i < tape.size(); ++i)
    if (!tape.constant_series(i)) ++computed;
  return computed;
}

// A state in the middle of section 3 (the per-node figures' point).
State mid_section_state(const FlightSetup& setup) {
  const auto& atm = *setup.model.atmosphere;
  const double h = 0.5 * (atm.lower(3) + atm.upper(3)), r = setup.model.planet.radius_m + h;
  return State{r * 0.6, r * 0.8, 0.0, -900.0, 1000.0, 700.0, 180.0};
}

volatile double g_sink = 0;

}  // namespace

void per_node_figures(const FlightSetup& setup, const Options& opt) {
  TapeShape shape;
  auto tape = burn_tape(setup, shape);
  const int computed = computed_nodes(*tape);
  const State x = mid_section_state(setup);
  std::printf("\nper_sweep: burn tape in section 3 (degrees %d/%d), %d nodes, %d computed per order\n",
              shape.temperature_degree, shape.density_degree, tape->size(), computed);
  const int orders[] = {10, 12, 16, 19};
  std::vector<taylor::compiled::CompiledSeries> cs(4);
  std::vector<taylor::Series<double>> is;
  std::vector<Configuration> configs;
  for (int k = 0; k < 4; ++k) {
    const int p = orders[k];
    if (!cs[k].reset(setup.model, shape, *tape, p)) {
      std::printf("no kernel\n");
      return;
    }
    is.emplace_back(tape.get(), p);
  }
  for (int k = 0; k < 4; ++k) {
    const int p = orders[k];
    configs.push_back({"compiled", [&, k, p] { cs[k].compute(10.0, x.data(), p); g_sink = cs[k].coeffs(0)[p]; }});
    configs.push_back({"interp", [&, k, p] { is[k].compute(10.0, x.data(), p); g_sink = is[k].coeffs(0)[p]; }});
  }
  const ProtocolResult t = timing::run_protocol(configs, opt.timing);
  std::printf("%-6s %12s %12s %14s %14s %8s %8s\n", "order", "compiled_us", "interp_us", "compiled_ns/no",
              "interp_ns/no", "speedup", "spread");
  for (int k = 0; k < 4; ++k) {
    const double tc = t.configs[2 * k].best_s(), ti = t.configs[2 * k + 1].best_s();
    const double per = static_cast<double>(computed) * orders[k];
    std::printf("%-6d %12.3f %12.3f %14.2f %14.2f %8.2f %8.3f\n", orders[k], tc * 1e6, ti * 1e6, tc * 1e9 / per,
                ti * 1e9 / per, ti / tc, t.ratio_spread(2 * k + 1, 2 * k));
  }
}

namespace {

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

bool in_anatomy(const std::string& m) {
  return m == "tsi" || m == "rkf78-loc" || m == "rkf78-kn" || m == "dopri87" || m == "dopri87-kn";
}

}  // namespace

void step_anatomy(const FlightSetup& base, const std::string& vehicle, const char* launch, double tol) {
  static bool header = false;
  if (!header) {
    std::printf("steps ending in each stretch (liftoff: t < 10 s; dense: below 50 km; thin: 50 km to the "
                "table's top; above), event-ended steps; TSI: the steps each limit set (state: the state's "
                "step rule or an end time; drag series; Mach series), and at lift-off the median step / time flown\n");
    std::printf("%-14s %-22s %-10s %7s %8s %8s %8s %8s %7s %6s %6s %6s %8s\n", "vehicle", "launch", "method",
                "steps", "liftoff", "dense", "thin", "above", "events", "state", "drag", "mach", "h/t");
    header = true;
  }
  for (const Method& m : kMethods) {
    if (!in_anatomy(m.name)) continue;
    const FlightSetup s = with_method(base, m, tol);
    StepAnatomy a(s.model.planet.radius_m, s.model.atmosphere ? s.model.atmosphere->top_m() : 0.0);
    const RunResult r = run_flight(s, &a);
    const auto& st = r.flight.stats;
    std::printf("%-14s %-22s %-10s %7ld %8ld %8ld %8ld %8ld %7ld", vehicle.c_str(), launch, m.name, st.steps,
                a.steps[0], a.steps[1], a.steps[2], a.steps[3], st.event_steps);
    if (!std::strcmp(m.name, "tsi"))
      std::printf(" %6ld %6ld %6ld %8.3f", st.steps - st.event_steps - st.drag_limited_steps - st.mach_limited_steps,
                  st.drag_limited_steps, st.mach_limited_steps, median(a.liftoff_ratios));
    std::printf("\n");
  }
}

SweepRate sweep_rate(const Options& opt, const std::string& name) {
  SweepRate out;
  out.name = name;
  // Flights at once in the lanes configuration: four vectors' worth (a
  // group of one kernel and order fills its lanes more often from more
  // flights: 3.5 of 4 lanes from 16, 2.1-2.2 from 4; docs/sweeps.md).
  const int flights = 4 * ensemble::native_lanes();
  study::SweepSpec sp =
      study::parse_sweep_file(std::string(MARSIM_SOURCE_DIR) + "/study/sweeps/" + out.name + ".sweep");
  sp.sets.push_back("integrator.isa=" + opt.isa);  // as marsim-sweep --isa
  sp.set_origins.push_back("--isa");
  const long n = std::min(opt.sweep_cases, study::num_cases(sp));
  AtmosphereCache cache_tsi, cache_rk, cache_alone;
  bool noted = false;  // a failing case is named once, not every round
  auto fly = [&sp, n, &noted](const char* method, AtmosphereCache* cache, int lanes) {
    long i = 0;
    ensemble::run_in_lanes(lanes, [&](std::function<void()>* job) {
      if (i >= n) return false;
      *job = [&, k = i++] {
        study::Case c = study::case_at(sp, k);
        c.method = method;
        const study::CaseRow row = study::run_case(sp, c, nullptr, cache);
        if (!row.ok && !noted) std::printf("note: sweep case %ld (%s) ended by %s\n", k, method, row.ended_by.c_str());
      };
      return true;
    });
    if (!std::strcmp(method, "rkf78")) noted = true;
  };
  // In lanes only where this build has lane kernels for the ISA (else they
  // would fly alone in the fibers: no lanes to measure).
  const bool lanes_here = ensemble::has_lanes(opt.isa);
  std::vector<Configuration> configs = {{"tsi", [&] { fly("tsi", &cache_tsi, flights); }},
                                        {"rkf78", [&] { fly("rkf78", &cache_rk, 1); }},
                                        {"tsi-alone", [&] { fly("tsi", &cache_alone, 1); }}};
  if (!lanes_here) configs[0] = configs[2];
  const ProtocolResult t = timing::run_protocol(configs, opt.timing);
  out.tsi_per_s = static_cast<double>(n) / t.configs[0].best_s();
  out.rkf78_per_s = static_cast<double>(n) / t.configs[1].best_s();
  out.tsi_alone_per_s = static_cast<double>(n) / t.configs[2].best_s();
  out.lanes_gain = t.ratio(2, 0);
  out.lanes_gain_spread = t.ratio_spread(2, 0);
  std::printf("\nsweep %s, its first %ld cases through study::run_case in one thread (the scenario's "
              "tolerance, default rk_knots): ", out.name.c_str(), n);
  if (lanes_here)
    std::printf("tsi in lanes (%d flights at once, %d-wide) %.1f cases/s, lanes against alone %.3f (spread %.3f), ",
                flights, ensemble::native_lanes(), out.tsi_per_s, out.lanes_gain, out.lanes_gain_spread);
  else
    std::printf("(no lane kernels for %s in this build: tsi alone only) ", opt.isa.c_str());
  std::printf("tsi alone %.1f cases/s, rkf78 %.1f cases/s\n", out.tsi_alone_per_s, out.rkf78_per_s);
  // The headline takes the faster TSI: the lanes only where they pay.
  const bool lanes_pay = lanes_here && out.lanes_gain > 1.0;
  out.lanes = lanes_pay ? flights : 1;
  out.ratio = t.ratio(1, lanes_pay ? 0 : 2);
  out.spread = t.ratio_spread(1, lanes_pay ? 0 : 2);
  if (!lanes_pay) out.tsi_per_s = out.tsi_alone_per_s;
  std::printf("tsi (lanes %d) against rkf78: ratio %.3f (spread %.3f)\n", out.lanes, out.ratio, out.spread);
  return out;
}

}  // namespace marsim::bench
