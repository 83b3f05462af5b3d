// Taylor-series integration of the flight model.
//
// The model (flight_model.h) is recorded once per tape shape (engine on or
// off, direction mode, the atmosphere section's polynomial degrees; see
// TapeShape) as a tape of elementary operations; the regime's coefficients
// and the command are tape parameters. Each step runs the recurrences over
// the tape to order p, picks the step from the last coefficients, and
// shortens the step to the first zero of any event's polynomial (Event,
// propagator.h): a section bound or C_D knot of the current regime (the
// model is only piecewise smooth there), or a phase stop (apoapsis,
// altitude, impact). The new state is the Taylor polynomial at the step end.
#pragma once

#include <array>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <tuple>

#include "sim/propagators/propagator.h"
#include "sim/propagators/compiled/flight_series.h"
#include "sim/taylor/series.h"
#include "sim/taylor/step_control.h"
#include "sim/taylor/tape.h"

namespace marsim {

struct TsiOptions {
  double tolerance = 1e-12;
  int order = 0;  // 0: from the tolerance
  taylor::StepRule rule = taylor::StepRule::kJorbaZou;
  double max_step_s = HUGE_VAL;
  // double: generated kernels where one applies (compiled/), else
  // the interpreter; other scalars always interpret.
  taylor::Engine engine = taylor::Engine::kCompiled;
};

// What a tape's structure depends on: everything else (the regime's
// coefficients, the thrust and its direction) is a parameter.
struct TapeShape {
  bool engine_on = false;
  ThrustMode mode = ThrustMode::kGimbal;
  int temperature_degree = 0;
  int density_degree = 0;
  bool uses_inv_r = false;
  bool turning = false;
  bool operator<(const TapeShape& o) const {
    return std::tie(engine_on, mode, temperature_degree, density_degree, uses_inv_r, turning) <
           std::tie(o.engine_on, o.mode, o.temperature_degree, o.density_degree, o.uses_inv_r, o.turning);
  }
};

// The parameter values of a regime and command, in the order
// ParamInputs creates them.
template <class S>
void append_param_values(std::vector<S>& out, const atmosphere::Region& reg,
                         const DragCoeffsT<double>& drag, const ThrustCoeffsT<double>& th) {
  for (double v : {th.thrust_N, th.mdot_kg_s, th.u1, th.u2, th.u3, drag.c0, drag.c1, th.p0, th.p1,
                   th.p2, th.a0, th.a1, th.a2, th.t_ref})
    out.push_back(S(v));
  for (const auto* poly : {&reg.temperature_K, &reg.ln_density}) {
    out.push_back(S(poly->mid_m));
    out.push_back(S(poly->inv_half));
    for (int k = 0; k <= poly->degree; ++k) out.push_back(S(poly->c[k]));
  }
  if (reg.uses_inv_r) out.push_back(S(reg.inv_r));
}

// Inputs whose every number is a tape parameter.
template <class S>
struct ParamInputs {
  using E = taylor::Expr<S>;
  atmosphere::RegionT<E> region;
  DragCoeffsT<E> drag_c;
  ThrustCoeffsT<E> thrust_c;

  ParamInputs(taylor::Tape<S>* tape, const TapeShape& shape) {
    auto p = [&]() { return E::param(tape, S(0)); };
    for (E* e : {&thrust_c.thrust_N, &thrust_c.mdot_kg_s, &thrust_c.u1, &thrust_c.u2,
                 &thrust_c.u3, &drag_c.c0, &drag_c.c1, &thrust_c.p0, &thrust_c.p1, &thrust_c.p2,
                 &thrust_c.a0, &thrust_c.a1, &thrust_c.a2, &thrust_c.t_ref})
      *e = p();
    region.temperature_K.degree = shape.temperature_degree;
    region.ln_density.degree = shape.density_degree;
    for (auto* poly : {&region.temperature_K, &region.ln_density}) {
      poly->mid_m = p();
      poly->inv_half = p();
      for (int k = 0; k <= poly->degree; ++k) poly->c[k] = p();
    }
    region.uses_inv_r = shape.uses_inv_r;
    if (shape.uses_inv_r) region.inv_r = p();
  }
  template <class X>
  const atmosphere::RegionT<E>& atmosphere(const X&) const { return region; }
  template <class X>
  const DragCoeffsT<E>& drag(const X&) const { return drag_c; }
  const ThrustCoeffsT<E>& thrust() const { return thrust_c; }
};

// Records the flight model for one tape shape; its outputs are the
// Observables, numbered as the Observable enum.
template <class S>
std::unique_ptr<taylor::Tape<S>> record_flight_tape(const FlightModel& fm, const TapeShape& shape) {
  using E = taylor::Expr<S>;
  auto tape = std::make_unique<taylor::Tape<S>>(kStateSize);
  ParamInputs<S> in(tape.get(), shape);
  std::array<E, kStateSize> x, dx;
  for (int i = 0; i < kStateSize; ++i) x[i] = E::var(tape.get(), i);
  ThrustCommand cmd;
  cmd.engine_on = shape.engine_on;
  cmd.mode = shape.mode;
  cmd.turning = shape.turning;
  const E t = E::time(tape.get());
  Observables<E> obs = flight_rhs<E>(fm, cmd, in, t, x.data(), dx.data());
  for (int i = 0; i < kStateSize; ++i) tape->set_deriv(i, dx[i].node_on(tape.get()));
  for (int i = 0; i < kNumObservables; ++i) {
    const int out = tape->add_output(observable(obs, static_cast<Observable>(i)).node_on(tape.get()));
    if (out != i) throw std::logic_error("record_flight_tape: outputs out of Observable order");
  }
  return tape;
}

// The tape of a shape for a model, recorded once per process and copied
// to each caller (the parameters are the caller's): recording costs 10-13
// us a tape, a flight meets about five.
template <class S>
std::unique_ptr<taylor::Tape<S>> cached_flight_tape(const FlightModel& fm, const TapeShape& shape) {
  // What record_flight_tape takes from the model.
  using Key = std::tuple<double, double, double, double, double, bool, TapeShape>;
  static std::mutex mutex;
  static std::map<Key, std::unique_ptr<taylor::Tape<S>>> cache;
  const bool with_drag = fm.atmosphere != nullptr && fm.vehicle.drag;
  const Key key{fm.planet.mu_m3_s2, fm.planet.radius_m, fm.planet.omega_rad_s,
                fm.vehicle.reference_area_m2,
                with_drag ? fm.atmosphere->gamma * fm.atmosphere->gas_constant_J_kgK : 0.0,
                with_drag, shape};
  std::lock_guard<std::mutex> lock(mutex);
  auto& slot = cache[key];
  if (!slot) {
    slot = record_flight_tape<S>(fm, shape);
    slot->finish_recording();
  }
  return std::make_unique<taylor::Tape<S>>(*slot);
}

template <class S>
class TsiPropagator : public Propagator<S> {
 public:
  TsiPropagator(const FlightModel& fm, const TsiOptions& opt) : fm_(fm), opt_(opt) {
    order_ = opt.order > 0 ? opt.order : taylor::order_for_tolerance(opt.tolerance);
  }

  std::string name() const override { return "tsi"; }
  int order() const { return order_; }
  int tape_size() const { return last_tape_size_; }
  const taylor::FlightSeries<S>& series() const { return series_; }

  Stop<S> propagate(const ThrustCommand& cmd, const S& t0, const StateT<S>& x0,
                    const StopRequest& stop, StepObserver<S>* observer) override {
    using std::abs;
    S t = t0;
    StateT<S> x = x0;
    const S t_end(stop.t_end_s);
    Regime regime = settle_regime(cmd, t, x);
    S previous_step(0);
    const bool with_drag = fm_.atmosphere != nullptr && fm_.vehicle.drag;
    // The command and the atmosphere hold for the whole call: the tape and
    // its parameters change only with the regime.
    taylor::Tape<S>* tape_ptr = &tape_for(cmd, regime);
    Regime tape_regime = regime;
    const std::vector<Event> stops = stop_events(stop);
    std::vector<Event> events = events_for(regime, stops);
    while (true) {
      if (t >= t_end) return {t, x, StopReason::kTime};
      if (!(regime == tape_regime)) {
        tape_ptr = &tape_for(cmd, regime);
        tape_regime = regime;
      }
      taylor::Tape<S>& tape = *tape_ptr;
      series_.compute(t, x.data(), order_);
      this->stats_.rhs_evals += order_ + 1;
      S h = taylor::step_size(series_, order_, S(opt_.tolerance), opt_.rule, previous_step);
      if (!(h > S(0))) throw StepFailure("tsi: step size collapsed at t = " +
                                                std::to_string(static_cast<double>(t)));
      enum class Limit { kState, kDrag, kMach } limit = Limit::kState;
      if (with_drag) {
        const S h_drag = drag_limited_step(tape, h);
        if (h_drag < h) h = h_drag, limit = Limit::kDrag;
        const S h_mach = mach_limited_step(tape, regime);
        if (h_mach < h) h = h_mach, limit = Limit::kMach;
      }
      if (S(opt_.max_step_s) < h) h = S(opt_.max_step_s), limit = Limit::kState;
      bool to_end = false;
      if (t + h >= t_end) { h = t_end - t; to_end = true; }

      // The nearest event ends the step (a later one at the same time wins).
      const Event* hit = nullptr;
      for (const Event& e : events) {
        auto tau = taylor::first_crossing(series_.coeffs(tape.output(static_cast<int>(e.quantity))), order_,
                                          S(e.level), e.direction, h);
        if (tau && *tau <= h) {
          h = *tau;
          hit = &e;
          to_end = false;
        }
      }

      if (observer) {
        std::array<const S*, kStateSize> c;
        for (int i = 0; i < kStateSize; ++i) c[i] = series_.var(i);
        observer->on_taylor_step(t, h, order_, c, StepPolynomial::kTaylor);
      }
      for (int i = 0; i < kStateSize; ++i) x[i] = taylor::eval_poly(series_.var(i), order_, h);
      t = to_end ? t_end : t + h;
      previous_step = h;
      ++this->stats_.steps;
      if (hit) ++this->stats_.event_steps;
      else if (!to_end && limit == Limit::kDrag) ++this->stats_.drag_limited_steps;
      else if (!to_end && limit == Limit::kMach) ++this->stats_.mach_limited_steps;
      if (observer) observer->on_step(t, x);
      if (hit && hit->stops) return {t, x, hit->stop};
      if (hit) {
        regime.atmosphere += hit->regime_step.atmosphere;
        regime.drag += hit->regime_step.drag;
        events = events_for(regime, stops);
      }
    }
  }

 private:
  // The current regime's bounds, then the request's stops.
  std::vector<Event> events_for(const Regime& regime, const std::vector<Event>& stops) const {
    std::vector<Event> ev = regime_events(fm_, regime);
    ev.insert(ev.end(), stops.begin(), stops.end());
    return ev;
  }

  // The state's coefficients do not show a drag series that has not
  // converged yet: exp(ln rho(t)) over a step where ln rho changes by D has
  // its largest terms near order D, beyond the order of the step, while
  // drag is small beside gravity. So the drag acceleration's own series must
  // meet the tolerance too: its truncation error, integrated over the step
  // (|D_p| h^(p+1)/(p+1)), within the velocity's allowance tol max(1, |v|).
  S drag_limited_step(const taylor::Tape<S>& tape, const S& h_state) const {
    using std::abs;
    using std::pow;
    const S* c = series_.coeffs(tape.output(static_cast<int>(Observable::kDragAccel)));
    S vmax(1);
    for (int i = 3; i < 6; ++i) vmax = std::max(vmax, S(abs(series_.var(i)[0])));
    return jorba_zou_step(c, S(opt_.tolerance) * vmax * S(order_ + 1) / h_state);
  }

  // The Mach polynomial must hold over the step too, or a wild tail finds
  // a knot crossing that is not there. (Altitude is |r| - R, as good as the
  // position.) It need only stay well inside the distance to the segment's
  // knots; near a knot, where the crossing time matters, sqrt(tol).
  S mach_limited_step(const taylor::Tape<S>& tape, const Regime& regime) const {
    using std::abs;
    const S* c = series_.coeffs(tape.output(static_cast<int>(Observable::kMach)));
    S dist(HUGE_VAL);
    if (regime.drag > 0) dist = std::min(dist, S(abs(c[0] - S(fm_.drag.lower(regime.drag)))));
    if (fm_.drag.upper(regime.drag) > 0)
      dist = std::min(dist, S(abs(S(fm_.drag.upper(regime.drag)) - c[0])));
    const S eps = std::max(S(std::sqrt(opt_.tolerance)) * std::max(S(1), S(abs(c[0]))), S(0.1) * dist);
    return jorba_zou_step(c, eps);
  }

  S jorba_zou_step(const S* c, const S& eps) const {
    using std::abs;
    using std::pow;
    const int p = order_;
    S h(HUGE_VAL);
    if (abs(c[p - 1]) > S(0)) h = std::min(h, S(pow(eps / abs(c[p - 1]), S(1) / S(p - 1))));
    if (abs(c[p]) > S(0)) h = std::min(h, S(pow(eps / abs(c[p]), S(1) / S(p))));
    return h * S(std::exp(-0.7 / (p - 1)));
  }

  // The regime at (t, x): by value, with ties on a bound broken by the
  // direction the bound is being crossed in.
  Regime settle_regime(const ThrustCommand& cmd, const S& t, const StateT<S>& x) {
    StateT<S> dx;
    Regime regime;
    flight_rhs<S>(fm_, cmd, t, x.data(), dx.data(), &regime);
    if (fm_.atmosphere == nullptr || !fm_.vehicle.drag) return regime;
    taylor::Tape<S>& tape = tape_for(cmd, regime);
    series_.compute(t, x.data(), 1);
    const S* alt = series_.coeffs(tape.output(static_cast<int>(Observable::kAltitude)));
    const S* mach = series_.coeffs(tape.output(static_cast<int>(Observable::kMach)));
    const auto& atm = *fm_.atmosphere;
    auto near = [](const S& v, double b) {
      using std::abs;
      return abs(v - S(b)) <= S(1e-12) * (S(abs(b)) + S(1));
    };
    Regime r = regime;
    if (r.atmosphere >= 0 && near(alt[0], atm.lower(r.atmosphere)) && alt[1] < S(0)) --r.atmosphere;
    else if (r.atmosphere < atm.num_sections() && near(alt[0], atm.upper(r.atmosphere)) && alt[1] > S(0)) ++r.atmosphere;
    if (r.drag > 0 && near(mach[0], fm_.drag.lower(r.drag)) && mach[1] < S(0)) --r.drag;
    else if (fm_.drag.upper(r.drag) > 0 && near(mach[0], fm_.drag.upper(r.drag)) && mach[1] > S(0)) ++r.drag;
    return r;
  }

  // The tape for this regime and command, its parameters set.
  taylor::Tape<S>& tape_for(const ThrustCommand& cmd, const Regime& regime) {
    static const atmosphere::Region kNoAtmosphere{};
    const bool with_drag = fm_.atmosphere != nullptr && fm_.vehicle.drag;
    const atmosphere::Region& reg =
        with_drag ? fm_.atmosphere->region(regime.atmosphere) : kNoAtmosphere;
    TapeShape shape{cmd.engine_on, cmd.mode, reg.temperature_K.degree, reg.ln_density.degree,
                    reg.uses_inv_r, cmd.turning && cmd.engine_on && cmd.mode == ThrustMode::kAttitude};
    auto it = tapes_.find(shape);
    if (it == tapes_.end()) it = tapes_.emplace(shape, cached_flight_tape<S>(fm_, shape)).first;
    taylor::Tape<S>& tape = *it->second;
    values_.clear();
    append_param_values<S>(values_, reg, drag_coeffs(fm_.drag, regime.drag),
                           thrust_coeffs(fm_.vehicle, cmd));
    for (int i = 0; i < tape.num_params(); ++i) tape.set_param(i, values_[i]);
    if (series_.max_order() < order_ || current_ != &tape) {
      series_.reset(&tape, order_, fm_, shape, opt_.engine);
      current_ = &tape;
      last_tape_size_ = tape.size();
    }
    return tape;
  }

  const FlightModel& fm_;
  TsiOptions opt_;
  int order_;
  std::map<TapeShape, std::unique_ptr<taylor::Tape<S>>> tapes_;
  std::vector<S> values_;
  taylor::FlightSeries<S> series_;
  const taylor::Tape<S>* current_ = nullptr;
  int last_tape_size_ = 0;
};

}  // namespace marsim
