// TSI against the Runge-Kutta methods (Boost.Odeint's RKF78, Dormand-Prince
// 8(7), RKF56) on full ascents (burn and coast to apoapsis) of both vehicles
// (Woolley, Benito), on the thesis launch (ground speed 1e-5 km/s, FPA 89
// deg) and a 60 m/s, 75 deg launch, and on a vacuum coast
// (scenarios/coast_only.ini, lengthened to 5000 s), tolerances 1e-8 to
// 1e-15 (--quick: 1e-6 to 1e-15, the work-precision figure's): steps,
// evaluations, time, end-state error against the float128 TSI reference.
//
// Timing (bench/timing/timing_protocol.h): the thread's CPU time; every
// configuration warmed once untimed; a flight's configurations (method x
// tolerance) timed round-robin, interleaved, in batches of >= 5 ms; the
// minimum of 9 rounds; the whole repeated 3 times, and the spread over the
// repeats reported.
//
// Methods: tsi (the compiled kernels, Jorba-Zou's order), tsi-int (the
// interpreter), tsi-p10 and tsi-p12 (compiled, fixed orders; these three on
// the first scenario's 60 m/s launch only); rkf78 as Odeint
// users run it (through the kinks, rk_knots = ignore), rkf78-loc (marsim's
// default, rk_knots = stop: a crossed knot located, to the 1e-6 s event
// slack), rkf78-kn (knot-aware: steps cut to end on the predicted knot,
// rk_knots = predict), dopri87 and rkf56 (located), dopri87-kn (knot-aware).
//
// The speed ratios are at matched end-state error: each method's Pareto
// front (a point is dropped when another point of the same method is both
// faster and at least as accurate), the fastest front point that reaches
// the error, only where both methods reach it. "Best RK" is, at each
// error, the fastest of every Runge-Kutta variant above.
//
//   bench/tsi_vs_rkf78 [SCENARIO ...] [--quick]
#include <boost/program_options.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "apps/options/tool_options.h"
#include "marsim/version.h"
#include "sim/flight/run.h"
#include "sim/flight/setup.h"
#include "sim/isa/isa.h"
#include "sim/propagators/compiled/flight_series.h"
#include "tsi_vs_rkf78.h"

namespace marsim::bench {

const Method kMethods[10] = {
    {"tsi", "tsi", "stop", true, 0},          {"tsi-int", "tsi", "stop", false, 0},
    {"tsi-p10", "tsi", "stop", true, 10},     {"tsi-p12", "tsi", "stop", true, 12},
    {"rkf78", "rkf78", "ignore", false, 0},   {"rkf78-loc", "rkf78", "stop", false, 0},
    {"rkf78-kn", "rkf78", "predict", false, 0}, {"dopri87", "dopri87", "stop", false, 0},
    {"dopri87-kn", "dopri87", "predict", false, 0}, {"rkf56", "rkf56", "stop", false, 0}};
const char* const kRkPeers[6] = {"rkf78", "rkf78-loc", "rkf78-kn", "dopri87", "dopri87-kn", "rkf56"};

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

}  // namespace marsim::bench

using namespace marsim;
using namespace marsim::bench;
using timing::Configuration;
using timing::ProtocolResult;

namespace {

Options options_for(bool quick) {
  Options o;
  o.quick = quick;
  if (quick) {
    for (int e = 6; e <= 15; ++e) o.tol_exponents.push_back(e);  // the figure's ten
    o.timing.rounds = 3;
    o.timing.repeats = 2;
    o.timing.min_batch_s = 2e-3;
    o.sweep_cases = 10;
  } else {
    for (int e = 8; e <= 15; ++e) o.tol_exponents.push_back(e);  // 1e-6, 1e-7: errors of 1e-5 and more
  }
  return o;
}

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

// Every method at every tolerance on one flight: errors and counts, then
// the times, all of the flight's configurations under one protocol.
void measure(Flight& f, const std::vector<const Method*>& methods, const Options& opt) {
  const auto ref = run_reference(f.base, 1e-30);
  std::vector<FlightSetup> setups;
  for (const Method* m : methods)
    for (int e : opt.tol_exponents) {
      const FlightSetup s = with_method(f.base, *m, std::pow(10.0, -e));
      const RunResult r = run_flight(s);
      Point p;
      p.method = m->name;
      p.tol = s.scenario.integrator.tolerance;
      p.steps = r.flight.stats.steps;
      p.rhs = r.flight.stats.rhs_evals;
      p.error = rel_error(r.flight, ref);
      f.points.push_back(p);
      setups.push_back(s);
    }
  std::vector<Configuration> configs;
  for (size_t i = 0; i < setups.size(); ++i)
    configs.push_back({f.points[i].method, [&s = setups[i]] { run_flight(s); }});
  const ProtocolResult t = timing::run_protocol(configs, opt.timing);
  for (size_t i = 0; i < f.points.size(); ++i) {
    f.points[i].repeat_s = t.configs[i].repeat_min_s;
    f.points[i].best_s = t.configs[i].best_s();
  }
}

// Eight columns a row: scripts/plots.sh reads them (time 7, error 8).
void print_points(const Flight& f) {
  std::vector<double> spreads;
  for (const Point& p : f.points) {
    std::printf("%-14s %-22s %-10s %8.0e %7ld %9ld %12.1f %12.3e\n", f.vehicle.c_str(), f.launch.c_str(),
                p.method.c_str(), p.tol, p.steps, p.rhs, p.best_s * 1e6, p.error);
    spreads.push_back(timing::spread_of(p.repeat_s));
  }
  std::sort(spreads.begin(), spreads.end());
  std::printf("(%s %s: spread of a point's time over the repeats: median %.3f, max %.3f)\n", f.vehicle.c_str(),
              f.launch.c_str(), spreads[spreads.size() / 2], spreads.back());
  std::fflush(stdout);
}

// A method's Pareto front under time `which` (-1: best over the repeats):
// no other point of the method is both faster and at least as accurate.
std::vector<const Point*> front(const Flight& f, const std::string& method, int which) {
  std::vector<const Point*> all, out;
  for (const Point& p : f.points)
    if (p.method == method) all.push_back(&p);
  for (const Point* p : all) {
    bool dominated = false;
    for (const Point* q : all)
      if (q != p && q->time_s(which) < p->time_s(which) && q->error <= p->error) dominated = true;
    if (!dominated) out.push_back(p);
  }
  std::sort(out.begin(), out.end(), [&](const Point* a, const Point* b) { return a->time_s(which) < b->time_s(which); });
  return out;
}

// The fastest front point of `method` with error <= e [s]; HUGE_VAL if none.
double time_at(const Flight& f, const std::string& method, double e, int which) {
  for (const Point* p : front(f, method, which))
    if (p->error <= e) return p->time_s(which);
  return HUGE_VAL;
}

double best_error(const Flight& f, const std::string& method) {
  double b = HUGE_VAL;
  for (const Point& p : f.points)
    if (p.method == method) b = std::min(b, p.error);
  return b;
}

struct Peer {
  std::string name;
  double time_s = HUGE_VAL;
};

// The fastest Runge-Kutta variant at error e.
Peer best_rk_at(const Flight& f, double e, int which) {
  Peer best;
  for (const char* m : kRkPeers) {
    const double t = time_at(f, m, e, which);
    if (t < best.time_s) best = {m, t};
  }
  return best;
}

double best_rk_error(const Flight& f) {
  double e = HUGE_VAL;
  for (const char* m : kRkPeers) e = std::min(e, best_error(f, m));
  return e;
}

// A speed ratio (peer time / TSI time) with its spread over the repeats.
struct Ratio {
  double value = NAN, spread = NAN;
  std::string peer;
};

template <class PeerTime>
Ratio ratio_over_repeats(const Flight& f, double e, int repeats, const PeerTime& peer_time) {
  Ratio r;
  const double tsi = time_at(f, "tsi", e, -1);
  const Peer best = peer_time(-1);
  if (!std::isfinite(tsi) || !std::isfinite(best.time_s)) return r;
  r.value = best.time_s / tsi;
  r.peer = best.name;
  std::vector<double> per;
  for (int k = 0; k < repeats; ++k) per.push_back(peer_time(k).time_s / time_at(f, "tsi", e, k));
  r.spread = timing::spread_of(per);
  return r;
}

Ratio vs_best_rk(const Flight& f, double e, int repeats) {
  return ratio_over_repeats(f, e, repeats, [&](int k) { return best_rk_at(f, e, k); });
}

Ratio vs_method(const Flight& f, const std::string& m, double e, int repeats) {
  return ratio_over_repeats(f, e, repeats, [&](int k) { return Peer{m, time_at(f, m, e, k)}; });
}

void print_fronts(const std::vector<Flight>& flights) {
  std::printf("\nPareto fronts (best times; time_us:error, fastest first)\n");
  for (const Flight& f : flights)
    for (const Method& m : kMethods) {
      const auto fr = front(f, m.name, -1);
      if (fr.empty()) continue;
      std::printf("%-14s %-22s %-10s", f.vehicle.c_str(), f.launch.c_str(), m.name);
      for (const Point* p : fr) std::printf(" %.1f:%.2e", p->best_s * 1e6, p->error);
      std::printf("\n");
    }
}

void print_ratio_tables(const std::vector<Flight>& flights, int repeats) {
  const double grid[] = {1e-8, 1e-9, 1e-10, 1e-11, 1e-12, 1e-13, 1e-14};
  std::printf("\nspeedup at matched error against the best Runge-Kutta (peer time / tsi time, "
              "spread over the repeats, peer); '-': one of the two does not reach it\n");
  std::printf("%-14s %-22s %8s %-30s\n", "vehicle", "launch", "error", "ratio (spread, peer)");
  for (const Flight& f : flights) {
    const double tight = std::max(best_error(f, "tsi"), best_rk_error(f));
    std::vector<double> es(std::begin(grid), std::end(grid));
    es.push_back(tight);
    for (double e : es) {
      const Ratio r = vs_best_rk(f, e, repeats);
      if (!std::isfinite(r.value)) {
        std::printf("%-14s %-22s %8.1e -\n", f.vehicle.c_str(), f.launch.c_str(), e);
        continue;
      }
      std::printf("%-14s %-22s %8.1e %.3f (%.3f, %s)%s\n", f.vehicle.c_str(), f.launch.c_str(), e, r.value,
                  r.spread, r.peer.c_str(), e == tight ? " tightest" : "");
    }
  }
  std::printf("\nspeedup at matched error against each method (peer time / tsi time)\n");
  std::printf("%-14s %-22s %-10s %9s %9s %9s %11s\n", "vehicle", "launch", "peer", "at_1e-9", "at_1e-12",
              "tightest", "(error)");
  for (const Flight& f : flights)
    for (const Method& m : kMethods) {
      if (!std::strcmp(m.name, "tsi") || best_error(f, m.name) == HUGE_VAL) continue;
      const double tight = std::max(best_error(f, "tsi"), best_error(f, m.name));
      std::printf("%-14s %-22s %-10s %9.3f %9.3f %9.3f %11.3e\n", f.vehicle.c_str(), f.launch.c_str(), m.name,
                  vs_method(f, m.name, 1e-9, repeats).value, vs_method(f, m.name, 1e-12, repeats).value,
                  vs_method(f, m.name, tight, repeats).value, tight);
    }
}

struct Headline {
  Ratio best_rk, dopri, coast;
  double error_best = NAN, error_dopri = NAN, error_coast = NAN;
};

Headline headline(const Flight& main, const Flight& coast, int repeats) {
  Headline h;
  h.error_best = std::max(best_error(main, "tsi"), best_rk_error(main));
  h.best_rk = vs_best_rk(main, h.error_best, repeats);
  h.error_dopri = std::max(best_error(main, "tsi"), best_error(main, "dopri87"));
  h.dopri = vs_method(main, "dopri87", h.error_dopri, repeats);
  h.error_coast = std::max(best_error(coast, "tsi"), best_rk_error(coast));
  h.coast = vs_best_rk(coast, h.error_coast, repeats);
  return h;
}

// [--quick] [SCENARIO.ini ...] through Boost.Program_options (apps/options);
// bad (said, naming it) on an option it does not know or a file it cannot open.
std::vector<std::string> scenario_paths(int argc, char** argv, bool& quick, std::string& isa, bool& bad,
                                        long& sweep_only) {
  namespace po = boost::program_options;
  std::vector<std::string> paths;
  po::options_description opts;
  opts.add_options()("quick", po::bool_switch(&quick))("isa", po::value(&isa))("scenario", po::value(&paths))(
      "sweep-only", po::value(&sweep_only));
  po::positional_options_description pos;
  pos.add("scenario", -1);
  po::variables_map vm;
  bad = marsim::tools::parse_tool_options(argc, argv, 1, "tsi_vs_rkf78", opts, pos, vm) >= 0;
  if (const std::string why = bad ? "" : isa::option_error(isa); !why.empty()) {
    std::fprintf(stderr, "tsi_vs_rkf78: %s\n", why.c_str());
    bad = true;
  }
  for (const std::string& p : paths) {
    if (bad) break;
    if (!std::ifstream(p)) {
      std::fprintf(stderr, "tsi_vs_rkf78: cannot open scenario file %s\n", p.c_str());
      bad = true;
    }
  }
  if (paths.empty())
    for (const char* s : {"mars_woolley.ini", "mars_benito.ini"})
      paths.push_back(std::string(MARSIM_SOURCE_DIR) + "/scenarios/" + s);
  return paths;
}

// Both launches of each scenario, measured and printed.
std::vector<Flight> ascents(const std::vector<std::string>& paths, const Options& opt) {
  struct Launch { const char* name; double speed, fpa; };
  const Launch launches[] = {{"thesis_1e-5kms_89deg", 0.01, 89.0}, {"60ms_75deg", 60.0, 75.0}};
  // Full: the TSI variants (interpreter, fixed orders) on the first
  // scenario's 60 m/s launch only (they compare TSI with itself, and the
  // machine is shared). Quick: the work-precision figure's eight methods
  // (scripts/plots.sh) on every flight, without dopri87-kn and rkf56.
  std::vector<const Method*> all, core;
  for (const Method& m : kMethods) {
    const bool extra_peer = !std::strcmp(m.name, "dopri87-kn") || !std::strcmp(m.name, "rkf56");
    if (!opt.quick || !extra_peer) all.push_back(&m);
    if (opt.quick ? !extra_peer : !std::strcmp(m.name, "tsi") || std::strncmp(m.name, "tsi", 3)) core.push_back(&m);
  }
  std::vector<Flight> flights;
  for (const auto& path : paths)
    for (const auto& l : launches) {
      const Scenario sc = load_scenario(path, {"launch.ground_speed_m_s=" + std::to_string(l.speed),
                                               "launch.flight_path_deg=" + std::to_string(l.fpa),
                                               "integrator.isa=" + opt.isa});
      Flight f{sc.name, l.name, prepare_flight(sc), {}};
      const bool first = flights.size() == 1;  // the first scenario's second launch: 60 m/s
      measure(f, first ? all : core, opt);
      print_points(f);
      flights.push_back(std::move(f));
    }
  return flights;
}

Flight vacuum_coast(const Options& opt) {
  const Scenario sc = load_scenario(std::string(MARSIM_SOURCE_DIR) + "/scenarios/coast_only.ini",
                                    {"coast.until=time_s=5000", "integrator.isa=" + opt.isa});
  Flight f{sc.name, "coast_5000s", prepare_flight(sc), {}};
  std::vector<const Method*> ms;
  for (const Method& m : kMethods)
    if (!std::strcmp(m.name, "tsi") || !std::strcmp(m.name, "rkf78") || !std::strcmp(m.name, "dopri87") ||
        !std::strcmp(m.name, "rkf56"))
      ms.push_back(&m);
  measure(f, ms, opt);
  print_points(f);
  return f;
}

constexpr const char* kUsage =
    "usage: tsi_vs_rkf78 [--quick] [--isa auto|baseline|x86-64-v3|x86-64-v4] [--sweep-only N] [SCENARIO.ini ...]\n"
    "  TSI against the Runge-Kutta methods on each scenario (default: mars_woolley, mars_benito) at\n"
    "  two launches, and on a vacuum coast: steps, evaluations, CPU time (interleaved rounds, minimum,\n"
    "  3 repeats) and error against the float128 reference; --quick: fewer tolerances and rounds;\n"
    "  --isa: the instruction set both sides run in (default auto);\n"
    "  --sweep-only N: only the sweeps' throughput, on each sweep's first N cases.\n"
    "  --help, --version\n";

void print_sweep_line(const SweepRate& s) {
  std::printf("sweep_cases_per_s_tsi_vs_rkf78: %.3f (sweep %s, lanes %d)\n", s.ratio, s.name.c_str(), s.lanes);
}

}  // namespace

int main(int argc, char** argv) {
  if (marsim::answer_version(argc, argv, "tsi_vs_rkf78")) {  // and the instruction set auto picks
    std::puts(isa::version_line().c_str());
    return 0;
  }
  if (marsim::answer_help(argc, argv, kUsage)) return 0;
  bool quick = false, bad = false;
  std::string isa_request = "auto";
  long sweep_only = 0;
  const std::vector<std::string> paths = scenario_paths(argc, argv, quick, isa_request, bad, sweep_only);
  if (bad || sweep_only < 0) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  Options opt = options_for(quick);
  opt.isa = isa::name(isa::resolve(isa_request));
  print_header(opt);
  if (sweep_only > 0) {
    opt.sweep_cases = sweep_only;
    for (const char* name : {"mc_fixed_no_density", "mc_fixed"}) print_sweep_line(sweep_rate(opt, name));
    return 0;
  }
  std::printf("%-14s %-22s %-10s %8s %7s %9s %12s %12s\n", "vehicle", "launch", "method", "tol", "steps",
              "rhs_evals", "cpu_us", "rel_error");
  const long fallbacks0 = taylor::compiled::CompiledSeries::num_fallbacks();
  const std::vector<Flight> flights = ascents(paths, opt);
  const Flight coast = vacuum_coast(opt);
  if (taylor::compiled::CompiledSeries::num_fallbacks() != fallbacks0)
    std::printf("note: some TSI tapes ran on the interpreter (no kernel for their shape)\n");
  std::vector<Flight> all = flights;
  all.push_back(coast);
  print_fronts(all);
  print_ratio_tables(all, opt.timing.repeats);
  // The headline flight: the first vehicle's 60 m/s launch.
  const Flight* main_flight = &flights.front();
  for (const Flight& f : flights)
    if (f.vehicle == flights.front().vehicle && f.launch == "60ms_75deg") main_flight = &f;
  print_compiled_vs_interpreter(flights);
  per_node_figures(main_flight->base, opt);
  std::printf("\nstep anatomy at tol 1e-12\n");
  for (const Flight& f : flights) step_anatomy(f.base, f.vehicle, f.launch.c_str(), 1e-12);
  const SweepRate sweep = sweep_rate(opt, "mc_fixed_no_density");
  const SweepRate sweep_density = sweep_rate(opt, "mc_fixed");  // the density dispersed
  const double fma_fraction = fma_peak_fraction(flights, opt);

  const Headline h = headline(*main_flight, coast, opt.timing.repeats);
  std::printf("\nspread over the %d repeats: best rk %.3f, dopri87 %.3f, coast %.3f, sweep %.3f, sweep %s %.3f\n",
              opt.timing.repeats, h.best_rk.spread, h.dopri.spread, h.coast.spread, sweep.spread,
              sweep_density.name.c_str(), sweep_density.spread);
  std::printf("\ntsi_vs_best_rk_speedup_at_matched_error: %.3f (error %.3e, peer %s)\n", h.best_rk.value,
              h.error_best, h.best_rk.peer.c_str());
  std::printf("tsi_vs_dopri87_speedup_at_matched_error: %.3f (error %.3e)\n", h.dopri.value, h.error_dopri);
  std::printf("tsi_coast_vs_best_rk_speedup_at_matched_error: %.3f (error %.3e)\n", h.coast.value, h.error_coast);
  print_sweep_line(sweep);
  print_sweep_line(sweep_density);
  std::printf("tsi_step_fraction_of_fma_peak: %.3f\n", fma_fraction);
  return 0;
}
