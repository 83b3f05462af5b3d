// TSI's constant-C_D tape (tsi_propagator.h): beyond the knot where C_D's
// flat tail begins (dC_D/dM = 0) the propagator flies a tape with no
// temperature polynomial and no Mach knots. The tape is used only where the
// Mach number, computed here by value at points inside each of its steps,
// is beyond that knot; it moves the end state by less than the tolerance's
// scale and flies no more steps; a table whose flat tail is out of reach
// flies the full tape bit for bit. And a step allocates nothing.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

#include "sim/flight/setup.h"
#include "sim/propagators/tsi_propagator.h"

// Every allocation of the process, counted (the allocation test below).
namespace {
std::atomic<long> g_allocations{0};
}
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace marsim {
namespace {

FlightSetup woolley_60ms() {
  return prepare_flight(load_scenario(std::string(MARSIM_SOURCE_DIR) + "/scenarios/mars_woolley.ini",
                                      {"launch.ground_speed_m_s=60", "launch.flight_path_deg=75"}));
}

double mach_by_value(const FlightModel& fm, const ThrustCommand& cmd, double t, const State& x) {
  State dx;
  return flight_rhs<double>(fm, cmd, t, x.data(), dx.data()).mach;
}

// On every step on the flat tape, the true Mach number at 9 points of the
// step's own polynomial (its ends among them); the least of them.
struct FlatWatch : StepObserver<double> {
  const FlightModel* fm = nullptr;
  const ThrustCommand* cmd = nullptr;
  const TsiPropagator<double>* tsi = nullptr;
  double t0 = 0, h = 0;
  std::array<std::vector<double>, kStateSize> c;
  int order = 0;
  double least_flat_mach = HUGE_VAL;
  double most_mach = 0;
  void on_taylor_step(const double& t, const double& hh, int p, const std::array<const double*, kStateSize>& cc,
                      StepPolynomial) override {
    t0 = t, h = hh, order = p;
    for (int i = 0; i < kStateSize; ++i) c[i].assign(cc[i], cc[i] + p + 1);
  }
  void on_step(const double&, const State&) override {
    for (int j = 0; j <= 8; ++j) {
      State x;
      for (int i = 0; i < kStateSize; ++i) x[i] = taylor::eval_poly(c[i].data(), order, h * j / 8.0);
      const double m = mach_by_value(*fm, *cmd, t0 + h * j / 8.0, x);
      most_mach = std::max(most_mach, m);
      if (tsi->last_step_flat()) least_flat_mach = std::min(least_flat_mach, m);
    }
  }
};

struct Flown {
  State x{};
  IntegratorStats stats;
  double least_flat_mach = HUGE_VAL, most_mach = 0;
};

// The burn, then the coast to apoapsis, at 1e-12.
Flown fly(const FlightModel& fm, const FlightSetup& s, bool flat) {
  TsiOptions o;
  o.tolerance = 1e-12;
  o.flat_drag = flat;
  TsiPropagator<double> tsi(fm, o);
  FlatWatch watch;
  watch.fm = &fm;
  watch.tsi = &tsi;
  StopRequest burn;
  burn.t_end_s = s.burn_end_s;
  watch.cmd = &s.burn_command;
  const Stop<double> b = tsi.propagate(s.burn_command, 0.0, s.x0, burn, &watch);
  const ThrustCommand off;
  watch.cmd = &off;
  StopRequest coast;
  coast.at_apoapsis = true;
  const Stop<double> c = tsi.propagate(off, b.t, b.x, coast, &watch);
  EXPECT_EQ(c.reason, StopReason::kApoapsis);
  return {c.x, tsi.stats(), watch.least_flat_mach, watch.most_mach};
}

TEST(TsiFlatDrag, TheFlatTailStartsWhereTheSlopeEnds) {
  DragTable d;
  EXPECT_EQ(flat_tail_knot(d), DragTable::kKnots - 1);  // the shipped table: Mach 4
  d.cd[4] = d.cd[5];
  EXPECT_EQ(flat_tail_knot(d), 4);  // flat from Mach 2.5
  d.cd = {0.3, 0.3, 0.3, 0.3, 0.3, 0.3};
  EXPECT_EQ(flat_tail_knot(d), 0);
}

TEST(TsiFlatDrag, TheTemperatureBoundIsNeverBelowTheSection) {
  const FlightSetup s = woolley_60ms();
  const atmosphere::Profile& atm = *s.model.atmosphere;
  for (int i = -1; i <= atm.num_sections(); ++i) {
    const double lo = std::max(atm.lower(i), atm.bottom_m()), hi = std::min(atm.upper(i), atm.top_m() + 1e5);
    const double bound = temperature_bound_K(atm.region(i), atm.lower(i), atm.upper(i));
    double t_max = 0;
    for (int k = 0; k <= 100000; ++k) t_max = std::max(t_max, atm.region(i).temperature_K.eval(lo + (hi - lo) * k / 1e5));
    EXPECT_GE(bound, t_max) << "region " << i;
    EXPECT_LT(bound, t_max + 1.0) << "region " << i;  // and tight: within 1 K
  }
}

TEST(TsiFlatDrag, FliesTheFlatTapeOnlyBeyondTheKnotAndMovesTheEndStateLessThanTheTolerance) {
  const FlightSetup s = woolley_60ms();
  const Flown full = fly(s.model, s, false);
  const Flown flat = fly(s.model, s, true);
  EXPECT_EQ(full.stats.flat_drag_steps, 0);
  EXPECT_GT(flat.stats.flat_drag_steps, 10);
  EXPECT_GE(flat.least_flat_mach, s.model.drag.mach[DragTable::kKnots - 1]);
  // The knots the flat tape leaves out are the Mach ones beyond the flat
  // tail's, which this flight never meets again; its section bounds stay
  // (ln rho is only piecewise smooth there). So no more steps or events.
  EXPECT_LE(flat.stats.steps, full.stats.steps);
  EXPECT_LE(flat.stats.event_steps, full.stats.event_steps);
  // Both integrate the same equations to 1e-12; their end states differ by
  // the tolerance's scale (each is about 1e-12 relative from the float128
  // reference, docs/tsi.md), not more.
  double moved = 0;
  for (int i = 0; i < kStateSize; ++i) {
    EXPECT_LE(std::abs(flat.x[i] - full.x[i]), 1e-11 * std::max(1.0, std::abs(full.x[i]))) << "state " << i;
    moved = std::max(moved, std::abs(flat.x[i] - full.x[i]) / std::max(1.0, std::abs(full.x[i])));
  }
  std::printf("steps %ld -> %ld, event steps %ld -> %ld, flat steps %ld, least Mach on the flat tape %.4f, "
              "end state moved %.2e relative\n",
              full.stats.steps, flat.stats.steps, full.stats.event_steps, flat.stats.event_steps,
              flat.stats.flat_drag_steps, flat.least_flat_mach, moved);
}

TEST(TsiFlatDrag, AnEarlierFlatTailIsFlownFlatFromItsOwnKnot) {
  FlightSetup s = woolley_60ms();
  FlightModel fm = s.model;
  fm.drag.cd[4] = fm.drag.cd[5];  // flat from Mach 2.5 (a different vehicle)
  const Flown shipped = fly(s.model, s, true);
  const Flown early = fly(fm, s, true);
  EXPECT_GT(early.stats.flat_drag_steps, shipped.stats.flat_drag_steps);
  EXPECT_GE(early.least_flat_mach, fm.drag.mach[4]);
  EXPECT_LT(early.least_flat_mach, fm.drag.mach[5]);  // some flat steps below Mach 4
  const Flown full = fly(fm, s, false);
  for (int i = 0; i < kStateSize; ++i)
    EXPECT_LE(std::abs(early.x[i] - full.x[i]), 1e-11 * std::max(1.0, std::abs(full.x[i]))) << "state " << i;
}

TEST(TsiFlatDrag, AFlatTailOutOfReachKeepsTheFullTapeBitForBit) {
  FlightSetup s = woolley_60ms();
  FlightModel fm = s.model;
  fm.drag.mach[5] = 40.0;  // a last segment with a slope up to Mach 40
  const Flown with = fly(fm, s, true);
  const Flown without = fly(fm, s, false);
  EXPECT_LT(with.most_mach, 40.0);
  EXPECT_EQ(with.stats.flat_drag_steps, 0);
  EXPECT_EQ(with.stats.steps, without.stats.steps);
  for (int i = 0; i < kStateSize; ++i) EXPECT_EQ(with.x[i], without.x[i]) << "state " << i;
}

TEST(TsiFlatDrag, TheFlatTapesRunCompiled) {
  const FlightSetup s = woolley_60ms();
  const long before = taylor::compiled::CompiledSeries::num_fallbacks();
  const Flown flat = fly(s.model, s, true);
  EXPECT_GT(flat.stats.flat_drag_steps, 0);
  EXPECT_EQ(taylor::compiled::CompiledSeries::num_fallbacks(), before);
}

// After a first flight has recorded its tapes and sized its buffers, a
// second one allocates nothing: not a step, not a regime change.
struct AllocationWatch : StepObserver<double> {
  long steps = 0, allocating_steps = 0, last = 0;
  void on_step(const double&, const State&) override {
    const long now = g_allocations.load();
    if (now != last) ++allocating_steps;
    last = now;
    ++steps;
  }
};

TEST(TsiSteps, AllocateNothingOnceWarm) {
  const FlightSetup s = woolley_60ms();
  TsiOptions o;
  o.tolerance = 1e-12;
  TsiPropagator<double> tsi(s.model, o);
  StopRequest burn;
  burn.t_end_s = s.burn_end_s;
  StopRequest coast;
  coast.at_apoapsis = true;
  const ThrustCommand off;
  auto flight = [&](StepObserver<double>* w) {
    const Stop<double> b = tsi.propagate(s.burn_command, 0.0, s.x0, burn, w);
    tsi.propagate(off, b.t, b.x, coast, w);
  };
  const long cold = g_allocations.load();
  flight(nullptr);
  EXPECT_GT(g_allocations.load(), cold);  // the count sees the first flight's tapes and buffers
  AllocationWatch w;
  const long before = w.last = g_allocations.load();
  flight(&w);
  EXPECT_GT(w.steps, 50);
  EXPECT_EQ(w.allocating_steps, 0);
  EXPECT_EQ(g_allocations.load() - before, 0);
}

}  // namespace
}  // namespace marsim
