// How accurate each integrator's dense output is (docs/trajectory.md, "Dense
// output"): the Woolley ascent (scenarios/mars_woolley.ini) flown by every
// method as the distributed run flies it (frames of 2 s, marsim-solo
// --frames 2), each step's polynomials compared with the float128 TSI
// reference (tolerance 1e-28, its Taylor series evaluated in quad) at the
// step's ends (the knots: the integrated states) and at 15 evenly spaced
// points between them. Prints per method, for the burn and the whole flight
// (up to the reference's end), the largest position error at the knots and
// between them [m] and the most the interpolant adds between a step's knots
// over the larger of their two errors ("excess"), the step count and the RHS
// evaluations (the method's, and the dense output's apart).
//
//   build/bin/dense_accuracy [SCENARIO]
#include <algorithm>
#include <array>
#include <cstdio>
#include <string>
#include <vector>

#include "guidance/fly.h"
#include "marsim/version.h"
#include "sim/flight/sequencer.h"
#include "sim/propagators/methods.h"

namespace marsim {
namespace {

struct QuadStep {
  quad t0, h;
  int order;
  std::vector<quad> c;  // variable-major
};

// The reference's Taylor steps in quad precision.
struct ReferenceSteps : StepObserver<quad> {
  std::vector<QuadStep> steps;
  void on_step(const quad&, const StateT<quad>&) override {}
  void on_taylor_step(const quad& t0, const quad& h, int order, const std::array<const quad*, kStateSize>& c,
                      StepPolynomial) override {
    QuadStep s{t0, h, order, {}};
    for (int i = 0; i < kStateSize; ++i) s.c.insert(s.c.end(), c[i], c[i] + order + 1);
    steps.push_back(std::move(s));
  }
  // The reference position at t: the step that contains it, in quad.
  std::array<quad, 3> position(double t) const {
    auto it = std::upper_bound(steps.begin(), steps.end(), quad(t),
                               [](const quad& v, const QuadStep& s) { return v < s.t0; });
    if (it != steps.begin()) --it;
    const quad tau = quad(t) - it->t0;
    std::array<quad, 3> r;
    for (int i = 0; i < 3; ++i) {
      const quad* c = it->c.data() + i * (it->order + 1);
      quad s = c[it->order];
      for (int j = it->order - 1; j >= 0; --j) s = s * tau + c[j];
      r[i] = s;
    }
    return r;
  }
};

double distance_m(const TaylorStepRecord& s, double tau, const ReferenceSteps& ref) {
  const auto r = ref.position(s.t0_s + tau);
  quad d2 = 0;
  for (int i = 0; i < 3; ++i) {
    const double* c = s.coefficients.data() + i * (s.order + 1);
    double v = c[s.order];
    for (int j = s.order - 1; j >= 0; --j) v = v * tau + c[j];
    d2 += (quad(v) - r[i]) * (quad(v) - r[i]);
  }
  return static_cast<double>(sqrt(d2));
}

// The largest errors at the knots, between them, and the most the
// interpolant adds between a step's knots over the larger of their errors.
struct Errors {
  double knots = 0, between = 0, excess = 0;
  void add(const TaylorStepRecord& s, const ReferenceSteps& ref) {
    const double e0 = distance_m(s, 0.0, ref), e1 = distance_m(s, s.h_s, ref);
    knots = std::max({knots, e0, e1});
    for (int j = 1; j < 16; ++j) {
      const double e = distance_m(s, s.h_s * j / 16, ref);
      between = std::max(between, e);
      excess = std::max(excess, e - std::max(e0, e1));
    }
  }
};

void measure(const FlightSetup& base, const std::string& method, const ReferenceSteps& ref, double t_burnout_s) {
  FlightSetup setup = base;
  setup.scenario.integrator.method = method;
  std::vector<TaylorStepRecord> all;
  const FrameSink sink = [&](double, const State&, const std::vector<TaylorStepRecord>& steps,
                             const std::vector<FlightEvent>&) { all.insert(all.end(), steps.begin(), steps.end()); };
  const RunResult run = guidance::fly_scenario(setup, 2.0, nullptr, &sink);
  const double t_end = static_cast<double>(ref.steps.back().t0 + ref.steps.back().h);
  Errors burn, flight;
  for (const TaylorStepRecord& s : all) {
    if (s.t0_s + s.h_s > t_end) continue;  // past the reference's end (a longer flight)
    flight.add(s, ref);
    if (s.t0_s + s.h_s <= t_burnout_s) burn.add(s, ref);
  }
  const IntegratorStats& st = run.flight.stats;
  std::printf("%-8s %-9s %6zu | %9.2e %9.2e %9.2e | %9.2e %9.2e %9.2e | %6ld %6ld\n", method.c_str(),
              all.empty() ? "-" : all.back().kind.c_str(), all.size(), burn.knots, burn.between, burn.excess,
              flight.knots, flight.between, flight.excess, st.rhs_evals, st.dense_rhs_evals);
}

}  // namespace
}  // namespace marsim

int main(int argc, char** argv) {
  using namespace marsim;
  if (answer_version(argc, argv, "dense_accuracy")) return 0;
  constexpr const char* kUsage =
      "usage: dense_accuracy [SCENARIO.ini]\n"
      "  Every method's dense output (Taylor series, Runge-Kutta Hermite interpolants) against the\n"
      "  float128 TSI reference, in 2 s frames (default: mars_woolley): the largest position error at\n"
      "  the step ends, between them, and what the interpolant adds (docs/trajectory.md).\n"
      "  --help, --version\n";
  if (answer_help(argc, argv, kUsage)) return 0;
  const std::string path = argc > 1 ? argv[1] : std::string(MARSIM_SOURCE_DIR) + "/scenarios/mars_woolley.ini";
  FlightSetup setup;
  try {
    setup = prepare_flight(load_scenario(path, {}));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dense_accuracy: %s\n", e.what());
    return 2;
  }
  ReferenceSteps ref;
  FlightSequencer<quad> fs(setup, reference_spec(1e-28));
  fs.set_observer(&ref);
  fs.advance(HUGE_VAL, unframed_command(setup), nullptr, nullptr, nullptr);
  std::printf("%s: position error against the float128 TSI reference (%zu steps)\n", path.c_str(), ref.steps.size());
  const double t_burnout_s = static_cast<double>(fs.flight_result().burnout.t);
  std::printf("%-8s %-9s %6s | %-29s | %-29s | %6s %6s\n", "", "", "", "  burn (to burn-out) [m]", "  whole flight [m]",
              "RHS", "RHS");
  std::printf("%-8s %-9s %6s | %9s %9s %9s | %9s %9s %9s | %6s %6s\n", "method", "kind", "steps", "knots", "between",
              "excess", "knots", "between", "excess", "method", "dense");
  for (const MethodInfo& m : kMethods) measure(setup, m.name, ref, t_burnout_s);
  return 0;
}
