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

// The drag acceleration at x [m/s^2] (for the table coverage: thrust has
// no part in it, so the engine is taken off).
template <class S>
double drag_m_s2(const StateT<S>& x, const FlightModel& m) {
  const State xd = to_double(x);
  State dxdt;
  return flight_rhs(m, ThrustCommand{}, 0.0, xd.data(), dxdt.data()).drag_accel;
}

// Why a flight stops before its plan: thrown from a step by the guard,
// caught by advance().
struct OffPlan {
  EndedBy why;
  std::string detail;
};

const char* const kStateNames[kStateSize] = {"r_I.x", "r_I.y", "r_I.z", "v_I.x", "v_I.y", "v_I.z", "mass"};

std::string at_time(double t) {
  char b[48];
  std::snprintf(b, sizeof b, " at t = %.9g s", t);
  return b;
}

}  // namespace

// Checks every accepted step: the state is finite, the flight advances,
// the step and wall-clock caps hold. Keeps the last good state, where an
// off-plan flight ends.
template <class S>
struct FlightSequencer<S>::Guard {
  static constexpr double kTinyStep_s = 1e-8;
  static constexpr long kStallSteps = 10000;
  long max_steps = 0;
  double max_wall_s = 0;
  long steps = 0, tiny_run = 0;
  S last_t = S(0);
  StateT<S> last_x{};
  std::chrono::steady_clock::time_point wall0;
  double wall_before_s = 0;  // computing time of the earlier frames

  // Before anyone sees the step: a non-finite state never leaves.
  void accept(const S& t, const StateT<S>& x) {
    using std::isfinite;
    for (int i = 0; i < kStateSize; ++i)
      if (!isfinite(x[i]))
        throw OffPlan{EndedBy::kNonFinite, std::string(kStateNames[i]) + " became " +
                                               (x[i] != x[i] ? "NaN" : "infinite") + at_time(static_cast<double>(t))};
    tiny_run = static_cast<double>(t - last_t) < kTinyStep_s ? tiny_run + 1 : 0;
    last_t = t;
    last_x = x;
    ++steps;
  }

  // After the step was recorded: the caps, so the last step recorded is
  // the state the flight ends at.
  void caps(const S& t) {
    if (tiny_run >= kStallSteps) throw OffPlan{EndedBy::kStalled, ""};
    if (steps >= max_steps)
      throw OffPlan{EndedBy::kStepCap, "[integrator] max_steps = " + std::to_string(max_steps) + " reached" +
                                           at_time(static_cast<double>(t))};
    if ((steps & 255) == 0) {
      const double wall = wall_before_s + std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
      if (wall > max_wall_s) {
        char b[96];
        std::snprintf(b, sizeof b, "[integrator] max_wall_s = %g s of computing reached", max_wall_s);
        throw OffPlan{EndedBy::kWallCap, b + at_time(static_cast<double>(t))};
      }
    }
  }
};

// Forwards every step to the observer; records the step polynomials (Taylor
// steps, Runge-Kutta's Hermite interpolants) and section crossings when asked.
template <class S>
class FlightSequencer<S>::Recorder : public StepObserver<S> {
 public:
  std::vector<TaylorStepRecord>* telemetry = nullptr;
  std::vector<FlightEvent>* events = nullptr;
  StepObserver<S>* forward = nullptr;
  const FlightModel* model = nullptr;
  int* section = nullptr;  // atmosphere region at the last step end
  TableCoverage* coverage = nullptr;  // null: no table
  StateT<S> last_x{};  // the last step end (a crossing's start, for its drag)
  const std::string* stop_above_table = nullptr;  // above_table = error: the tables' names
  Guard* guard = nullptr;
  // The step lengths by phase (FlightResult::steps_by_phase), each step by
  // where it starts: the phase flown, and below or above table_top_m.
  std::array<PhaseSteps, kStepPhases>* phase_steps = nullptr;
  const FlightPhase* phase = nullptr;
  double table_top_m = -HUGE_VAL;
  double step_t0_s = 0, step_h0_m = 0;  // the last step end
  void count_step(double t_s, const StateT<S>& x) {
    const StepPhase p = *phase == FlightPhase::kCoast ? StepPhase::kCoast
                        : step_h0_m < table_top_m      ? StepPhase::kBurnInAtmosphere
                                                       : StepPhase::kBurnAboveAtmosphere;
    (*phase_steps)[static_cast<int>(p)].add(t_s - step_t0_s);
    step_t0_s = t_s;
    step_h0_m = altitude_m(x, *model);
  }
  // A TSI flight's Runge-Kutta pre-phase (the first 0.01 s from rest) sends
  // no polynomials: its telemetry stays the Taylor steps' alone, as before.
  bool in_prephase = false;
  bool wants_polynomials() const override {
    return !in_prephase && (telemetry || (forward && forward->wants_polynomials()));
  }
  void on_step(const S& t, const StateT<S>& x) override {
    guard->accept(t, x);
    count_step(static_cast<double>(t), x);
    if (forward) forward->on_step(t, x);
    if (model && model->atmosphere && section) {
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
    if (coverage) above_table(static_cast<double>(t), x);
    guard->caps(t);
  }

  // The step end against the table's top; above it under above_table =
  // error, the flight ends here.
  void above_table(double t_s, const StateT<S>& x) {
    // The drag (one more RHS evaluation) only for a step with a part above
    // the top: below it the flight is in the table and nothing is summed.
    const double h = altitude_m(x, *model);
    if (coverage->crossing_up(h)) coverage->set_start_drag(drag_m_s2(last_x, *model));
    coverage->observe(t_s, h, coverage->needs_drag(h) ? drag_m_s2(x, *model) : 0.0);
    last_x = x;
    if (stop_above_table && coverage->exceeded()) {
      char b[200];
      std::snprintf(b, sizeof b,
                    " ends at %.3f km; the flight rose above it at t = %.3f s ([atmosphere] above_table = error)",
                    coverage->table_top_m * 1e-3, coverage->first_above_t_s);
      throw OffPlan{EndedBy::kAboveTable, "the atmosphere table " + *stop_above_table + b};
    }
  }

  void on_taylor_step(const S& t0, const S& h, int order, const std::array<const S*, kStateSize>& c,
                      StepPolynomial kind) override {
    if (forward) forward->on_taylor_step(t0, h, order, c, kind);
    if (!telemetry) return;
    TaylorStepRecord r;
    r.t0_s = static_cast<double>(t0);
    r.h_s = static_cast<double>(h);
    r.order = order;
    r.kind = to_string(kind);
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
    : setup_(setup), spec_(spec), model_(setup.model), guard_(std::make_unique<Guard>()) {
  // A launch from rest through the air: the drag's |v - omega x r| has no
  // Taylor series at airspeed 0 (its derivatives are infinite there), so a
  // TSI flight starts with the Runge-Kutta pre-phase (RKF78 at 1e-15) for
  // its first 0.01 s (docs/tsi.md). (The float128 reference's airspeed at
  // launch is a rounding residue, not 0.)
  if (std::is_same_v<S, double> && spec_.method == "tsi" && spec_.prephase_s == 0 && setup.model.vehicle.drag && setup.model.atmosphere &&
      setup.scenario.launch.ground_speed_m_s == 0)
    spec_.prephase_s = kLaunchFromRestPrephase_s;
  props_ = make_propagators<S>(spec_, model_);
  for (int i = 0; i < kStateSize; ++i) x_[i] = S(setup_.x0[i]);
  stage_start_mass_ = x_[6];
  guard_->max_steps = spec_.max_steps;
  guard_->max_wall_s = spec_.max_wall_s;
  guard_->last_x = x_;
  tables_ = joined_tables(setup_.scenario.atmosphere.tables);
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
  guard_->last_t = t_;  // staging changes the mass between steps
  guard_->last_x = x_;
  if (props_.prephase && cmd.engine_on && t_ < pre_end) {
    StopRequest pre = req;
    pre.t_end_s = std::min(t_end, pre_end);
    if (rec) rec->in_prephase = true;
    auto s = props_.prephase->propagate(cmd, t_, x_, pre, rec);
    if (rec) rec->in_prephase = false;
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
  if (!cmd.target_unreachable.empty()) {  // the guidance gave up: the frame is not flown
    end_off_plan(EndedBy::kTargetUnreachable, cmd.target_unreachable, events);
    return;
  }
  const auto wall0 = std::chrono::steady_clock::now();
  guard_->wall0 = wall0;
  guard_->wall_before_s = wall_s_;
  model_.atmosphere = (model_.vehicle.drag && atm) ? atm : setup_.model.atmosphere;
  Recorder rec;
  record_into(rec, telemetry, events);
  const ThrustCommand thrust = turn(cmd.thrust, t_next);
  const ThrustCommand off;
  const ThrustCommand* active = &thrust;  // the command being flown, for a failure's diagnosis
  if (t_ == S(0) && phase_ == FlightPhase::kBurn && !lifted_off_ && !lift_off(cmd.thrust, events)) return;
  try {
    while (!ended() && t_ < S(t_next)) {
      if (phase_ == FlightPhase::kBurn) {
        active = &thrust;
        fly_burn(t_next, cmd, thrust, rec, events);
      } else {
        active = &off;
        fly_coast(t_next, off, rec, events);
      }
    }
  } catch (const OffPlan& e) {
    end_off_plan(e.why, e.why == EndedBy::kStalled ? stall_detail(*active) : e.detail, events);
  } catch (const StepFailure& e) {
    end_in_step_failure(e, *active, events);
  }
  wall_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
}

// The frame's recorder: telemetry and events into the caller's lists, every
// step through the guard to the observer, the atmosphere region tracked.
template <class S>
void FlightSequencer<S>::record_into(Recorder& rec, std::vector<TaylorStepRecord>* telemetry,
                                     std::vector<FlightEvent>* events) {
  rec.telemetry = telemetry;
  rec.events = events;
  rec.forward = observer_;
  rec.model = &model_;
  rec.guard = guard_.get();
  rec.phase_steps = &result_.steps_by_phase;
  rec.phase = &phase_;
  // The launch site's table, as for the coverage: solo and the integrator alike.
  if (setup_.model.atmosphere) rec.table_top_m = setup_.model.atmosphere->top_m();
  rec.step_t0_s = static_cast<double>(t_);
  rec.step_h0_m = altitude_m(x_, model_);
  if (model_.atmosphere) {
    if (section_ == kUnknownSection) section_ = model_.atmosphere->index(altitude_m(x_, model_));
    rec.section = &section_;
  }
  // The table the flight is measured against: the setup's (at the launch
  // site; a grid's columns cover one altitude range, or do not blend), so
  // every frame's profile and every process (solo, the integrator) measures
  // the same.
  const atmosphere::Profile* table = setup_.model.vehicle.drag ? setup_.model.atmosphere : nullptr;
  if (table && !coverage_.has_table()) {
    const double h0 = altitude_m(x_, model_);
    coverage_.start(table->top_m(), static_cast<double>(t_), h0);
    if (h0 > table->top_m()) coverage_.set_start_drag(drag_m_s2(x_, model_));  // launched above the table
  }
  if (table) {
    rec.coverage = &coverage_;
    rec.last_x = x_;  // this frame's first step starts here
    if (setup_.scenario.atmosphere.above_table_is_error) rec.stop_above_table = &tables_;
  }
}

// The first frame's start: the lift-off event; false (and the flight ended)
// when the launch state is not finite.
template <class S>
bool FlightSequencer<S>::lift_off(const ThrustCommand& thrust, std::vector<FlightEvent>* events) {
  lifted_off_ = true;
  event(events, "liftoff", thrust.engine_on ? "engine on" : "engine off");
  for (int i = 0; i < kStateSize; ++i) {
    using std::isfinite;
    if (!isfinite(x_[i])) {
      end_off_plan(EndedBy::kNonFinite, std::string("the launch state's ") + kStateNames[i] + " is not finite", events);
      return false;
    }
  }
  return true;
}

// Cut-off time in s: the command's, now with the engine off, or the current
// stage's propellant exhaustion (down to m_end_kg); HUGE_VAL for none.
template <class S>
double FlightSequencer<S>::burn_cutoff_s(const FrameCommand& cmd, double m_end_kg) const {
  const double t = static_cast<double>(t_), m = static_cast<double>(x_[6]);
  const double mdot = cmd.thrust.throttle * setup_.scenario.vehicle.mass_flow_kg_s();
  double cutoff = HUGE_VAL;
  if (!cmd.thrust.engine_on) cutoff = t;
  if (cmd.cutoff_t_s >= 0) cutoff = std::min(cutoff, cmd.cutoff_t_s);
  if (mdot > 0) cutoff = std::min(cutoff, t + (m - m_end_kg) / mdot);
  return cutoff;
}

// Burns to the cut-off or the frame's end, whichever comes first; at the
// cut-off stages (when a stage is spent and another follows) or ends the burn.
template <class S>
void FlightSequencer<S>::fly_burn(double t_next, const FrameCommand& cmd, const ThrustCommand& thrust, Recorder& rec,
                                  std::vector<FlightEvent>* events) {
  const auto& sc = setup_.scenario;
  const double m_end = stage_end_mass();
  const double cutoff = burn_cutoff_s(cmd, m_end);
  if (cutoff > static_cast<double>(t_)) {
    // The ground (docs/model.md, Phases, item 4): the coast's impact level.
    StopRequest burn;
    burn.impact_altitude_m = setup_.coast_stop.impact_altitude_m;
    const auto s = propagate(thrust, std::min(t_next, cutoff), burn, &rec);
    t_ = s.t;
    x_ = s.x;
    if (s.reason == StopReason::kImpact) {
      end_in_burn_impact(burn, events);
      return;
    }
    if (t_ < S(cutoff)) return;  // frame end
  }
  const double m_now = static_cast<double>(x_[6]);
  const bool exhausted = m_now <= m_end + 1e-9 * std::max(1.0, m_end);
  // A guided ascent's burn is the guidance's to end: ended otherwise, the
  // target was beyond the vehicle (coast_end gives the verdict).
  if (sc.guidance.mode == GuidanceMode::kAscent && sc.stages.empty() && (exhausted || t_ >= S(sc.burn.duration_s)))
    burn_failure_ = exhausted ? EndedBy::kPropellantExhausted : EndedBy::kBurnLimit;
  if (!sc.stages.empty()) {
    record_stage(m_now);
    if (exhausted && stage_ + 1 < static_cast<int>(sc.stages.size())) {
      separate_stage(events);
      return;
    }
  }
  result_.burnout = {t_, x_, StopReason::kTime};
  phase_ = FlightPhase::kCoast;
  if (!events) return;  // the description only for a caller that reports it
  char d[96];
  std::snprintf(d, sizeof d, "%s, mass %.6f kg", exhausted ? "propellant exhausted" : "engine cut-off", m_now);
  event(events, "cutoff", d);
  event(events, "burnout", d);
}

// The vehicle came down during the burn (below burn.impact_altitude_m).
template <class S>
void FlightSequencer<S>::end_in_burn_impact(const StopRequest& burn, std::vector<FlightEvent>* events) {
  result_.burnout = {t_, x_, StopReason::kImpact};
  result_.coast_end = result_.burnout;
  result_.ended_by = EndedBy::kImpact;
  result_.ended_in_burn = true;
  char d[96];
  std::snprintf(d, sizeof d, "the vehicle came down during the burn (altitude below %.3f km)",
                burn.impact_altitude_m * 1e-3);
  result_.end_detail = d;
  phase_ = FlightPhase::kEnded;
  event(events, "impact", "the vehicle came down during the burn");
}

// The current stage's delta-v (by the rocket equation, down to m_now_kg)
// and burn time.
template <class S>
void FlightSequencer<S>::record_stage(double m_now_kg) {
  const double v_e = kG0_m_s2 * setup_.scenario.vehicle.isp_s;
  StageResult st{v_e * std::log(static_cast<double>(stage_start_mass_) / m_now_kg),
                 static_cast<double>(t_ - stage_start_t_), static_cast<double>(t_)};
  result_.stages.push_back(st);
}

// Separation: the spent stage's dry mass goes, the next stage ignites.
template <class S>
void FlightSequencer<S>::separate_stage(std::vector<FlightEvent>* events) {
  x_[6] -= S(setup_.scenario.stages[stage_].dry_kg);
  ++stage_;
  result_.stages_separated = stage_;
  stage_start_t_ = t_;
  stage_start_mass_ = x_[6];
  if (!events) return;  // the description only for a caller that reports it
  char d[96];
  std::snprintf(d, sizeof d, "stage %d separated, stage %d ignites, mass %.6f kg", stage_, stage_ + 1,
                static_cast<double>(x_[6]));
  event(events, "staging", d);
}

// Coasts engine off to the coast's stop or the frame's end.
template <class S>
void FlightSequencer<S>::fly_coast(double t_next, const ThrustCommand& off, Recorder& rec,
                                   std::vector<FlightEvent>* events) {
  const StopRequest stop = coast_stop_after(setup_, static_cast<double>(result_.burnout.t));
  // Burn-out below the surface: the downward crossing the impact
  // stop watches for is already behind.
  if (stop.at_impact && altitude_m(x_, model_) <= stop.impact_altitude_m) {
    coast_end(StopReason::kImpact, stop.t_end_s, events);
    return;
  }
  const double t_end = std::min(t_next, stop.t_end_s);
  const auto s = propagate(off, t_end, stop, &rec);
  t_ = s.t;
  x_ = s.x;
  if (s.reason == StopReason::kTime && t_ < S(stop.t_end_s)) return;
  coast_end(s.reason, stop.t_end_s, events);
}

// Why the flight stalled, at the guard's last good state: gimbal-mode
// thrust along a vertical velocity is the likeliest cause.
template <class S>
std::string FlightSequencer<S>::stall_detail(const ThrustCommand& active) const {
  const auto& sc = setup_.scenario;
  const Derived d = derive(static_cast<double>(guard_->last_t), to_double(guard_->last_x), sc.planet, nullptr);
  char b[320];
  std::snprintf(b, sizeof b, "%ld steps in a row shorter than %g s%s", Guard::kStallSteps, Guard::kTinyStep_s,
                at_time(static_cast<double>(guard_->last_t)).c_str());
  std::string detail = b;
  if (active.engine_on && active.mode == ThrustMode::kGimbal && std::abs(d.flight_path_deg) > 89.9) {
    std::snprintf(b, sizeof b,
                  ": the velocity is vertical (flight-path angle %.4f deg), where the gimbal-mode thrust "
                  "angles (measured from the velocity's vertical plane) are undefined", d.flight_path_deg);
    detail += b;
  }
  return detail;
}

// The integrator gave up (an observer's own exceptions pass); a non-finite
// derivative at the last good state is the likeliest cause, and the one a
// user can act on.
template <class S>
void FlightSequencer<S>::end_in_step_failure(const StepFailure& e, const ThrustCommand& active,
                                             std::vector<FlightEvent>* events) {
  State dx{};
  const State x = to_double(guard_->last_x);
  flight_rhs(model_, active, static_cast<double>(guard_->last_t), x.data(), dx.data());
  std::string why;
  for (int i = 0; i < kStateSize && why.empty(); ++i)
    if (!std::isfinite(dx[i])) why = std::string("d(") + kStateNames[i] + ")/dt is not finite";
  if (why.empty())
    end_off_plan(EndedBy::kIntegratorFailure, e.what(), events);
  else
    end_off_plan(EndedBy::kNonFinite, why + at_time(static_cast<double>(guard_->last_t)) + " (" + e.what() + ")",
                 events);
}

// The coast ended at t_ (for `reason`); circularises when that was the plan.
template <class S>
void FlightSequencer<S>::coast_end(StopReason reason, double t_stop_s, std::vector<FlightEvent>* events) {
  const auto& coast = setup_.scenario.coast;
  result_.coast_end = {t_, x_, reason};
  phase_ = FlightPhase::kEnded;
  switch (reason) {
    case StopReason::kApoapsis: result_.ended_by = EndedBy::kApoapsis; break;
    case StopReason::kAltitude: result_.ended_by = EndedBy::kAltitude; break;
    case StopReason::kImpact: result_.ended_by = EndedBy::kImpact; break;
    case StopReason::kTime: {
      const double planned_end_s = coast.until == CoastUntil::kTime       ? coast.time_s
                                   : coast.until == CoastUntil::kDuration ? static_cast<double>(result_.burnout.t) + coast.duration_s
                                                                          : HUGE_VAL;
      result_.ended_by = t_stop_s == planned_end_s ? EndedBy::kTime : EndedBy::kMaxTime;
      break;
    }
  }
  if (burn_failure_ && planned(coast, result_.ended_by)) {  // the coast as planned, the burn not
    char d[160];
    std::snprintf(d, sizeof d, "the guidance did not end the burn: %s at t = %.3f s (the target was out of reach)",
                  *burn_failure_ == EndedBy::kBurnLimit ? "the burn cap [burn] duration_s ended it" : "the propellant ran out",
                  static_cast<double>(result_.burnout.t));
    result_.ended_by = *burn_failure_;
    result_.end_detail = d;
  }
  if (result_.ended_by == EndedBy::kImpact) {
    result_.end_detail = "the vehicle came down during the coast";
    event(events, "impact", result_.end_detail);
    return;
  }
  event(events, to_string(reason), "coast end");
  if (result_.ended_by == EndedBy::kMaxTime) {
    char d[128];
    std::snprintf(d, sizeof d, "[coast] max_time_s = %g s after lift-off came before the coast's end", coast.max_time_s);
    result_.end_detail = d;
    return;
  }
  if (!(setup_.scenario.planet.mu_m3_s2 > 0)) return;  // no gravity: no orbit to circularise into
  result_.circularisation = circularise(setup_, to_double(x_));
  result_.circularised = true;
  if (!events) return;  // the description only for a caller that reports it
  char d[128];
  std::snprintf(d, sizeof d, "dV %.6f m/s, propellant %.6f kg, plane change %.6f deg",
                result_.circularisation.dv_m_s, result_.circularisation.propellant_kg,
                result_.circularisation.plane_change_deg);
  event(events, "circularisation", d);
}

// Ends the flight at the last good state, for a reason that was not the plan.
template <class S>
void FlightSequencer<S>::end_off_plan(EndedBy why, const std::string& detail, std::vector<FlightEvent>* events) {
  t_ = guard_->last_t;
  x_ = guard_->last_x;
  if (phase_ == FlightPhase::kBurn) {
    result_.ended_in_burn = true;
    result_.burnout = {t_, x_, StopReason::kTime};
  }
  result_.coast_end = {t_, x_, StopReason::kTime};
  result_.ended_by = why;
  result_.end_detail = detail;
  phase_ = FlightPhase::kEnded;
  event(events, to_string(why), detail);
}

template <class S>
FlightResult<S> FlightSequencer<S>::flight_result() const {
  FlightResult<S> r = result_;
  r.above_table = coverage_;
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
                     StepObserver<double>* observer, const FrameSink* sink) {
  FlightSequencer<double> fs(setup);
  fs.set_observer(observer);
  std::vector<TaylorStepRecord> steps;
  std::vector<FlightEvent> events;
  for (long k = 0; !fs.ended(); ++k) {
    const double t_k = fs.t();
    const State x_k = fs.x();
    const FrameCommand cmd = guidance(t_k, period_s, x_k);
    std::shared_ptr<const atmosphere::Profile> atm;
    if (setup.grid) {
      const Derived d = derive(t_k, x_k, setup.scenario.planet, nullptr);
      atm = setup.grid->at(d.latitude_deg, d.longitude_deg).profile;
    }
    steps.clear();
    events.clear();
    fs.advance(frame_time(k + 1, period_s), cmd, atm.get(), sink ? &steps : nullptr, sink ? &events : nullptr);
    if (sink) (*sink)(t_k, x_k, steps, events);
  }
  return fs.result();
}

}  // namespace marsim
