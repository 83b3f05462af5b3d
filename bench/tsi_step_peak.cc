// A TSI step against the machine's scalar multiply-add peak: the
// multiply-adds the step's recurrences perform at the order used, over the
// step's measured time x the peak measured here (a calibrated loop of
// independent scalar multiply-adds; no frequency is assumed). The burn and
// the coast of the Woolley 60 m/s ascent at 1e-12, each step counted on
// the tape of the region it starts in.
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "sim/flight/setup.h"
#include "sim/propagators/tsi_propagator.h"
#include "sim/taylor/step_control.h"
#include "tsi_vs_rkf78.h"

namespace marsim::bench {

using timing::Configuration;
using timing::ProtocolResult;

namespace {

// Multiply-adds (a product's term, or a lone multiply) of one node's
// recurrence at order k, as sim/taylor/series.h and the kernels compute
// it; additions and order 0's libm calls are not counted.
long multiply_adds(taylor::Op op, int k) {
  using taylor::Op;
  switch (op) {
    case Op::kMul: return k + 1;
    case Op::kSqr: return k / 2 + 1;
    case Op::kDiv: case Op::kCDiv: case Op::kPDiv: return k + 1;  // the sum, then x 1/b0
    case Op::kSqrt: return k == 0 ? 0 : (k - 1) / 2 + 2;
    case Op::kPow: return k == 0 ? 0 : 2 * k + 2;
    case Op::kExp: return k == 0 ? 0 : 2 * k;                    // j f_j g_(k-j): two a term
    case Op::kLog: return k == 0 ? 0 : 2 * (k - 1) + 1;
    case Op::kSin: case Op::kCos: return k == 0 ? 0 : 2 * k;
    case Op::kMulC: case Op::kMulP: case Op::kDivP: return 1;
    default: return 0;
  }
}

// A sweep set of the tape to order p, plus the state's update (dx/dt's
// coefficients over k + 1, Horner at the step's end: 2 p a variable).
long step_multiply_adds(const taylor::Tape<double>& tape, int p) {
  long n = 0;
  for (int i = tape.num_vars(); i < tape.size(); ++i) {
    if (tape.constant_series(i)) continue;
    for (int k = 0; k <= p; ++k) n += multiply_adds(tape.nodes()[i].op, k);
  }
  return n + 2L * p * tape.num_vars();
}

// The multiply-adds of a flown phase: every step's on the tape of the
// atmosphere region its start lies in (engine as flown), at its order.
class StepCounter : public StepObserver<double> {
 public:
  StepCounter(const FlightModel& model, bool engine_on) : model_(model), engine_on_(engine_on) {}
  void on_step(const double&, const State&) override {}
  void on_taylor_step(const double&, const double&, int order, const std::array<const double*, kStateSize>& c,
                      StepPolynomial) override {
    const auto& atm = *model_.atmosphere;
    const double r_m = std::sqrt(c[0][0] * c[0][0] + c[1][0] * c[1][0] + c[2][0] * c[2][0]);
    const auto& reg = atm.region(atm.index(r_m - atm.radius_m));
    TapeShape shape;
    shape.engine_on = engine_on_;
    shape.temperature_degree = reg.temperature_K.degree;
    shape.density_degree = reg.ln_density.degree;
    shape.uses_inv_r = reg.uses_inv_r;
    const auto key = std::make_tuple(shape.temperature_degree, shape.density_degree, shape.uses_inv_r, order);
    auto it = counts_.find(key);
    if (it == counts_.end())
      it = counts_.emplace(key, step_multiply_adds(*record_flight_tape<double>(model_, shape), order)).first;
    total += it->second;
    ++steps;
  }
  bool wants_polynomials() const override { return true; }
  long total = 0, steps = 0;

 private:
  const FlightModel& model_;
  bool engine_on_;
  std::map<std::tuple<int, int, bool, int>, long> counts_;
};

volatile double g_sink = 0;

// n rounds of 12 independent scalar multiply-adds (two FMA units of
// latency 4 need 8 in flight); the empty asm keeps each accumulator in its
// own register, so the compiler neither vectorises nor drops them.
void multiply_add_loop(long n) {
  double a0 = 1, a1 = 2, a2 = 3, a3 = 4, a4 = 5, a5 = 6, a6 = 7, a7 = 8, a8 = 9, a9 = 10, a10 = 11, a11 = 12;
  const double m = 0.9999999, c = 1e-7;
  for (long i = 0; i < n; ++i) {
    a0 = a0 * m + c; a1 = a1 * m + c; a2 = a2 * m + c; a3 = a3 * m + c;
    a4 = a4 * m + c; a5 = a5 * m + c; a6 = a6 * m + c; a7 = a7 * m + c;
    a8 = a8 * m + c; a9 = a9 * m + c; a10 = a10 * m + c; a11 = a11 * m + c;
    asm volatile("" : "+x"(a0), "+x"(a1), "+x"(a2), "+x"(a3), "+x"(a4), "+x"(a5), "+x"(a6), "+x"(a7), "+x"(a8),
                 "+x"(a9), "+x"(a10), "+x"(a11));
  }
  g_sink = a0 + a1 + a2 + a3 + a4 + a5 + a6 + a7 + a8 + a9 + a10 + a11;
}

// n rounds of 8 dependent integer adds: 8 cycles a round at one add a cycle.
void add_chain_loop(long n) {
  long x = 0;
  for (long i = 0; i < n; ++i)
    asm volatile("add $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\t"
                 "add $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0" : "+r"(x));
  g_sink = static_cast<double>(x);
}

const FlightSetup& sixty_ms_flight(const std::vector<Flight>& flights) {
  for (const Flight& f : flights)
    if (f.launch == "60ms_75deg") return f.base;
  return flights.front().base;
}

}  // namespace

double fma_peak_fraction(const std::vector<Flight>& flights, const Options& opt) {
  const FlightSetup& setup = sixty_ms_flight(flights);
  const double tol = 1e-12;
  TsiOptions o;
  o.tolerance = tol;
  TsiPropagator<double> tsi(setup.model, o);
  StopRequest burn;
  burn.t_end_s = setup.burn_end_s;
  const ThrustCommand off;
  // Counted once, untimed: each phase's steps and multiply-adds.
  StepCounter burn_count(setup.model, true), coast_count(setup.model, false);
  const Stop<double> burnout = tsi.propagate(setup.burn_command, 0.0, setup.x0, burn, &burn_count);
  const StopRequest coast = coast_stop_after(setup, burnout.t);
  tsi.propagate(off, burnout.t, burnout.x, coast, &coast_count);
  const long loop_n = 200000;
  const std::vector<Configuration> configs = {
      {"burn", [&] { tsi.propagate(setup.burn_command, 0.0, setup.x0, burn, nullptr); }},
      {"coast", [&] { tsi.propagate(off, burnout.t, burnout.x, coast, nullptr); }},
      {"multiply-adds", [&] { multiply_add_loop(loop_n); }},
      {"add-chain", [&] { add_chain_loop(loop_n); }}};
  const ProtocolResult t = timing::run_protocol(configs, opt.timing);
  const double peak_per_s = 12.0 * loop_n / t.configs[2].best_s();
  const double hz = 8.0 * loop_n / t.configs[3].best_s();
  std::printf("\nsteps against the machine at tol %.0e (order %d), Woolley 60 m/s; multiply-adds counted node by "
              "node on each step's tape (its start's region) to the step's order, plus the state's update:\n",
              tol, taylor::order_for_tolerance(tol));
  double fraction = 0;
  for (const auto& [name, count, i] : {std::tuple{"burn", &burn_count, 0}, std::tuple{"coast", &coast_count, 1}}) {
    const double step_s = t.configs[i].best_s() / static_cast<double>(count->steps);
    const double mas = static_cast<double>(count->total) / static_cast<double>(count->steps);
    const double f = mas / (step_s * peak_per_s);
    std::printf("  %-5s %3ld steps: %.3f us a step (spread %.3f), %.0f multiply-adds a step, %.1f %% of the peak\n",
                name, count->steps, step_s * 1e6, t.configs[i].spread(), mas, 100.0 * f);
    if (i == 0) fraction = f;
  }
  std::printf("machine: scalar multiply-add peak %.2f G/s measured (12 independent chains), integer add chain "
              "%.2f GHz, so %.2f multiply-adds a cycle; the fraction below is the burn step's\n",
              peak_per_s * 1e-9, hz * 1e-9, peak_per_s / hz);
  return fraction;
}

}  // namespace marsim::bench
