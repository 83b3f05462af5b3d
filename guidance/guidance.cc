#include "guidance/guidance.h"

#include <cmath>
#include <stdexcept>

#include "guidance/cutoff.h"
#include "sim/model/reference_frames.h"

namespace marsim::guidance {

FrameCommand fixed_command(const Scenario& sc, double t_k, double period_s) {
  FrameCommand c;
  c.thrust.engine_on = t_k < sc.burn.duration_s;
  c.thrust.mode = sc.burn.mode;
  c.thrust.eps_rad = sc.burn.eps_deg * kDegToRad;
  c.thrust.psi_rad = sc.burn.psi_deg * kDegToRad;
  c.thrust.pitch_rad = sc.burn.pitch_deg * kDegToRad;
  c.thrust.azimuth_rad = sc.burn.azimuth_deg * kDegToRad;
  if (c.thrust.engine_on && sc.burn.duration_s < t_k + period_s) c.cutoff_t_s = sc.burn.duration_s;
  return c;
}

Vec3<double> target_plane_normal(const LaunchSite& s, const Planet& p,
                                 const std::optional<double>& inclination_deg) {
  const State x0 = launch_state(s, p, 1.0);
  const Vec3<double> r{x0[0], x0[1], x0[2]};
  const LocalBasis<double> nev = local_basis(r, norm(r));
  const Vec3<double>& up = nev.up;
  const Vec3<double>& east = nev.east;
  const Vec3<double>& north = nev.north;
  if (!inclination_deg) {
    const double chi = s.heading_deg * kDegToRad;
    const Vec3<double> d = north * std::cos(chi) + east * std::sin(chi);
    const Vec3<double> n = cross(up, d);
    return n / norm(n);
  }
  const double cos_lat = std::cos(s.latitude_deg * kDegToRad);
  const double b = std::cos(*inclination_deg * kDegToRad) / cos_lat;
  if (std::abs(b) > 1.0)
    throw ConfigError("[target] inclination_deg: " + std::to_string(*inclination_deg) +
                      " deg cannot be reached from latitude " + std::to_string(s.latitude_deg) + " deg");
  const double a = -std::sqrt(1.0 - b * b);
  return east * a + north * b;
}

Guidance::Guidance(const Scenario& sc) : sc_(sc) {
  const auto& g = sc.guidance;
  if (g.mode != GuidanceMode::kAscent) return;
  config_.k_b_m_s3 = g.k_b_m_s3;
  config_.t_go_initial_s = g.t_go_initial_s;
  config_.vertical_rise_s = g.vertical_rise_s;
  config_.vertical_rise_speed_m_s = g.vertical_rise_speed_m_s;
  config_.law_cutoff = !g.cutoff_apoapsis_km.has_value();
  target_.radius_m = sc.planet.radius_m + g.target_altitude_km * 1e3;
  target_.radial_speed_m_s = g.target_radial_speed_m_s;
  target_.horizontal_speed_m_s = g.target_horizontal_speed_m_s;
  target_.out_of_plane = sc.target.inclination_deg.has_value();
  target_.plane_normal = target_plane_normal(sc.launch, sc.planet, sc.target.inclination_deg);
  // Reachable at all? The ideal speed change of the whole propellant must
  // exceed the orbital speed to be gained.
  const double v_e = kG0_m_s2 * sc.vehicle.isp_s;
  const double dry = sc.vehicle.dry_mass_kg > 0 ? sc.vehicle.dry_mass_kg : 0.0;
  const double dv_max = dry > 0 ? v_e * std::log(sc.vehicle.mass_kg / dry) : HUGE_VAL;
  // The launch site's own inertial speed (the planet's rotation) counts.
  const State x0 = launch_state(sc.launch, sc.planet, sc.vehicle.mass_kg);
  const double v_needed = std::max(0.0, std::hypot(target_.horizontal_speed_m_s, target_.radial_speed_m_s) -
                                            std::sqrt(x0[3] * x0[3] + x0[4] * x0[4] + x0[5] * x0[5]));
  if (dv_max < v_needed)
    throw TargetOutOfReach("[guidance] target: the vehicle's propellant gives at most " +
                      std::to_string(dv_max) + " m/s, the target needs at least " +
                      std::to_string(v_needed) + " m/s");
}

FrameCommand Guidance::command(double t_k, double period_s, const State& x) {
  const auto& g = sc_.guidance;
  if (g.mode == GuidanceMode::kFixed) return fixed_command(sc_, t_k, period_s);
  FrameCommand c;
  if (g.mode == GuidanceMode::kProfile) {
    c = fixed_command(sc_, t_k, period_s);
    const auto& p = g.profile;
    size_t i = 0;
    while (i + 1 < p.size() && p[i + 1].t_s <= t_k) ++i;
    double eps = p[i].elevation_deg, psi = p[i].azimuth_deg;
    if (i + 1 < p.size() && t_k > p[i].t_s) {
      const double f = (t_k - p[i].t_s) / (p[i + 1].t_s - p[i].t_s);
      eps += f * (p[i + 1].elevation_deg - eps);
      psi += f * (p[i + 1].azimuth_deg - psi);
    }
    if (g.profile_mode == ThrustMode::kAttitude) {
      c.thrust.mode = ThrustMode::kAttitude;
      c.thrust.pitch_rad = eps * kDegToRad;
      c.thrust.azimuth_rad = psi * kDegToRad;
    } else {
      c.thrust.mode = ThrustMode::kGimbal;
      c.thrust.eps_rad = eps * kDegToRad;
      c.thrust.psi_rad = psi * kDegToRad;
    }
    return c;
  }
  // Closed loop.
  const double mdot = sc_.vehicle.mass_flow_kg_s();
  const double v_e = kG0_m_s2 * sc_.vehicle.isp_s;
  last_ = ascent_poll(config_, target_, memory_, t_k, period_s, x, mdot, v_e, sc_.planet.mu_m3_s2);
  // Out of reach: a speed to gain beyond the second-order time-to-go form
  // (|v_go| >= v_e), or, in the last poll before the propellant runs out,
  // more burn to go than the cut-off window allows. (Mid-burn t_go
  // estimates run a little long and shrink as the target nears.)
  // (With the apoapsis cut-off the law's time to go only steers: the
  // propellant running out first ends the burn, and the flight says so.)
  const double t_prop = (x[6] - sc_.vehicle.dry_mass_kg) / mdot;
  if (!std::isfinite(last_.t_go_s) ||
      (last_.phase != AscentPhase::kVerticalRise && last_.engine_on &&
       (last_.t_go_s >= 0.5 * x[6] / mdot ||
        (config_.law_cutoff && t_prop < period_s && last_.t_go_s > t_prop + config_.cutoff_window_s)))) {
    failure_ = "the target is out of reach: time to go " + std::to_string(last_.t_go_s) +
               " s, propellant for " + std::to_string(t_prop) + " s (t = " + std::to_string(t_k) + " s)";
    c.thrust.engine_on = false;
    c.target_unreachable = failure_;
    return c;
  }
  c.thrust.engine_on = last_.engine_on && t_k < sc_.burn.duration_s;
  c.thrust.mode = ThrustMode::kAttitude;
  direction_to_attitude(Vec3<double>{x[0], x[1], x[2]}, last_.direction, c.thrust.pitch_rad,
                        c.thrust.azimuth_rad);
  // The vehicle points where it is told, give or take its pointing error.
  c.thrust.pitch_rad += sc_.guidance.pointing_error_pitch_deg * kDegToRad;
  c.thrust.azimuth_rad += sc_.guidance.pointing_error_azimuth_deg * kDegToRad;
  c.cutoff_t_s = last_.cutoff_t_s;
  if (c.thrust.engine_on && sc_.burn.duration_s < t_k + period_s)
    c.cutoff_t_s = c.cutoff_t_s >= 0 ? std::min(c.cutoff_t_s, sc_.burn.duration_s) : sc_.burn.duration_s;
  if (g.cutoff_apoapsis_km && last_.phase != AscentPhase::kVerticalRise) cut_off_on_apoapsis(t_k, period_s, x, c);
  return c;
}

// The apoapsis cut-off: the time in the coming period at which the
// osculating apoapsis reaches the target, from a vacuum flight of the
// period under this command plus the acceleration the last period's
// prediction missed (drag, mostly); the engine off at once when the target
// is already passed. Only flown when the target may fall in this period or
// the next (the law's time to go within three periods, or the apoapsis
// growing that fast).
void Guidance::cut_off_on_apoapsis(double t_k, double period_s, const State& x, FrameCommand& c) {
  const double r_target = sc_.planet.radius_m + *sc_.guidance.cutoff_apoapsis_km * 1e3;
  CutoffModel m;
  m.vacuum.planet = sc_.planet;
  m.vacuum.vehicle = sc_.vehicle;
  m.dry_mass_kg = sc_.vehicle.dry_mass_kg;
  constexpr double kStep_s = 0.1;  // RK4 over 2 s: the apoapsis to metres (guidance_test)
  const double mu = sc_.planet.mu_m3_s2;
  const double ra = apoapsis_radius_m(x, mu);
  const LastPoll last = poll_;
  poll_ = {true, t_k, x, c.thrust};
  if (!c.thrust.engine_on) return;
  if (ra >= r_target) {
    c.thrust.engine_on = false;
    return;
  }
  const double ra_last = last.valid ? apoapsis_radius_m(last.x, mu) : ra;
  if (!(last_.t_go_s < 3 * period_s || ra + 3 * (ra - ra_last) >= r_target)) return;
  if (last.valid && last.thrust.engine_on && t_k > last.t_s) {
    m.cmd = last.thrust;
    const double dt = t_k - last.t_s;
    const State pred = predict_state(m, last.t_s, last.x, dt, kStep_s);
    m.extra_I = Vec3<double>{x[3] - pred[3], x[4] - pred[4], x[5] - pred[5]} / dt;
  }
  m.cmd = c.thrust;
  const double horizon = c.cutoff_t_s >= 0 ? std::min(period_s, c.cutoff_t_s - t_k) : period_s;
  const double t_cut = predict_apoapsis_cutoff_s(m, t_k, x, horizon, r_target, kStep_s);
  if (t_cut >= 0) c.cutoff_t_s = t_cut;
}

}  // namespace marsim::guidance
