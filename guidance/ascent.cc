#include "guidance/ascent.h"

#include <algorithm>
#include <cmath>

namespace marsim::guidance {

const char* to_string(AscentPhase p) {
  switch (p) {
    case AscentPhase::kVerticalRise: return "vertical rise";
    case AscentPhase::kMainBurn: return "main burn";
    case AscentPhase::kNoPositionControl: return "injection (no position control)";
    case AscentPhase::kCutoff: return "cut-off";
    case AscentPhase::kCoast: return "coast";
  }
  return "?";
}

double time_to_go(double v_go, double v_e, double tau) {
  const double q = v_go / v_e;
  return tau * q * (1.0 - 0.5 * q);
}

void linear_steering(double r, double rdot, double r_d, double rdot_d, double t_go, double tau,
                     double b_min, bool position_control, double& A, double& B) {
  const double L = std::log(1.0 - t_go / tau);
  const double d12 = tau + t_go / L;
  const double d21 = t_go - d12;
  const double e = d12 - 0.5 * t_go;
  B = 0.0;
  if (position_control) {
    B = (d21 * (rdot_d - rdot) - (r_d - r - rdot * t_go)) / (t_go * e);
    if (b_min <= 0.0) B = std::clamp(B, b_min, 0.0);
  }
  A = (rdot - rdot_d) / L - B * d12;
}

namespace {

Vec3<double> unit(const Vec3<double>& v) { return v / norm(v); }

// After the cut-off was commanded: the attitude held until the cut-off
// (which may lie beyond the poll that commanded it), then the coast, engine
// off.
AscentCommand after_cutoff(AscentMemory& mem, double t) {
  AscentCommand c;
  if (mem.phase == AscentPhase::kCutoff) {
    c.direction = mem.last_direction;
    if (mem.cutoff_t_s > t) {
      c.phase = mem.phase;
      c.cutoff_t_s = std::isfinite(mem.cutoff_t_s) ? mem.cutoff_t_s : -1;
      return c;
    }
    mem.phase = AscentPhase::kCoast;
  }
  c.engine_on = false;
  c.phase = mem.phase;
  c.direction = mem.last_direction;
  return c;
}

// The vehicle in the target plane's frame (all in I): position r and
// velocity v, radius rn and radial speed rdot along the radial unit u_r;
// the plane's normal n and the in-plane horizontal unit u_h; the
// out-of-plane distance y and speed ydot; the effective gravity g_eff
// (centrifugal less gravitational, radial, m/s^2).
struct PlaneFrame {
  Vec3<double> r, v, u_r, n, u_h;
  double rn, rdot, y, ydot, g_eff;
};

PlaneFrame plane_frame(const Vec3<double>& r, const Vec3<double>& v, double rn, const Vec3<double>& u_r,
                       double rdot, const Vec3<double>& plane_normal, double mu) {
  PlaneFrame f{r, v, u_r, plane_normal, {}, rn, rdot, 0, 0, 0};
  const Vec3<double>& n = f.n;
  f.u_h = unit(cross(n, u_r));
  f.y = dot(r, n);
  f.ydot = dot(v, n);
  const Vec3<double> h = cross(r, v);
  f.g_eff = dot(h, h) / (rn * rn * rn) - mu / (rn * rn);
  return f;
}

// The time to go in s: cfg.iterations of the velocity to go and the time
// it takes (at exhaust speed v_e, tau = m / mdot), from t_go.
double iterate_time_to_go(const AscentConfig& cfg, const AscentTarget& tg, const PlaneFrame& f, double t_go,
                          double v_e, double tau) {
  for (int i = 0; i < cfg.iterations; ++i) {
    const Vec3<double> v_go = f.u_r * (tg.radial_speed_m_s - f.rdot - f.g_eff * t_go) +
                              f.u_h * (tg.horizontal_speed_m_s - dot(f.v, f.u_h)) -
                              f.n * (tg.out_of_plane ? f.ydot : 0.0);
    t_go = time_to_go(norm(v_go), v_e, tau);
  }
  return t_go;
}

// The thrust direction (unit, in I) by linear tangent steering, radial and
// (with an out-of-plane target) lateral, evaluated at the middle of the
// poll period; the radial law's A and B into c.
Vec3<double> steering_direction(const AscentConfig& cfg, const AscentTarget& tg, const PlaneFrame& f, double t_go,
                                double tau, double v_e, double period_s, bool position, AscentCommand& c) {
  double A, B;
  linear_steering(f.rn, f.rdot, tg.radius_m, tg.radial_speed_m_s, t_go, tau, -cfg.k_b_m_s3 * tau, position, A, B);
  c.A = A;
  c.B = B;
  // Evaluated at the middle of the poll period.
  const double tm = 0.5 * period_s;
  const double a_t = v_e / tau;
  const double a_tr = (A + B * tm) / (tau - tm) - f.g_eff;
  double radial = a_tr / a_t, lateral = 0.0;
  if (tg.out_of_plane) {
    double Ay, By;
    linear_steering(f.y, f.ydot, 0.0, 0.0, t_go, tau, 1.0, position, Ay, By);
    lateral = ((Ay + By * tm) / (tau - tm)) / a_t;
  }
  radial = std::clamp(radial, -1.0, 1.0);
  lateral = std::clamp(lateral, -std::sqrt(1.0 - radial * radial), std::sqrt(1.0 - radial * radial));
  const double horizontal = std::sqrt(std::max(0.0, 1.0 - radial * radial - lateral * lateral));
  return unit(f.u_r * radial + f.n * lateral + f.u_h * horizontal);
}

}  // namespace

AscentCommand ascent_poll(const AscentConfig& cfg, const AscentTarget& tg, AscentMemory& mem,
                          double t, double period_s, const State& x, double mdot, double v_e,
                          double mu) {
  const Vec3<double> r{x[0], x[1], x[2]}, v{x[3], x[4], x[5]};
  const double rn = norm(r);
  const Vec3<double> u_r = r / rn;
  const double rdot = dot(v, u_r);
  if (!mem.started) {
    mem.started = true;
    mem.t_go_s = cfg.t_go_initial_s;
  }
  if (mem.phase == AscentPhase::kCutoff || mem.phase == AscentPhase::kCoast) return after_cutoff(mem, t);
  AscentCommand c;
  if (mem.phase == AscentPhase::kVerticalRise &&
      !(t >= cfg.vertical_rise_s && rdot > cfg.vertical_rise_speed_m_s)) {
    c.direction = u_r;
    c.phase = mem.phase;
    c.t_go_s = mem.t_go_s;
    mem.last_direction = c.direction;
    return c;
  }
  if (mem.phase == AscentPhase::kVerticalRise) mem.phase = AscentPhase::kMainBurn;

  const PlaneFrame f = plane_frame(r, v, rn, u_r, rdot, tg.plane_normal, mu);
  const double tau = x[6] / mdot;
  const double t_go = iterate_time_to_go(cfg, tg, f, mem.t_go_s, v_e, tau);
  mem.t_go_s = t_go;
  c.t_go_s = t_go;
  if (t_go < cfg.cutoff_window_s) {
    // Cut-off inside this poll; the attitude is held.
    mem.phase = AscentPhase::kCutoff;
    mem.cutoff_t_s = cfg.law_cutoff ? t + t_go : HUGE_VAL;
    c.phase = mem.phase;
    c.cutoff_t_s = cfg.law_cutoff ? t + t_go : -1;
    c.direction = mem.last_direction;
    return c;
  }
  if (t_go < cfg.position_control_off_s) mem.phase = AscentPhase::kNoPositionControl;
  c.direction = steering_direction(cfg, tg, f, t_go, tau, v_e, period_s, mem.phase == AscentPhase::kMainBurn, c);
  c.phase = mem.phase;
  mem.last_direction = c.direction;
  return c;
}

void direction_to_attitude(const Vec3<double>& r, const Vec3<double>& u, double& pitch,
                           double& azimuth) {
  const LocalBasis<double> b = local_basis(r, norm(r));
  pitch = std::asin(std::clamp(dot(u, b.up), -1.0, 1.0));
  azimuth = std::atan2(dot(u, b.east), dot(u, b.north));
}

}  // namespace marsim::guidance
