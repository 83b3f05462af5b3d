#include "progress.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "sim/model/reference_frames.h"

namespace marsim {

Progress::Progress(const std::string& mode, const FlightSetup& setup) : setup_(setup) {
  if (mode != "tty" && mode != "lines" && mode != "none")
    throw std::invalid_argument("--progress " + mode + ": tty, lines or none");
  tty_ = mode == "tty";
  on_ = mode != "none";
  start_ = last_ = Clock::now();
}

// Simulation time left: the burn's rest, then (coasting to apoapsis on an
// ellipse) the Kepler time to apoapsis; < 0: not known.
double Progress::left_sim_s(double t_s, const State& x, FlightPhase phase) const {
  if (phase == FlightPhase::kBurn) return -1;
  if (setup_.scenario.coast.until != CoastUntil::kApoapsis) return -1;
  const Kepler k = kepler(x, setup_.scenario.planet);
  if (!(k.e < 1) || !(k.a_m > 0)) return -1;
  const double nu = k.true_anomaly_deg * kDegToRad;
  const double E = 2 * std::atan(std::sqrt((1 - k.e) / (1 + k.e)) * std::tan(nu / 2));
  const double M = E - k.e * std::sin(E);  // in (-pi, pi)
  const double n = std::sqrt(setup_.scenario.planet.mu_m3_s2 / (k.a_m * k.a_m * k.a_m));
  (void)t_s;
  return (kPi - M) / n;
}

void Progress::frame(double t_s, const State& x, FlightPhase phase) {
  if (!on_) return;
  const auto now = Clock::now();
  if (frames_++ == 0) start_ = last_ = now;  // the pace from the first frame (not the wait for the others)
  const double since_s = std::chrono::duration<double>(now - last_).count();
  if (since_s < (tty_ ? 0.25 : 5.0)) return;
  last_ = now;
  const double wall_s = std::chrono::duration<double>(now - start_).count();
  const Derived d = derive(t_s, x, setup_.scenario.planet, nullptr);
  const double pace = t_s / wall_s;  // simulation seconds per wall second so far
  const double left_s = left_sim_s(t_s, x, phase);
  char left[48] = "?";
  if (left_s >= 0 && pace > 0) std::snprintf(left, sizeof left, "%.0f s", left_s / pace);
  if (phase == FlightPhase::kBurn && pace > 0)  // the burn's rest, then a coast not yet known
    std::snprintf(left, sizeof left, "> %.0f s", std::max(0.0, setup_.burn_end_s - t_s) / pace);
  const char* ph = phase == FlightPhase::kBurn ? "burn" : phase == FlightPhase::kCoast ? "coast" : "ended";
  std::printf("%st = %.1f s  %s  h = %.2f km  v = %.1f m/s  %.1f frames/s  wall left %s%s", tty_ ? "\r" : "",
              t_s, ph, d.altitude_km, d.inertial_speed_m_s, frames_ / wall_s, left, tty_ ? "\033[K" : "\n");
  std::fflush(stdout);
  printed_ = true;
}

void Progress::done() {
  if (tty_ && printed_) std::printf("\n");
  std::fflush(stdout);
}

}  // namespace marsim
