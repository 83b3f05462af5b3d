// Closed-loop ascent guidance, the Apollo "linear guidance concept"
// (docs/guidance.md): time to go from the rocket equation, radial
// (and out-of-plane) steering with a thrust acceleration linear in time over
// the mass-depleting vehicle, position control dropped near the end, cut-off
// commanded inside the last poll. Pure functions; no LCM.
#pragma once

#include "sim/model/flight_model.h"
#include "sim/model/vec3.h"

namespace marsim::guidance {

struct AscentTarget {
  double radius_m = 0;            // r_D
  double radial_speed_m_s = 0;    // rdot_D
  double horizontal_speed_m_s = 0;  // vh_D
  Vec3<double> plane_normal{0, 0, 1};  // n_D, unit: the target orbit plane
  bool out_of_plane = false;           // 3D: steer y, ydot to zero
};

struct AscentConfig {
  double k_b_m_s3 = 0.3048;       // B limited to [-k_b tau, 0] [m/s^3]
  double vertical_rise_s = 10;    // at least this long straight up
  double vertical_rise_speed_m_s = 12.19;  // and until rdot exceeds this
  double t_go_initial_s = 370;
  double position_control_off_s = 10;  // t_go below: B = 0
  double cutoff_window_s = 4;          // t_go below: cut-off at t + t_go
  // false: in the window the attitude is held and the engine left on; the
  // cut-off is someone else's (the apoapsis cut-off, guidance/cutoff.h).
  bool law_cutoff = true;
  int iterations = 2;                  // of the t_go / v_go pair per poll
};

enum class AscentPhase { kVerticalRise, kMainBurn, kNoPositionControl, kCutoff, kCoast };
const char* to_string(AscentPhase p);

// What the guidance carries from poll to poll.
struct AscentMemory {
  AscentPhase phase = AscentPhase::kVerticalRise;
  double t_go_s = 0;
  Vec3<double> last_direction{0, 0, 0};  // inertial unit thrust direction
  double cutoff_t_s = -1;                // once commanded (+inf: held, law_cutoff off)
  bool started = false;
};

struct AscentCommand {
  bool engine_on = true;
  double cutoff_t_s = -1;     // inside the coming period; < 0 none
  Vec3<double> direction{};   // inertial unit thrust direction
  double t_go_s = 0;
  double A = 0, B = 0;        // radial steering coefficients
  AscentPhase phase = AscentPhase::kVerticalRise;
};

// Time to go from the second-order rocket equation:
// t_go = tau (|v_go|/v_e) (1 - |v_go| / (2 v_e)).
double time_to_go(double v_go, double v_e, double tau);

// Radial steering for a target (r_D, rdot_D) from (r, rdot) in t_go over
// tau: returns A, B of (A + B t)/(tau - t), B limited to [b_min, 0] (no
// limit when b_min > 0) and, with `position_control` off, B = 0.
void linear_steering(double r, double rdot, double r_d, double rdot_d, double t_go, double tau,
                     double b_min, bool position_control, double& A, double& B);

// One guidance poll at time t (the start of a period of `period_s`).
AscentCommand ascent_poll(const AscentConfig& cfg, const AscentTarget& target, AscentMemory& mem,
                          double t, double period_s, const State& x, double mdot_kg_s,
                          double v_e_m_s, double mu_m3_s2);

// An inertial direction as pitch above the local horizontal and azimuth from
// north at position r (the attitude thrust mode of docs/model.md).
void direction_to_attitude(const Vec3<double>& r, const Vec3<double>& u, double& pitch_rad,
                           double& azimuth_rad);

}  // namespace marsim::guidance
