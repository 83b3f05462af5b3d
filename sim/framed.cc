#include "sim/framed.h"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "sim/frames.h"
#include "sim/rk_propagator.h"
#include "sim/tsi_propagator.h"

namespace marsim {

class FrameIntegrator::Recorder : public StepObserver<double> {
 public:
  std::vector<TaylorStepRecord>* telemetry = nullptr;
  std::vector<FlightEvent>* events = nullptr;
  StepObserver<double>* forward = nullptr;
  const FlightModel* model = nullptr;
  int* section = nullptr;  // atmosphere region at the last step end
  void on_step(const double& t, const State& x) override {
    if (forward) forward->on_step(t, x);
    if (!model || !model->atmosphere || !section) return;
    // Steps end exactly on section bounds (TSI by its event polynomials,
    // Runge-Kutta by locating them), so a change shows at a step end.
    const double h = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) - model->planet.radius_m;
    const int now = model->atmosphere->index(h);
    if (now != *section && events) {
      char d[96];
      std::snprintf(d, sizeof d, "atmosphere region %d -> %d at %.6f km", *section, now, h * 1e-3);
      events->push_back(FlightEvent{t, "section", d, x});
    }
    *section = now;
  }

  void on_taylor_step(const double& t0, const double& h, int order,
                      const std::array<const double*, kStateSize>& c) override {
    if (!telemetry) return;
    TaylorStepRecord r;
    r.t0_s = t0;
    r.h_s = h;
    r.order = order;
    r.coefficients.reserve(kStateSize * (order + 1));
    for (int i = 0; i < kStateSize; ++i)
      r.coefficients.insert(r.coefficients.end(), c[i], c[i] + order + 1);
    telemetry->push_back(std::move(r));
  }
};

FrameIntegrator::FrameIntegrator(const FlightSetup& setup) : setup_(setup), model_(setup.model) {
  const auto& ig = setup_.scenario.integrator;
  if (ig.method == "tsi") {
    TsiOptions o;
    o.tolerance = ig.tolerance;
    o.order = ig.order;
    o.rule = ig.step_rule;
    o.engine = ig.tsi_compiled ? taylor::Engine::kCompiled : taylor::Engine::kInterpreter;
    main_ = std::make_unique<TsiPropagator<double>>(model_, o);
    if (ig.prephase_s > 0) {
      RkOptions ro;
      ro.tolerance = 1e-15;
      prephase_ = make_rk_propagator("rkf78", model_, ro);
    }
  } else {
    RkOptions ro;
    ro.tolerance = ig.tolerance;
    ro.fixed_step_s = ig.fixed_step_s;
    ro.stop_at_knots = ig.rk_stop_at_knots;
    ro.predict_knots = ig.rk_predict_knots;
    main_ = make_rk_propagator(ig.method, model_, ro);
  }
  x_ = setup_.x0;
  stage_start_mass_ = x_[6];
}

FrameIntegrator::~FrameIntegrator() = default;

// Over the frame the vehicle turns from its attitude to the commanded one
// with constant angular acceleration per axis, reaching it at the frame's
// end: alpha = 2 ((theta_cmd - theta)/dt - omega)/dt (guidance.md, 7).
ThrustCommand FrameIntegrator::turn(const ThrustCommand& cmd, double t_next) {
  if (!setup_.scenario.guidance.attitude_dynamics || cmd.mode != ThrustMode::kAttitude) return cmd;
  if (!has_attitude_) {  // at rest on the pad, pointing as first commanded
    has_attitude_ = true;
    pitch_ = cmd.pitch_rad;
    azimuth_ = cmd.azimuth_rad;
  }
  const double dt = t_next - t_;
  double d_az = cmd.azimuth_rad - azimuth_;
  d_az = std::remainder(d_az, 2 * kPi);  // the short way round
  ThrustCommand c = cmd;
  c.turning = true;
  c.t_ref_s = t_;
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

double FrameIntegrator::stage_end_mass() const {
  const auto& sc = setup_.scenario;
  if (sc.stages.empty()) return sc.vehicle.dry_mass_kg;
  double m = sc.stages[stage_].dry_kg;
  for (size_t j = stage_ + 1; j < sc.stages.size(); ++j) m += sc.stages[j].propellant_kg + sc.stages[j].dry_kg;
  return m;
}

Stop<double> FrameIntegrator::propagate(const ThrustCommand& cmd, double t_end,
                                        const StopRequest& base, Recorder* rec) {
  StopRequest req = base;
  req.t_end_s = t_end;
  const double pre_end = setup_.scenario.integrator.prephase_s;
  if (prephase_ && cmd.engine_on && t_ < pre_end) {
    StopRequest pre = req;
    pre.t_end_s = std::min(t_end, pre_end);
    auto s = prephase_->propagate(cmd, t_, x_, pre, rec);
    t_ = s.t;
    x_ = s.x;
    if (s.reason != StopReason::kTime || t_ >= t_end) return s;
  }
  return main_->propagate(cmd, t_, x_, req, rec);
}

void FrameIntegrator::advance(double t_next, const FrameCommand& cmd,
                              const atmosphere::Profile* atm,
                              std::vector<TaylorStepRecord>* telemetry,
                              std::vector<FlightEvent>* events) {
  if (ended()) return;
  const auto wall0 = std::chrono::steady_clock::now();
  model_.atmosphere = (model_.vehicle.drag && atm) ? atm : setup_.model.atmosphere;
  Recorder rec;
  rec.telemetry = telemetry;
  rec.events = events;
  rec.forward = observer_;
  rec.model = &model_;
  if (model_.atmosphere) {
    if (section_ == kUnknownSection)
      section_ = model_.atmosphere->index(
          std::sqrt(x_[0] * x_[0] + x_[1] * x_[1] + x_[2] * x_[2]) - model_.planet.radius_m);
    rec.section = &section_;
  }
  auto event = [&](const char* kind, const std::string& detail) {
    if (events) events->push_back(FlightEvent{t_, kind, detail, x_});
  };
  const auto& sc = setup_.scenario;
  const ThrustCommand thrust = turn(cmd.thrust, t_next);
  if (t_ == 0.0 && phase_ == FlightPhase::kBurn && !lifted_off_) {
    lifted_off_ = true;
    event("liftoff", cmd.thrust.engine_on ? "engine on" : "engine off");
  }
  while (!ended() && t_ < t_next) {
    if (phase_ == FlightPhase::kBurn) {
      // Cut-off: the command's, the engine off, or propellant exhaustion.
      const double mdot = cmd.thrust.throttle * sc.vehicle.mass_flow_kg_s();
      double cutoff = HUGE_VAL;
      if (!cmd.thrust.engine_on) cutoff = t_;
      if (cmd.cutoff_t_s >= 0) cutoff = std::min(cutoff, cmd.cutoff_t_s);
      const double m_end = stage_end_mass();
      if (mdot > 0) cutoff = std::min(cutoff, t_ + (x_[6] - m_end) / mdot);
      if (cutoff > t_) {
        StopRequest burn;
        const auto s = propagate(thrust, std::min(t_next, cutoff), burn, &rec);
        t_ = s.t;
        x_ = s.x;
        if (s.reason == StopReason::kImpact) {
          result_.burnout = {t_, x_, s.reason};
          result_.coast_end = result_.burnout;
          phase_ = FlightPhase::kEnded;
          event("impact", "the vehicle came down during the burn");
          break;
        }
        if (t_ < cutoff) continue;  // frame end
      }
      const bool exhausted = x_[6] <= m_end + 1e-9 * std::max(1.0, m_end);
      if (!sc.stages.empty()) {
        const double v_e = kG0_m_s2 * sc.vehicle.isp_s;
        StageResult st{v_e * std::log(stage_start_mass_ / x_[6]), t_ - stage_start_t_, t_};
        result_.stages.push_back(st);
        if (exhausted && stage_ + 1 < static_cast<int>(sc.stages.size())) {
          // Separation: the spent stage's dry mass goes.
          x_[6] -= sc.stages[stage_].dry_kg;
          ++stage_;
          stage_start_t_ = t_;
          stage_start_mass_ = x_[6];
          char d[96];
          std::snprintf(d, sizeof d, "stage %d separated, stage %d ignites, mass %.6f kg", stage_, stage_ + 1, x_[6]);
          event("staging", d);
          continue;
        }
      }
      result_.burnout = {t_, x_, StopReason::kTime};
      phase_ = FlightPhase::kCoast;
      char d[96];
      std::snprintf(d, sizeof d, "%s, mass %.6f kg", exhausted ? "propellant exhausted" : "engine cut-off", x_[6]);
      event("cutoff", d);
      event("burnout", d);
    } else {
      ThrustCommand off;
      const StopRequest stop = coast_stop_after(setup_, result_.burnout.t);
      const double t_end = std::min(t_next, stop.t_end_s);
      const auto s = propagate(off, t_end, stop, &rec);
      t_ = s.t;
      x_ = s.x;
      if (s.reason == StopReason::kTime && t_ < stop.t_end_s) continue;
      result_.coast_end = {t_, x_, s.reason};
      result_.circularisation = circularise(setup_, x_);
      phase_ = FlightPhase::kEnded;
      event(to_string(s.reason), "coast end");
      char d[128];
      std::snprintf(d, sizeof d, "dV %.6f m/s, propellant %.6f kg, plane change %.6f deg",
                    result_.circularisation.dv_m_s, result_.circularisation.propellant_kg,
                    result_.circularisation.plane_change_deg);
      event("circularisation", d);
    }
  }
  wall_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
}

RunResult FrameIntegrator::result() const {
  RunResult r;
  r.method = setup_.scenario.integrator.method;
  r.tolerance = setup_.scenario.integrator.tolerance;
  r.flight = result_;
  r.flight.stats = main_->stats();
  if (prephase_) r.flight.stats.add(prephase_->stats());
  r.wall_s = wall_s_;
  return r;
}

RunResult run_framed(const FlightSetup& setup, double period_s, const GuidanceFunction& guidance,
                     StepObserver<double>* observer) {
  FrameIntegrator fi(setup);
  fi.set_observer(observer);
  for (long k = 0; !fi.ended(); ++k) {
    const double t_k = fi.t();
    const FrameCommand cmd = guidance(t_k, period_s, fi.x());
    std::shared_ptr<const atmosphere::Profile> atm;
    if (setup.grid) {
      const Derived d = derive(t_k, fi.x(), setup.scenario.planet, nullptr);
      atm = setup.grid->at(d.latitude_deg, d.longitude_deg).profile;
    }
    fi.advance(frame_time(k + 1, period_s), cmd, atm.get(), nullptr, nullptr);
  }
  return fi.result();
}

}  // namespace marsim
