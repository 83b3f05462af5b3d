#include "sim/flight/sequencer.h"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "sim/model/reference_frames.h"

namespace marsim {
namespace {

template <class S>
State to_double(const StateT<S>& x) {
  State d;
  for (int i = 0; i < kStateSize; ++i) d[i] = static_cast<double>(x[i]);
  return d;
}

template <class S>
double altitude_m(const StateT<S>& x, const FlightModel& m) {
  const double r0 = static_cast<double>(x[0]), r1 = static_cast<double>(x[1]), r2 = static_cast<double>(x[2]);
  return std::sqrt(r0 * r0 + r1 * r1 + r2 * r2) - m.planet.radius_m;
}

}  // namespace

// Forwards every step to the observer; records Taylor steps and section
// crossings when asked.
template <class S>
class FlightSequencer<S>::Recorder : public StepObserver<S> {
 public:
  std::vector<TaylorStepRecord>* telemetry = nullptr;
  std::vector<FlightEvent>* events = nullptr;
  StepObserver<S>* forward = nullptr;
  const FlightModel* model = nullptr;
  int* section = nullptr;  // atmosphere region at the last step end
  void on_step(const S& t, const StateT<S>& x) override {
    if (forward) forward->on_step(t, x);
    if (!model || !model->atmosphere || !section) return;
    // Steps end exactly on section bounds (TSI by its event polynomials,
    // Runge-Kutta by locating them), so a change shows at a step end.
    const double h = altitude_m(x, *model);
    const int now = model->atmosphere->index(h);
    if (now != *section && events) {
      char d[96];
      std::snprintf(d, sizeof d, "atmosphere region %d -> %d at %.6f km", *section, now, h * 1e-3);
      events->push_back(FlightEvent{static_cast<double>(t), "section", d, to_double(x)});
    }
    *section = now;
  }

  void on_taylor_step(const S& t0, const S& h, int order, const std::array<const S*, kStateSize>& c) override {
    if (forward) forward->on_taylor_step(t0, h, order, c);
    if (!telemetry) return;
    TaylorStepRecord r;
    r.t0_s = static_cast<double>(t0);
    r.h_s = static_cast<double>(h);
    r.order = order;
    r.coefficients.reserve(kStateSize * (order + 1));
    for (int i = 0; i < kStateSize; ++i)
      for (int j = 0; j <= order; ++j) r.coefficients.push_back(static_cast<double>(c[i][j]));
    telemetry->push_back(std::move(r));
  }
};

template <class S>
FlightSequencer<S>::FlightSequencer(const FlightSetup& setup)
    : FlightSequencer(setup, setup.scenario.integrator) {}

template <class S>
FlightSequencer<S>::FlightSequencer(const FlightSetup& setup, const IntegratorSpec& spec)
    : setup_(setup), spec_(spec), model_(setup.model) {
  props_ = make_propagators<S>(spec_, model_);
  for (int i = 0; i < kStateSize; ++i) x_[i] = S(setup_.x0[i]);
  stage_start_mass_ = x_[6];
}

template <class S>
FlightSequencer<S>::~FlightSequencer() = default;

// Over the frame the vehicle turns from its attitude to the commanded one
// with constant angular acceleration per axis, reaching it at the frame's
// end: alpha = 2 ((theta_cmd - theta)/dt - omega)/dt (docs/guidance.md).
template <class S>
ThrustCommand FlightSequencer<S>::turn(const ThrustCommand& cmd, double t_next) {
  if (!setup_.scenario.guidance.attitude_dynamics || cmd.mode != ThrustMode::kAttitude) return cmd;
  if (!has_attitude_) {  // at rest on the pad, pointing as first commanded
    has_attitude_ = true;
    pitch_ = cmd.pitch_rad;
    azimuth_ = cmd.azimuth_rad;
  }
  const double t = static_cast<double>(t_);
  const double dt = t_next - t;
  double d_az = cmd.azimuth_rad - azimuth_;
  d_az = std::remainder(d_az, 2 * kPi);  // the short way round
  ThrustCommand c = cmd;
  c.turning = true;
  c.t_ref_s = t;
  c.pitch_rad = pitch_;
  c.pitch_rate = pitch_rate_;
  c.pitch_accel = 2 * ((cmd.pitch_rad - pitch_) / dt - pitch_rate_) / dt;
  c.azimuth_rad = azimuth_;
  c.azimuth_rate = azimuth_rate_;
  c.azimuth_accel = 2 * (d_az / dt - azimuth_rate_) / dt;
  // At the frame's end: the commanded attitude, the rates gained.
  pitch_ = cmd.pitch_rad;
  azimuth_ = azimuth_ + d_az;
  pitch_rate_ += c.pitch_accel * dt;
  azimuth_rate_ += c.azimuth_accel * dt;
  return c;
}

// The mass at which the current stage's propellant is gone.
template <class S>
double FlightSequencer<S>::stage_end_mass() const {
  const auto& sc = setup_.scenario;
  if (sc.stages.empty()) return sc.vehicle.dry_mass_kg;
  double m = sc.stages[stage_].dry_kg;
  for (size_t j = stage_ + 1; j < sc.stages.size(); ++j) m += sc.stages[j].propellant_kg + sc.stages[j].dry_kg;
  return m;
}

template <class S>
Stop<S> FlightSequencer<S>::propagate(const ThrustCommand& cmd, double t_end, const StopRequest& base,
                                      Recorder* rec) {
  StopRequest req = base;
  req.t_end_s = t_end;
  const double pre_end = props_.prephase_s;
  if (props_.prephase && cmd.engine_on && t_ < pre_end) {
    StopRequest pre = req;
    pre.t_end_s = std::min(t_end, pre_end);
    auto s = props_.prephase->propagate(cmd, t_, x_, pre, rec);
    t_ = s.t;
    x_ = s.x;
    if (s.reason != StopReason::kTime || t_ >= t_end) return s;
  }
  return props_.main->propagate(cmd, t_, x_, req, rec);
}

template <class S>
void FlightSequencer<S>::event(std::vector<FlightEvent>* events, const char* kind, const std::string& detail) const {
  if (events) events->push_back(FlightEvent{static_cast<double>(t_), kind, detail, to_double(x_)});
}

template <class S>
void FlightSequencer<S>::advance(double t_next, const FrameCommand& cmd, const atmosphere::Profile* atm,
                                 std::vector<TaylorStepRecord>* telemetry, std::vector<FlightEvent>* events) {
  if (ended()) return;
  const auto wall0 = std::chrono::steady_clock::now();
  model_.atmosphere = (model_.vehicle.drag && atm) ? atm : setup_.model.atmosphere;
  Recorder rec;
  rec.telemetry = telemetry;
  rec.events = events;
  rec.forward = observer_;
  rec.model = &model_;
  if (model_.atmosphere) {
    if (section_ == kUnknownSection) section_ = model_.atmosphere->index(altitude_m(x_, model_));
    rec.section = &section_;
  }
  const auto& sc = setup_.scenario;
  const ThrustCommand thrust = turn(cmd.thrust, t_next);
  if (t_ == S(0) && phase_ == FlightPhase::kBurn && !lifted_off_) {
    lifted_off_ = true;
    event(events, "liftoff", cmd.thrust.engine_on ? "engine on" : "engine off");
  }
  while (!ended() && t_ < S(t_next)) {
    if (phase_ == FlightPhase::kBurn) {
      // Cut-off: the command's, the engine off, or propellant exhaustion.
      const double t = static_cast<double>(t_), m = static_cast<double>(x_[6]);
      const double mdot = cmd.thrust.throttle * sc.vehicle.mass_flow_kg_s();
      double cutoff = HUGE_VAL;
      if (!cmd.thrust.engine_on) cutoff = t;
      if (cmd.cutoff_t_s >= 0) cutoff = std::min(cutoff, cmd.cutoff_t_s);
      const double m_end = stage_end_mass();
      if (mdot > 0) cutoff = std::min(cutoff, t + (m - m_end) / mdot);
      if (cutoff > t) {
        StopRequest burn;
        const auto s = propagate(thrust, std::min(t_next, cutoff), burn, &rec);
        t_ = s.t;
        x_ = s.x;
        if (s.reason == StopReason::kImpact) {
          result_.burnout = {t_, x_, s.reason};
          result_.coast_end = result_.burnout;
          phase_ = FlightPhase::kEnded;
          event(events, "impact", "the vehicle came down during the burn");
          break;
        }
        if (t_ < S(cutoff)) continue;  // frame end
      }
      const double m_now = static_cast<double>(x_[6]);
      const bool exhausted = m_now <= m_end + 1e-9 * std::max(1.0, m_end);
      if (!sc.stages.empty()) {
        const double v_e = kG0_m_s2 * sc.vehicle.isp_s;
        StageResult st{v_e * std::log(static_cast<double>(stage_start_mass_) / m_now),
                       static_cast<double>(t_ - stage_start_t_), static_cast<double>(t_)};
        result_.stages.push_back(st);
        if (exhausted && stage_ + 1 < static_cast<int>(sc.stages.size())) {
          // Separation: the spent stage's dry mass goes.
          x_[6] -= S(sc.stages[stage_].dry_kg);
          ++stage_;
          stage_start_t_ = t_;
          stage_start_mass_ = x_[6];
          char d[96];
          std::snprintf(d, sizeof d, "stage %d separated, stage %d ignites, mass %.6f kg", stage_, stage_ + 1,
                        static_cast<double>(x_[6]));
          event(events, "staging", d);
          continue;
        }
      }
      result_.burnout = {t_, x_, StopReason::kTime};
      phase_ = FlightPhase::kCoast;
      char d[96];
      std::snprintf(d, sizeof d, "%s, mass %.6f kg", exhausted ? "propellant exhausted" : "engine cut-off", m_now);
      event(events, "cutoff", d);
      event(events, "burnout", d);
    } else {
      ThrustCommand off;
      const StopRequest stop = coast_stop_after(setup_, static_cast<double>(result_.burnout.t));
      const double t_end = std::min(t_next, stop.t_end_s);
      const auto s = propagate(off, t_end, stop, &rec);
      t_ = s.t;
      x_ = s.x;
      if (s.reason == StopReason::kTime && t_ < S(stop.t_end_s)) continue;
      result_.coast_end = {t_, x_, s.reason};
      result_.circularisation = circularise(setup_, to_double(x_));
      phase_ = FlightPhase::kEnded;
      event(events, to_string(s.reason), "coast end");
      char d[128];
      std::snprintf(d, sizeof d, "dV %.6f m/s, propellant %.6f kg, plane change %.6f deg",
                    result_.circularisation.dv_m_s, result_.circularisation.propellant_kg,
                    result_.circularisation.plane_change_deg);
      event(events, "circularisation", d);
    }
  }
  wall_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
}

template <class S>
FlightResult<S> FlightSequencer<S>::flight_result() const {
  FlightResult<S> r = result_;
  r.stats = props_.main->stats();
  if (props_.prephase) r.stats.add(props_.prephase->stats());
  return r;
}

template <class S>
RunResult FlightSequencer<S>::result() const {
  if constexpr (std::is_same_v<S, double>) {
    RunResult r;
    r.method = spec_.method;
    r.tolerance = spec_.tolerance;
    r.flight = flight_result();
    r.wall_s = wall_s_;
    return r;
  } else {
    throw std::logic_error("FlightSequencer::result() is for double flights; use flight_result()");
  }
}

template class FlightSequencer<double>;
template class FlightSequencer<quad>;

FrameCommand unframed_command(const FlightSetup& setup) {
  FrameCommand c;
  c.thrust = setup.burn_command;
  c.cutoff_t_s = setup.scenario.burn.duration_s;
  return c;
}

RunResult run_framed(const FlightSetup& setup, double period_s, const GuidanceFunction& guidance,
                     StepObserver<double>* observer) {
  FlightSequencer<double> fs(setup);
  fs.set_observer(observer);
  for (long k = 0; !fs.ended(); ++k) {
    const double t_k = fs.t();
    const FrameCommand cmd = guidance(t_k, period_s, fs.x());
    std::shared_ptr<const atmosphere::Profile> atm;
    if (setup.grid) {
      const Derived d = derive(t_k, fs.x(), setup.scenario.planet, nullptr);
      atm = setup.grid->at(d.latitude_deg, d.longitude_deg).profile;
    }
    fs.advance(frame_time(k + 1, period_s), cmd, atm.get(), nullptr, nullptr);
  }
  return fs.result();
}

}  // namespace marsim
