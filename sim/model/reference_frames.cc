#include "sim/model/reference_frames.h"

#include <algorithm>
#include <cmath>

namespace marsim {

State launch_state(const LaunchSite& s, const Planet& p, double mass_kg) {
  const double d = s.latitude_deg * kDegToRad, tau = s.longitude_deg * kDegToRad;
  const double g = s.flight_path_deg * kDegToRad, chi = s.heading_deg * kDegToRad;
  const double rad = p.radius_m + s.altitude_km * 1e3;
  const Vec3<double> r{rad * std::cos(d) * std::cos(tau), rad * std::cos(d) * std::sin(tau),
                       rad * std::sin(d)};
  const LocalBasis<double> b = local_basis_at(d, tau);
  const Vec3<double> down = r * (-1.0 / rad);
  const double v = s.ground_speed_m_s;
  const Vec3<double> vg = b.north * (v * std::cos(g) * std::cos(chi)) +
                          b.east * (v * std::cos(g) * std::sin(chi)) + down * (-v * std::sin(g));
  const Vec3<double> omega_x_r{-p.omega_rad_s * r.y, p.omega_rad_s * r.x, 0.0};
  const Vec3<double> v0 = vg + omega_x_r;
  return {r.x, r.y, r.z, v0.x, v0.y, v0.z, mass_kg};
}

Vec3<double> ground_velocity(const State& x, const Planet& p) {
  return {x[3] + p.omega_rad_s * x[1], x[4] - p.omega_rad_s * x[0], x[5]};
}

Derived derive(double t, const State& x, const Planet& p, const atmosphere::Profile* atm) {
  const Vec3<double> r_I{x[0], x[1], x[2]}, v_I{x[3], x[4], x[5]};
  const double rn = norm(r_I);
  const Vec3<double> vg_I = ground_velocity(x, p);
  const double vgn = norm(vg_I);
  Derived d{};
  d.altitude_km = (rn - p.radius_m) * 1e-3;
  d.latitude_deg = std::asin(r_I.z / rn) * kRadToDeg;
  // Rotating frame: (x_R, y_R) = Tz(Omega t)(x, y).
  const double th = p.omega_rad_s * t;
  const double xr = std::cos(th) * r_I.x + std::sin(th) * r_I.y;
  const double yr = -std::sin(th) * r_I.x + std::cos(th) * r_I.y;
  d.longitude_deg = std::atan2(yr, xr) * kRadToDeg;
  d.ground_speed_m_s = vgn;
  d.inertial_speed_m_s = norm(v_I);
  d.flight_path_deg = vgn > 0 ? std::asin(std::clamp(dot(r_I, vg_I) / (rn * vgn), -1.0, 1.0)) * kRadToDeg : 0.0;
  const double lam = std::atan2(r_I.y, r_I.x), del = std::asin(r_I.z / rn);
  const LocalBasis<double> b = local_basis_at(del, lam);
  double chi = std::atan2(dot(vg_I, b.east), dot(vg_I, b.north)) * kRadToDeg;
  if (chi < 0) chi += 360.0;
  d.heading_deg = chi;
  d.radial_speed_m_s = dot(v_I, r_I) / rn;
  const Vec3<double> vh_I = v_I - r_I * (d.radial_speed_m_s / rn);
  d.horizontal_speed_m_s = norm(vh_I);
  if (atm) {
    double temp, rho;
    atm->eval(rn - p.radius_m, temp, rho);
    d.mach = vgn / std::sqrt(atm->gamma * atm->gas_constant_J_kgK * temp);
    d.dynamic_pressure_Pa = 0.5 * rho * vgn * vgn;
  }
  return d;
}

double inclination_deg(const State& x) {
  const Vec3<double> h = cross(Vec3<double>{x[0], x[1], x[2]}, Vec3<double>{x[3], x[4], x[5]});
  return std::acos(std::clamp(h.z / norm(h), -1.0, 1.0)) * kRadToDeg;
}

Kepler kepler(const State& x, const Planet& p) {
  const Vec3<double> r{x[0], x[1], x[2]}, v{x[3], x[4], x[5]};
  const double mu = p.mu_m3_s2, rn = norm(r), vn2 = dot(v, v);
  const Vec3<double> h = cross(r, v);
  const double hn = norm(h);
  const Vec3<double> e_vec = cross(v, h) / mu - r / rn;
  Kepler k{};
  k.e = norm(e_vec);
  const double energy = 0.5 * vn2 - mu / rn;
  k.a_m = -mu / (2.0 * energy);
  k.i_deg = std::acos(std::clamp(h.z / hn, -1.0, 1.0)) * kRadToDeg;
  const Vec3<double> n{-h.y, h.x, 0.0};
  const double nn = norm(n);
  k.raan_deg = nn > 0 ? std::atan2(n.y, n.x) * kRadToDeg : 0.0;
  if (k.raan_deg < 0) k.raan_deg += 360;
  auto angle = [](const Vec3<double>& a, const Vec3<double>& b) {
    return std::acos(std::clamp(dot(a, b) / (norm(a) * norm(b)), -1.0, 1.0)) * kRadToDeg;
  };
  k.argp_deg = (nn > 0 && k.e > 0) ? angle(n, e_vec) : 0.0;
  if (e_vec.z < 0) k.argp_deg = 360 - k.argp_deg;
  k.true_anomaly_deg = k.e > 0 ? angle(e_vec, r) : 0.0;
  if (dot(r, v) < 0) k.true_anomaly_deg = 360 - k.true_anomaly_deg;
  k.periapsis_alt_km = (k.a_m * (1 - k.e) - p.radius_m) * 1e-3;
  k.apoapsis_alt_km = k.e < 1 ? (k.a_m * (1 + k.e) - p.radius_m) * 1e-3 : HUGE_VAL;
  return k;
}

}  // namespace marsim
