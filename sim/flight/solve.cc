#include "sim/flight/solve.h"

#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

namespace marsim {

double apoapsis_km(const FlightSetup& s, const RunResult& r) {
  switch (r.flight.ended_by) {
    case EndedBy::kImpact: return -1e9;
    case EndedBy::kApoapsis: break;
    case EndedBy::kPropellantExhausted:  // a guided burn not ended by the guidance: the coast's apoapsis
    case EndedBy::kBurnLimit:
      if (r.flight.coast_end.reason != StopReason::kApoapsis) return std::nan("");
      break;
    case EndedBy::kMaxTime:
    case EndedBy::kAltitude:
    case EndedBy::kTime: return 1e9;  // still rising when the coast ended
    default: return std::nan("");
  }
  const auto& x = r.flight.coast_end.x;
  return (std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) - s.scenario.planet.radius_m) * 1e-3;
}

namespace {

FlightSetup with_eps(const FlightSetup& base, double eps_deg) {
  FlightSetup s = base;
  s.scenario.burn.eps_deg = eps_deg;
  s.burn_command.eps_rad = eps_deg * kDegToRad;
  return s;
}

}  // namespace

double apoapsis_for_eps(const FlightSetup& base, double eps_deg, RunResult* run) {
  const FlightSetup s = with_eps(base, eps_deg);
  RunResult r = run_flight(s);
  const double km = apoapsis_km(s, r);
  if (run) *run = std::move(r);
  return km;
}

namespace {

std::string num(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", x);
  return b;
}

// What the trials did, for the message of a failed solve.
struct TrialLog {
  int n = 0, below = 0, above = 0;
  std::map<std::string, int> ended_by;
  std::string describe() const {
    if (ended_by.size() == 1) {
      const std::string& e = ended_by.begin()->first;
      if (e == "impact") return "every trial impacts (" + std::to_string(n) + " trials)";
      if (e == "apoapsis")
        return std::string("every trial's apoapsis is ") + (below ? "below" : "above") + " the target (" +
               std::to_string(n) + " trials)";
      return "every trial ended by " + e + " (" + std::to_string(n) + " trials)";
    }
    std::string s = "of " + std::to_string(n) + " trials";
    const char* sep = ": ";
    for (const auto& [e, k] : ended_by) {
      s += sep + std::to_string(k) + " ended by " + e;
      sep = ", ";
    }
    return s + "; none on the other side of the target";
  }
};

}  // namespace

SolveResult solve_for_apoapsis(const std::function<RunResult(double)>& fly,
                               const std::function<double(const RunResult&)>& apoapsis, double x0,
                               double step0, double lo, double hi, double target_km, const SolveTrace& trace) {
  SolveResult out;
  TrialLog log;
  auto f = [&](double x) {
    ++out.simulations;
    const RunResult r = fly(x);
    const double apo_km = apoapsis(r);
    if (trace) trace(out.simulations, x, apo_km);
    const double d = apo_km - target_km;
    ++log.n;
    ++log.ended_by[to_string(r.flight.ended_by)];
    (d < 0 ? log.below : log.above) += std::isfinite(d) ? 1 : 0;
    return d;
  };
  // Bracket: walk out from x0 in growing steps, both ways, over trials
  // that say on which side of the target they are.
  double a = x0, fa = f(a), b = a, fb = fa;
  double step = step0;
  bool found = fa == 0.0;
  for (int i = 0; i < 40 && !found; ++i) {
    for (double dir : {+1.0, -1.0}) {
      const double c = x0 + dir * step;
      if (c < lo || c > hi) continue;
      const double fc = f(c);
      if (!std::isfinite(fc)) continue;
      if (!std::isfinite(fa)) { a = c; fa = fc; continue; }
      if ((fc > 0) != (fa > 0)) { b = c; fb = fc; found = true; break; }
    }
    step *= 1.6;
  }
  if (!found)
    throw SolveFailure("no solution in [" + num(lo) + ", " + num(hi) + "] for apoapsis " + num(target_km) +
                       " km: " + log.describe());
  if (a > b) { std::swap(a, b); std::swap(fa, fb); }
  auto g = [&](double x) {
    const double d = f(x);
    if (!std::isfinite(d))
      throw SolveFailure("solve: the trial at " + num(x) + " inside the bracket [" + num(a) + ", " + num(b) +
                         "] has no apoapsis (" + log.describe() + ")");
    return d;
  };
  if (a != b) {
    std::uintmax_t max_iter = 200;
    auto tol = [](double l, double h) { return std::abs(h - l) <= 1e-13 * std::max(1.0, std::abs(l)); };
    const auto root = boost::math::tools::toms748_solve(g, a, b, fa, fb, tol, max_iter);
    // Of the two ends, the one nearer the target.
    const double ea = g(root.first), eb = g(root.second);
    a = std::abs(ea) < std::abs(eb) ? root.first : root.second;
  }
  out.value = a;
  out.run = fly(a);
  ++out.simulations;
  out.apoapsis_km = apoapsis(out.run);
  return out;
}

SolveResult solve_eps_for_apoapsis(const FlightSetup& base, double target_km, const SolveTrace& trace,
                                   const FlySetup& fly) {
  auto trial = [&](double eps) {
    const FlightSetup s = with_eps(base, eps);
    return fly ? fly(s) : run_flight(s);
  };
  return solve_for_apoapsis(trial,
                            [&](const RunResult& r) { return apoapsis_km(base, r); },
                            base.scenario.burn.eps_deg, 0.01, -10.0, 10.0, target_km, trace);
}

}  // namespace marsim
