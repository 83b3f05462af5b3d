#include "sim/flight/solve.h"

#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <stdexcept>

namespace marsim {

double apoapsis_km(const FlightSetup& s, const RunResult& r) {
  if (r.flight.burnout.reason == StopReason::kImpact || r.flight.coast_end.reason == StopReason::kImpact)
    return -1e9;
  if (r.flight.coast_end.reason != StopReason::kApoapsis) return 1e9;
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

SolveResult solve_for_apoapsis(const std::function<RunResult(double)>& fly,
                               const std::function<double(const RunResult&)>& apoapsis, double x0,
                               double step0, double lo, double hi, double target_km) {
  SolveResult out;
  auto f = [&](double x) {
    ++out.simulations;
    return apoapsis(fly(x)) - target_km;
  };
  // Bracket: walk out from x0 in growing steps, both ways.
  double a = x0, fa = f(a), b = a, fb = fa;
  double step = step0;
  bool found = fa == 0.0;
  for (int i = 0; i < 40 && !found; ++i) {
    for (double dir : {+1.0, -1.0}) {
      const double c = x0 + dir * step;
      if (c < lo || c > hi) continue;
      const double fc = f(c);
      if ((fc > 0) != (fa > 0)) { b = c; fb = fc; found = true; break; }
    }
    step *= 1.6;
  }
  if (!found)
    throw std::runtime_error("solve: nothing in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                             "] brackets apoapsis " + std::to_string(target_km) + " km");
  if (a > b) { std::swap(a, b); std::swap(fa, fb); }
  if (a != b) {
    std::uintmax_t max_iter = 200;
    auto tol = [](double l, double h) { return std::abs(h - l) <= 1e-13 * std::max(1.0, std::abs(l)); };
    const auto root = boost::math::tools::toms748_solve(f, a, b, fa, fb, tol, max_iter);
    // Of the two ends, the one nearer the target.
    const double ea = f(root.first), eb = f(root.second);
    a = std::abs(ea) < std::abs(eb) ? root.first : root.second;
  }
  out.value = a;
  out.run = fly(a);
  ++out.simulations;
  out.apoapsis_km = apoapsis(out.run);
  return out;
}

SolveResult solve_eps_for_apoapsis(const FlightSetup& base, double target_km) {
  return solve_for_apoapsis([&](double eps) { return run_flight(with_eps(base, eps)); },
                            [&](const RunResult& r) { return apoapsis_km(base, r); },
                            base.scenario.burn.eps_deg, 0.01, -10.0, 10.0, target_km);
}

}  // namespace marsim
