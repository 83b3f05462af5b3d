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

}  // namespace

AscentCommand ascent_poll(const AscentConfig& cfg, const AscentTarget& tg, AscentMemory& mem,
                          double t, double period_s, const State& x, double mdot, double v_e,
                          double mu) {
  const Vec3<double> r{x[0], x[1], x[2]}, v{x[3], x[4], x[5]};
  const double rn = norm(r);
  const Vec3<double> u_r = r / rn;
  const double rdot = dot(v, u_r);
  AscentCommand c;
  if (!mem.started) {
    mem.started = true;
    mem.t_go_s = cfg.t_go_initial_s;
  }
  if (mem.phase == AscentPhase::kCutoff) {
    // The commanded cut-off may lie beyond the poll that commanded it.
    c.direction = mem.last_direction;
    if (mem.cutoff_t_s > t) {
      c.phase = mem.phase;
      c.cutoff_t_s = mem.cutoff_t_s;
      return c;
    }
    mem.phase = AscentPhase::kCoast;
  }
  if (mem.phase == AscentPhase::kCoast) {
    c.engine_on = false;
    c.phase = mem.phase;
    c.direction = mem.last_direction;
    return c;
  }
  if (mem.phase == AscentPhase::kVerticalRise &&
      !(t >= cfg.vertical_rise_s && rdot > cfg.vertical_rise_speed_m_s)) {
    c.direction = u_r;
    c.phase = mem.phase;
    c.t_go_s = mem.t_go_s;
    mem.last_direction = c.direction;
    return c;
  }
  if (mem.phase == AscentPhase::kVerticalRise) mem.phase = AscentPhase::kMainBurn;

  const Vec3<double> n = tg.plane_normal;
  const Vec3<double> u_h = unit(cross(n, u_r));
  const double y = dot(r, n), ydot = dot(v, n);
  const Vec3<double> h = cross(r, v);
  const double g_eff = dot(h, h) / (rn * rn * rn) - mu / (rn * rn);
  const double tau = x[6] / mdot;
  double t_go = mem.t_go_s;
  for (int i = 0; i < cfg.iterations; ++i) {
    const Vec3<double> v_go = u_r * (tg.radial_speed_m_s - rdot - g_eff * t_go) +
                              u_h * (tg.horizontal_speed_m_s - dot(v, u_h)) -
                              n * (tg.out_of_plane ? ydot : 0.0);
    t_go = time_to_go(norm(v_go), v_e, tau);
  }
  mem.t_go_s = t_go;
  c.t_go_s = t_go;
  if (t_go < cfg.cutoff_window_s) {
    // Cut-off inside this poll; the attitude is held.
    mem.phase = AscentPhase::kCutoff;
    mem.cutoff_t_s = t + t_go;
    c.phase = mem.phase;
    c.cutoff_t_s = t + t_go;
    c.direction = mem.last_direction;
    return c;
  }
  if (t_go < cfg.position_control_off_s) mem.phase = AscentPhase::kNoPositionControl;
  const bool position = mem.phase == AscentPhase::kMainBurn;
  double A, B;
  linear_steering(rn, rdot, tg.radius_m, tg.radial_speed_m_s, t_go, tau, -cfg.k_b_m_s3 * tau, position, A, B);
  c.A = A;
  c.B = B;
  // Evaluated at the middle of the poll period.
  const double tm = 0.5 * period_s;
  const double a_t = v_e / tau;
  const double a_tr = (A + B * tm) / (tau - tm) - g_eff;
  double radial = a_tr / a_t, lateral = 0.0;
  if (tg.out_of_plane) {
    double Ay, By;
    linear_steering(y, ydot, 0.0, 0.0, t_go, tau, 1.0, position, Ay, By);
    lateral = ((Ay + By * tm) / (tau - tm)) / a_t;
  }
  radial = std::clamp(radial, -1.0, 1.0);
  lateral = std::clamp(lateral, -std::sqrt(1.0 - radial * radial), std::sqrt(1.0 - radial * radial));
  const double horizontal = std::sqrt(std::max(0.0, 1.0 - radial * radial - lateral * lateral));
  c.direction = unit(u_r * radial + n * lateral + u_h * horizontal);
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
