// Taylor-series integration of the flight model.
//
// The model (flight_model.h) is recorded once per regime (atmosphere section,
// C_D segment, command) as a tape of elementary operations; each step runs
// the recurrences over it to order p, picks the step from the last
// coefficients, and shortens the step to the first zero of any event
// polynomial: a section bound or C_D knot of the current regime (the model
// is only piecewise smooth there), or a phase stop (apoapsis, altitude,
// impact). The new state is the Taylor polynomial at the step end.
#pragma once

#include <array>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <tuple>

#include "sim/propagator.h"
#include "sim/taylor/series.h"
#include "sim/taylor/step_control.h"
#include "sim/taylor/tape.h"

namespace marsim {

struct TsiOptions {
  double tolerance = 1e-12;
  int order = 0;  // 0: from the tolerance
  taylor::StepRule rule = taylor::StepRule::kJorbaZou;
  double max_step_s = HUGE_VAL;
};

// Records the flight model under one regime and command into a tape.
// Outputs: 0 altitude, 1 Mach, 2 r.v.
template <class S>
std::unique_ptr<taylor::Tape<S>> record_flight_tape(const FlightModel& fm,
                                                    const ThrustCommand& cmd,
                                                    const Regime& regime) {
  using E = taylor::Expr<S>;
  auto tape = std::make_unique<taylor::Tape<S>>(kStateSize);
  std::array<E, kStateSize> x, dx;
  for (int i = 0; i < kStateSize; ++i) x[i] = E::var(tape.get(), i);
  SelectFixed sel{regime};
  const E t = E::time(tape.get());
  Observables<E> obs = flight_rhs<E>(fm, cmd, sel, t, x.data(), dx.data());
  for (int i = 0; i < kStateSize; ++i) tape->set_deriv(i, dx[i].node_on(tape.get()));
  tape->add_output(obs.altitude_m.node_on(tape.get()));
  tape->add_output(obs.mach.node_on(tape.get()));
  tape->add_output(obs.r_dot_v.node_on(tape.get()));
  return tape;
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
  const taylor::Series<S>& series() const { return series_; }

  Stop<S> propagate(const ThrustCommand& cmd, const S& t0, const StateT<S>& x0,
                    const StopRequest& stop, StepObserver<S>* observer) override {
    using std::abs;
    S t = t0;
    StateT<S> x = x0;
    const S t_end(stop.t_end_s);
    Regime regime = settle_regime(cmd, t, x);
    S previous_step(0);
    const bool with_drag = fm_.atmosphere != nullptr && fm_.vehicle.drag;
    while (true) {
      if (t >= t_end) return {t, x, StopReason::kTime};
      taylor::Tape<S>& tape = tape_for(cmd, regime);
      series_.compute(t, x.data(), order_);
      this->stats_.rhs_evals += order_ + 1;
      S h = taylor::step_size(series_, order_, S(opt_.tolerance), opt_.rule, previous_step);
      if (!(h > S(0))) throw std::runtime_error("tsi: step size collapsed at t = " +
                                                std::to_string(static_cast<double>(t)));
      h = std::min(h, S(opt_.max_step_s));
      bool to_end = false;
      if (t + h >= t_end) { h = t_end - t; to_end = true; }

      // Events, nearest first.
      enum Kind { kNone, kAtmDown, kAtmUp, kDragDown, kDragUp, kApo, kAlt, kImpact };
      Kind hit = kNone;
      auto check = [&](int out, double offset, int dir, Kind kind) {
        auto tau = taylor::first_crossing(series_.coeffs(tape.output(out)), order_, S(offset),
                                          dir, h);
        if (tau && *tau <= h) { h = *tau; hit = kind; to_end = false; }
      };
      if (with_drag) {
        const auto& atm = *fm_.atmosphere;
        if (regime.atmosphere >= 0) check(0, atm.lower(regime.atmosphere), -1, kAtmDown);
        if (regime.atmosphere < atm.num_sections()) check(0, atm.upper(regime.atmosphere), +1, kAtmUp);
        if (regime.drag > 0) check(1, fm_.drag.lower(regime.drag), -1, kDragDown);
        if (fm_.drag.upper(regime.drag) > 0) check(1, fm_.drag.upper(regime.drag), +1, kDragUp);
      }
      if (stop.at_apoapsis) check(2, 0.0, -1, kApo);
      if (stop.at_altitude) check(0, stop.altitude_m, stop.altitude_direction, kAlt);
      if (stop.at_impact) check(0, stop.impact_altitude_m, -1, kImpact);

      for (int i = 0; i < kStateSize; ++i) x[i] = taylor::eval_poly(series_.var(i), order_, h);
      t = to_end ? t_end : t + h;
      previous_step = h;
      ++this->stats_.steps;
      if (hit != kNone) ++this->stats_.event_steps;
      if (observer) observer->on_step(t, x);
      switch (hit) {
        case kAtmDown: --regime.atmosphere; break;
        case kAtmUp: ++regime.atmosphere; break;
        case kDragDown: --regime.drag; break;
        case kDragUp: ++regime.drag; break;
        case kApo: return {t, x, StopReason::kApoapsis};
        case kAlt: return {t, x, StopReason::kAltitude};
        case kImpact: return {t, x, StopReason::kImpact};
        case kNone: break;
      }
    }
  }

 private:
  // The regime at (t, x): by value, with ties on a bound broken by the
  // direction the bound is being crossed in.
  Regime settle_regime(const ThrustCommand& cmd, const S& t, const StateT<S>& x) {
    StateT<S> dx;
    Regime regime;
    flight_rhs<S>(fm_, cmd, t, x.data(), dx.data(), &regime);
    if (fm_.atmosphere == nullptr || !fm_.vehicle.drag) return regime;
    taylor::Tape<S>& tape = tape_for(cmd, regime);
    series_.compute(t, x.data(), 1);
    const S* alt = series_.coeffs(tape.output(0));
    const S* mach = series_.coeffs(tape.output(1));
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

  taylor::Tape<S>& tape_for(const ThrustCommand& cmd, const Regime& regime) {
    Key key{regime.atmosphere, regime.drag, bits(cmd)};
    auto it = tapes_.find(key);
    if (it == tapes_.end()) {
      if (tapes_.size() > 256) tapes_.clear();
      it = tapes_.emplace(key, record_flight_tape<S>(fm_, cmd, regime)).first;
    }
    if (series_.max_order() < order_ || current_ != it->second.get()) {
      series_.reset(it->second.get(), order_);
      current_ = it->second.get();
      last_tape_size_ = current_->size();
    }
    return *it->second;
  }

  using Bits = std::array<unsigned char, sizeof(ThrustCommand)>;
  static Bits bits(const ThrustCommand& c) {
    // Field by field, so padding never enters the key.
    Bits b{};
    size_t off = 0;
    auto put = [&](const auto& v) { std::memcpy(b.data() + off, &v, sizeof v); off += sizeof v; };
    put(c.engine_on); put(c.throttle); put(c.mode); put(c.eps_rad); put(c.psi_rad);
    put(c.pitch_rad); put(c.azimuth_rad);
    return b;
  }
  using Key = std::tuple<int, int, Bits>;

  const FlightModel& fm_;
  TsiOptions opt_;
  int order_;
  std::map<Key, std::unique_ptr<taylor::Tape<S>>> tapes_;
  taylor::Series<S> series_;
  const taylor::Tape<S>* current_ = nullptr;
  int last_tape_size_ = 0;
};

}  // namespace marsim
