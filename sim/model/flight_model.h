// The 3DOF point-mass flight model (docs/model.md), written once as a template
// over the scalar type: double and float128 for evaluation, taylor::Expr for
// recording the tape the Taylor integrator expands.
//
// State x = (r_I [m], v_I [m/s], m [kg]) in the inertial Mars-centred frame I.
#pragma once

#include <array>
#include <cmath>

#include "atmosphere/profile.h"
#include "sim/constants/constants.h"
#include "sim/model/drag.h"
#include "sim/model/local_basis.h"
#include "sim/model/vec3.h"

namespace marsim {

inline constexpr int kStateSize = 7;
template <class S>
using StateT = std::array<S, kStateSize>;
using State = StateT<double>;

struct Planet {
  double mu_m3_s2 = kMuMars_m3_s2;
  double radius_m = kRadiusMola_m;
  double omega_rad_s = kOmegaMars_rad_s;
};

struct Vehicle {
  double thrust_N = 0.0;
  double isp_s = 0.0;
  double mass_kg = 0.0;      // lift-off mass
  double dry_mass_kg = 0.0;  // the engine stops when the mass reaches it
  double reference_area_m2 = kAreaMav_m2;
  bool drag = true;

  double mass_flow_kg_s() const { return thrust_N / (kG0_m_s2 * isp_s); }
};

// How the thrust is pointed (docs/model.md, Frames).
enum class ThrustMode {
  kGimbal,    // eps_T, psi_T relative to the trajectory frame B of V_G
  kAttitude,  // pitch above the local horizontal, azimuth from north
};

struct ThrustCommand {
  bool engine_on = false;
  double throttle = 1.0;  // scales thrust and mass flow together
  ThrustMode mode = ThrustMode::kGimbal;
  double eps_rad = 0.0;    // gimbal: thrust elevation (up positive)
  double psi_rad = 0.0;    // gimbal: thrust azimuth (right of velocity positive)
  double pitch_rad = 0.0;  // attitude: above local horizontal
  double azimuth_rad = 0.0;  // attitude: from north, clockwise
  // Attitude dynamics: the vehicle turns with constant angular acceleration,
  // pitch(t) = pitch + r (t - t_ref) + a/2 (t - t_ref)^2, likewise azimuth.
  bool turning = false;
  double t_ref_s = 0.0;
  double pitch_rate = 0.0, pitch_accel = 0.0;      // [rad/s], [rad/s^2]
  double azimuth_rate = 0.0, azimuth_accel = 0.0;  // [rad/s], [rad/s^2]
};

struct FlightModel {
  Planet planet;
  Vehicle vehicle;
  const atmosphere::Profile* atmosphere = nullptr;  // null: vacuum
  DragTable drag;
};

// The pieces of the model that are only piecewise smooth: the atmosphere
// region (-1 below, n above, else section) and the C_D segment in Mach.
struct Regime {
  int atmosphere = 0;
  int drag = 0;
  bool operator==(const Regime& o) const {
    return atmosphere == o.atmosphere && drag == o.drag;
  }
};

// The numbers the equations of motion take from the regime and the command.
// C is double for evaluation, the Taylor recording scalar when they are tape
// parameters (so one tape serves every regime and command of its shape).
template <class C>
struct DragCoeffsT {
  C c0 = C(0), c1 = C(0);  // C_D = c0 + c1 M
};
template <class C>
struct ThrustCoeffsT {
  C thrust_N = C(0);     // throttle x thrust
  C mdot_kg_s = C(0);    // throttle x mass flow
  C u1 = C(0), u2 = C(0), u3 = C(0);  // direction weights, see thrust_coeffs()
  // Turning attitude: pitch = p0 + p1 d + p2 d^2, azimuth likewise, d = t - t_ref.
  C p0 = C(0), p1 = C(0), p2 = C(0), a0 = C(0), a1 = C(0), a2 = C(0), t_ref = C(0);
};

inline DragCoeffsT<double> drag_coeffs(const DragTable& t, int segment) {
  return {t.c0(segment), t.c1(segment)};
}
// Gimbal: u = u1 x_B + u2 y_B - u3 z_B with (cos psi cos eps, sin psi cos
// eps, sin eps); attitude: u = u1 north + u2 east + u3 up with (cos theta
// cos A, cos theta sin A, sin theta).
inline ThrustCoeffsT<double> thrust_coeffs(const Vehicle& v, const ThrustCommand& c) {
  ThrustCoeffsT<double> t;
  if (!c.engine_on) return t;
  t.thrust_N = c.throttle * v.thrust_N;
  t.mdot_kg_s = c.throttle * v.mass_flow_kg_s();
  const double a = c.mode == ThrustMode::kGimbal ? c.eps_rad : c.pitch_rad;
  const double b = c.mode == ThrustMode::kGimbal ? c.psi_rad : c.azimuth_rad;
  t.u1 = std::cos(b) * std::cos(a);
  t.u2 = std::sin(b) * std::cos(a);
  t.u3 = std::sin(a);
  if (c.turning) {
    t.p0 = c.pitch_rad;
    t.p1 = c.pitch_rate;
    t.p2 = 0.5 * c.pitch_accel;
    t.a0 = c.azimuth_rad;
    t.a1 = c.azimuth_rate;
    t.a2 = 0.5 * c.azimuth_accel;
    t.t_ref = c.t_ref_s;
  }
  return t;
}

// Looks the regime up by value (for evaluation at a point).
template <class S>
struct ValueInputs {
  const FlightModel* model;
  ThrustCoeffsT<double> thrust_coeffs;
  Regime chosen{};
  ValueInputs(const FlightModel& fm, const ThrustCommand& cmd)
      : model(&fm), thrust_coeffs(marsim::thrust_coeffs(fm.vehicle, cmd)) {}
  const atmosphere::Region& atmosphere(const S& h_m) {
    chosen.atmosphere = model->atmosphere->index(static_cast<double>(h_m));
    return model->atmosphere->region(chosen.atmosphere);
  }
  DragCoeffsT<double> drag(const S& mach) {
    chosen.drag = model->drag.segment(static_cast<double>(mach));
    return drag_coeffs(model->drag, chosen.drag);
  }
  const ThrustCoeffsT<double>& thrust() const { return thrust_coeffs; }
};

// Quantities whose zeros end steps or phases.
template <class S>
struct Observables {
  S altitude_m;  // |r| - R
  S mach;        // 0 without drag (vacuum or drag off)
  S r_dot_v;     // r . v [m^2/s]: zero at apoapsis and periapsis
  S drag_accel;  // |drag acceleration| [m/s^2]
};

// The terms of flight_rhs, each recorded (for the Taylor tape) in the order
// flight_rhs calls them.
namespace flight_terms {

// Gravity -mu r_I / |r|^3 [m/s^2, in I], from r2 = |r|^2 and r_norm = |r| [m].
template <class S>
Vec3<S> gravity_accel_I(const Planet& p, const Vec3<S>& r_I, const S& r2, const S& r_norm) {
  const S mu_over_r3 = S(p.mu_m3_s2) / (r2 * r_norm);
  return r_I * (-mu_over_r3);
}

// Ground-relative velocity V_G = v_I - Omega x r_I, Omega = (0, 0, w) [m/s, in I].
template <class S>
Vec3<S> ground_velocity_I(const Planet& p, const Vec3<S>& r_I, const Vec3<S>& v_I) {
  const S w(p.omega_rad_s);
  return {v_I.x + w * r_I.y, v_I.y - w * r_I.x, v_I.z};
}

// Drag: adds D/m x_B = -0.5 rho S C_D |V_G| V_G / m to a_I [m/s^2]; sets the
// Mach number and |D/m| in obs (its altitude given).
template <class S, class Inputs>
void add_drag_accel(const FlightModel& fm, Inputs& in, const S& r_norm, const Vec3<S>& vg_I, const S& vg_norm,
                    const S& m, Vec3<S>& a_I, Observables<S>& obs) {
  using std::sqrt;
  const auto& region = in.atmosphere(obs.altitude_m);
  S temp_K, rho;
  region.eval(obs.altitude_m, r_norm, temp_K, rho);
  const S sound = sqrt(S(fm.atmosphere->gamma * fm.atmosphere->gas_constant_J_kgK) * temp_K);
  obs.mach = vg_norm / sound;
  const auto cd_coeffs = in.drag(obs.mach);
  const S cd = S(cd_coeffs.c0) + S(cd_coeffs.c1) * obs.mach;
  // D/m x_B = 0.5 rho S C_D |V_G| V_G / m
  const S k = S(-0.5 * fm.vehicle.reference_area_m2) * rho * cd * vg_norm / m;
  a_I = a_I + vg_I * k;
  obs.drag_accel = -k * vg_norm;
}

// Gimbal-mode thrust direction u_I = u1 x_B + u2 y_B - u3 z_B in the
// trajectory frame B of V_G: x_B = V_G/|V_G|, y_B = (V_G x r_I)/|V_G x r_I|,
// z_B = x_B x y_B.
template <class S, class Coeffs>
Vec3<S> gimbal_direction_I(const Coeffs& th, const Vec3<S>& r_I, const Vec3<S>& vg_I, const S& vg_norm) {
  using std::sqrt;
  const Vec3<S> n_I = cross(vg_I, r_I);
  const S n_norm = sqrt(dot(n_I, n_I));
  const Vec3<S> x_B = vg_I / vg_norm;
  const Vec3<S> y_B = n_I / n_norm;
  const Vec3<S> z_B = cross(x_B, y_B);
  return x_B * S(th.u1) + y_B * S(th.u2) - z_B * S(th.u3);
}

// Attitude-mode thrust direction u_I in north, east, up at the vehicle
// (from r_I): fixed weights, or a turning pitch and azimuth at time t.
template <class S, class Coeffs>
Vec3<S> attitude_direction_I(const ThrustCommand& cmd, const Coeffs& th, const S& t, const Vec3<S>& r_I,
                             const S& r_norm) {
  const LocalBasis<S> nev = local_basis(r_I, r_norm);
  const Vec3<S>& north = nev.north;
  const Vec3<S>& east = nev.east;
  const Vec3<S>& up = nev.up;
  if (cmd.turning) {
    using std::cos;
    using std::sin;
    const S d = t - S(th.t_ref);
    const S pitch = S(th.p0) + d * (S(th.p1) + S(th.p2) * d);
    const S az = S(th.a0) + d * (S(th.a1) + S(th.a2) * d);
    const S cp = cos(pitch);
    return north * (cp * cos(az)) + east * (cp * sin(az)) + up * sin(pitch);
  }
  return north * S(th.u1) + east * S(th.u2) + up * S(th.u3);
}

// Thrust: adds T/m along the commanded direction to a_I [m/s^2]; returns
// dm/dt [kg/s].
template <class S, class Inputs>
S add_thrust_accel(const ThrustCommand& cmd, Inputs& in, const S& t, const Vec3<S>& r_I, const S& r_norm,
                   const Vec3<S>& vg_I, const S& vg_norm, const S& m, Vec3<S>& a_I) {
  const auto& th = in.thrust();
  const S accel = S(th.thrust_N) / m;
  Vec3<S> u_I;
  if (cmd.mode == ThrustMode::kGimbal)
    u_I = gimbal_direction_I(th, r_I, vg_I, vg_norm);
  else
    u_I = attitude_direction_I(cmd, th, t, r_I, r_norm);
  a_I = a_I + u_I * accel;
  return -S(th.mdot_kg_s);
}

}  // namespace flight_terms

// dx/dt for state x at time t. `in` supplies the atmosphere region, the
// C_D segment and the thrust (see ValueInputs); cmd gives the shape only
// (engine on or off, direction mode).
template <class S, class Inputs>
Observables<S> flight_rhs(const FlightModel& fm, const ThrustCommand& cmd, Inputs& in,
                          const S& t, const S* x, S* dxdt) {
  using std::sqrt;
  const Vec3<S> r_I{x[0], x[1], x[2]};
  const Vec3<S> v_I{x[3], x[4], x[5]};
  const S m = x[6];

  const S r2 = dot(r_I, r_I);
  const S r_norm = sqrt(r2);
  Vec3<S> a_I = flight_terms::gravity_accel_I(fm.planet, r_I, r2, r_norm);
  const Vec3<S> vg_I = flight_terms::ground_velocity_I(fm.planet, r_I, v_I);
  const S vg2 = dot(vg_I, vg_I);

  Observables<S> obs{r_norm - S(fm.planet.radius_m), S(0), dot(r_I, v_I), S(0)};
  // The atmosphere acts on the flight only through drag.
  const bool with_drag = fm.atmosphere != nullptr && fm.vehicle.drag;
  const bool need_vg_norm = with_drag || (cmd.engine_on && cmd.mode == ThrustMode::kGimbal);
  S vg_norm(0);
  if (need_vg_norm) vg_norm = sqrt(vg2);
  if (with_drag) flight_terms::add_drag_accel(fm, in, r_norm, vg_I, vg_norm, m, a_I, obs);
  S mdot(0);
  if (cmd.engine_on) mdot = flight_terms::add_thrust_accel(cmd, in, t, r_I, r_norm, vg_I, vg_norm, m, a_I);

  dxdt[0] = v_I.x;
  dxdt[1] = v_I.y;
  dxdt[2] = v_I.z;
  dxdt[3] = a_I.x;
  dxdt[4] = a_I.y;
  dxdt[5] = a_I.z;
  dxdt[6] = mdot;
  return obs;
}

// Convenience: dx/dt at a point, regime chosen by value.
template <class S>
Observables<S> flight_rhs(const FlightModel& fm, const ThrustCommand& cmd, const S& t,
                          const S* x, S* dxdt, Regime* regime = nullptr) {
  ValueInputs<S> in(fm, cmd);
  auto obs = flight_rhs(fm, cmd, in, t, x, dxdt);
  if (regime) *regime = in.chosen;
  return obs;
}

}  // namespace marsim
