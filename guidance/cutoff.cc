#include "guidance/cutoff.h"

#include <algorithm>
#include <cmath>

#include "sim/rk/stepper.h"

namespace marsim::guidance {

double apoapsis_radius_m(const State& x, double mu) {
  const Vec3<double> r{x[0], x[1], x[2]}, v{x[3], x[4], x[5]};
  const double rn = norm(r);
  const double energy = 0.5 * dot(v, v) - mu / rn;  // specific orbital energy [m^2/s^2]
  if (!(energy < 0)) return HUGE_VAL;
  const Vec3<double> h = cross(r, v);
  const double a = -mu / (2 * energy);
  const double e = std::sqrt(std::max(0.0, 1.0 + 2.0 * energy * dot(h, h) / (mu * mu)));
  return a * (1 + e);
}

namespace {

State derivative(const CutoffModel& m, double t, const State& x) {
  State d{};
  flight_rhs(m.vacuum, m.cmd, t, x.data(), d.data());
  for (int i = 0; i < 3; ++i) d[3 + i] += (i == 0 ? m.extra_I.x : i == 1 ? m.extra_I.y : m.extra_I.z);
  return d;
}

using Rk4 = rk::Stepper<kStateSize>;

// One classic RK4 step (sim/rk's stepper with the rk4 tableau) of the
// prediction model.
State rk4_step(Rk4& stepper, const CutoffModel& m, double t, const State& x, double h) {
  auto f = [&](const State& y, State& dydt, double ty) { dydt = derivative(m, ty, y); };
  State y;
  stepper.step(f, t, x, h, y, nullptr);
  return y;
}

}  // namespace

State predict_state(const CutoffModel& m, double t, const State& x, double dt, double h) {
  const int n = std::max(1, static_cast<int>(std::ceil(dt / h)));
  Rk4 stepper(rk::rk4());
  State y = x;
  for (int k = 0; k < n; ++k) y = rk4_step(stepper, m, t + k * dt / n, y, dt / n);
  return y;
}

double predict_apoapsis_cutoff_s(const CutoffModel& m, double t, const State& x, double horizon, double r_target,
                                 double h) {
  const double mu = m.vacuum.planet.mu_m3_s2;
  if (apoapsis_radius_m(x, mu) >= r_target) return t;
  const double mdot = m.cmd.engine_on ? m.cmd.throttle * m.vacuum.vehicle.mass_flow_kg_s() : 0.0;
  if (mdot > 0) horizon = std::min(horizon, (x[6] - m.dry_mass_kg) / mdot);  // the propellant's end
  const int n = std::max(1, static_cast<int>(std::ceil(horizon / h)));
  const double step = horizon / n;
  Rk4 stepper(rk::rk4());
  State y = x;
  for (int k = 0; k < n; ++k) {
    const double t0 = t + k * step;
    const State y1 = rk4_step(stepper, m, t0, y, step);
    if (apoapsis_radius_m(y1, mu) >= r_target) {
      // Inside this step: bisect on the length of one RK4 step from its start.
      double lo = 0, hi = step;
      while (hi - lo > 1e-6) {
        const double mid = 0.5 * (lo + hi);
        (apoapsis_radius_m(rk4_step(stepper, m, t0, y, mid), mu) >= r_target ? hi : lo) = mid;
      }
      return t0 + hi;
    }
    y = y1;
  }
  return -1;
}

}  // namespace marsim::guidance
