#include "sim/solve.h"

#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <stdexcept>

namespace marsim {

double apoapsis_for_eps(const FlightSetup& base, double eps_deg, RunResult* run) {
  FlightSetup s = base;
  s.scenario.burn.eps_deg = eps_deg;
  s.burn_command.eps_rad = eps_deg * kDegToRad;
  RunResult r = run_flight(s);
  double km;
  if (r.flight.burnout.reason == StopReason::kImpact || r.flight.coast_end.reason == StopReason::kImpact)
    km = -1e9;
  else if (r.flight.coast_end.reason != StopReason::kApoapsis)
    km = 1e9;
  else {
    const auto& x = r.flight.coast_end.x;
    km = (std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) - s.scenario.planet.radius_m) * 1e-3;
  }
  if (run) *run = std::move(r);
  return km;
}

SolveResult solve_eps_for_apoapsis(const FlightSetup& base, double target_km) {
  SolveResult out;
  auto f = [&](double eps) {
    ++out.simulations;
    return apoapsis_for_eps(base, eps) - target_km;
  };
  // Bracket: walk out from the scenario's eps in growing steps.
  const double e0 = base.scenario.burn.eps_deg;
  double a = e0, fa = f(a), b = a, fb = fa;
  double step = 0.01;
  bool found = false;
  for (int i = 0; i < 40 && !found; ++i) {
    for (double dir : {+1.0, -1.0}) {
      const double c = e0 + dir * step;
      if (c < -10 || c > 10) continue;
      const double fc = f(c);
      if ((fc > 0) != (fa > 0)) { b = c; fb = fc; found = true; break; }
    }
    step *= 1.6;
  }
  if (!found)
    throw std::runtime_error("solve: no thrust elevation in [-10, 10] deg brackets apoapsis " +
                             std::to_string(target_km) + " km");
  if (a > b) { std::swap(a, b); std::swap(fa, fb); }
  // The bracket is a sign change; toms748 narrows it to a few ulps of eps.
  std::uintmax_t max_iter = 200;
  auto tol = [](double lo, double hi) { return std::abs(hi - lo) <= 1e-13 * std::max(1.0, std::abs(lo)); };
  auto root = boost::math::tools::toms748_solve(f, a, b, fa, fb, tol, max_iter);
  // Of the two ends, the one nearer the target.
  const double ea = apoapsis_for_eps(base, root.first) - target_km;
  const double eb = apoapsis_for_eps(base, root.second, &out.run) - target_km;
  out.simulations += 2;
  if (std::abs(ea) < std::abs(eb)) {
    out.eps_deg = root.first;
    out.apoapsis_km = apoapsis_for_eps(base, root.first, &out.run);
    ++out.simulations;
  } else {
    out.eps_deg = root.second;
    out.apoapsis_km = eb + target_km;
  }
  return out;
}

}  // namespace marsim
