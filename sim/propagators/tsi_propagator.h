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

#include <algorithm>
#include <array>
#include <cmath>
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
  // Beyond the knot where C_D's flat tail begins, the constant-C_D tape
  // (TsiPropagator); false: the full tape everywhere (for tests).
  bool flat_drag = true;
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

// The largest temperature of a region over its altitudes [K], never below
// the true one: over each of 128 equal pieces of the section, in
// s = (h - mid) inv_half, T(m + u) <= T(m) + |T'(m)| |u| + M2 u^2 / 2 about
// the piece's middle m, M2 = sum_k k (k-1) |c_k| s_max^(k-2) bounding |T''|.
// A constant region's temperature is its own bound; a varying one without
// finite bounds has none (infinite).
inline double temperature_bound_K(const atmosphere::Region& reg, double lo_m, double hi_m) {
  const auto& p = reg.temperature_K;
  if (p.degree == 0) return p.c[0];
  if (!std::isfinite(lo_m) || !std::isfinite(hi_m)) return HUGE_VAL;
  const double s_lo = (lo_m - p.mid_m) * p.inv_half, s_hi = (hi_m - p.mid_m) * p.inv_half;
  const double s_max = std::max({1.0, std::abs(s_lo), std::abs(s_hi)});
  double m2 = 0.0;
  for (int k = p.degree; k >= 2; --k) m2 = m2 * s_max + k * (k - 1) * std::abs(p.c[k]);
  constexpr int kPieces = 128;
  const double half = 0.5 * std::abs(s_hi - s_lo) / kPieces;
  double t_max = -HUGE_VAL;
  for (int i = 0; i < kPieces; ++i) {
    const double m = s_lo + (s_hi - s_lo) * (i + 0.5) / kPieces;
    double t = p.c[p.degree], dt = 0.0;
    for (int k = p.degree - 1; k >= 0; --k) {
      dt = dt * m + t;
      t = t * m + p.c[k];
    }
    t_max = std::max(t_max, t + std::abs(dt) * half + 0.5 * m2 * half * half);
  }
  return t_max;
}

// The knot where C_D's flat tail begins (dC_D/dM = 0 from it to the table's
// end and beyond), or -1 when the last segment has a slope.
inline int flat_tail_knot(const DragTable& d) {
  int j = DragTable::kKnots - 1;
  if (d.slope(j) != 0.0) return -1;
  while (j > 0 && d.slope(j - 1) == 0.0) --j;
  return j;
}

// Where a propagation is: time and state, the regime (and whether it flies
// the constant-C_D tape), the tape for them, the last step's length.
template <class S>
struct TsiWalk {
  S t;
  StateT<S> x;
  Regime regime;
  bool flat_drag = false;
  taylor::Tape<S>* tape = nullptr;  // null: to be chosen for regime, flat_drag
  Regime tape_regime;
  bool tape_flat = false;
  S previous_step = S(0);
};

// A step's choice: its length, what set it, the event it ends on.
template <class S>
struct TsiStep {
  enum class Limit { kState, kDrag, kMach };
  S h = S(0);
  Limit limit = Limit::kState;
  bool to_end = false;
  const Event* hit = nullptr;
};

// A step is: prepare_step (the tape of the regime), compute_series (the
// coefficients), choose_step (length and event), finish_step (the state at
// the step's end, the next regime).
//
// Beyond the knot where C_D's flat tail begins (Mach 4 in the shipped
// table) C_D is a constant, so the Mach number, and with it the sound speed
// and the temperature, has no part in the drag there. The propagator then
// flies a tape with the temperature a constant: the section's largest
// (temperature_bound_K), so its "Mach number" is |V_G| / a_max, a lower
// bound of the true one, and the C_D segment the last (c1 = 0: C_D = c0
// exactly, as in the full tape). It enters the flat tape at a step end
// where that bound is beyond the knot by kFlatEntryMargin, leaves it where
// the bound falls through the knot (an event) or where a new section's
// bound is below it: the switch happens only where dC_D/dM = 0, and the
// temperature polynomial and the other Mach knots leave the steps there
// (the bound's series still limits a step, by its distance to the flat
// tail's knot: mach_tolerance).
template <class S>
class TsiPropagator : public Propagator<S> {
 public:
  static constexpr double kFlatEntryMargin = 1e-3;

  TsiPropagator(const FlightModel& fm, const TsiOptions& opt) : fm_(fm), opt_(opt) {
    using std::exp;
    order_ = opt.order > 0 ? opt.order : taylor::order_for_tolerance(opt.tolerance);
    safety_state_ = S(exp(S(-0.7) / S(order_ - 1)));
    safety_limits_ = S(std::exp(-0.7 / (order_ - 1)));
    flat_knot_ = opt.flat_drag ? flat_tail_knot(fm.drag) : -1;
  }

  std::string name() const override { return "tsi"; }
  int order() const { return order_; }
  int tape_size() const { return last_tape_size_; }
  const taylor::FlightSeries<S>& series() const { return series_; }
  // Whether the last step was flown on the constant-C_D tape (for tests).
  bool last_step_flat() const { return last_step_flat_; }

  Stop<S> propagate(const ThrustCommand& cmd, const S& t0, const StateT<S>& x0,
                    const StopRequest& stop, StepObserver<S>* observer) override {
    TsiWalk<S> w = start(cmd, t0, x0, stop);
    const S t_end(stop.t_end_s);
    while (true) {
      if (w.t >= t_end) return {w.t, w.x, StopReason::kTime};
      prepare_step(cmd, w);
      compute_series(w);
      const TsiStep<S> s = choose_step(w, t_end);
      if (finish_step(cmd, w, s, t_end, observer)) return {w.t, w.x, s.hit->stop};
    }
  }

  // The regime at (t0, x0), its tape and events. The command and the
  // atmosphere hold for the whole call: the tape and its parameters change
  // only with the regime.
  TsiWalk<S> start(const ThrustCommand& cmd, const S& t0, const StateT<S>& x0, const StopRequest& stop) {
    with_drag_ = fm_.atmosphere != nullptr && fm_.vehicle.drag;
    TsiWalk<S> w;
    w.t = t0;
    w.x = x0;
    w.regime = settle_regime(cmd, t0, x0);
    update_flat(cmd, w);
    prepare_step(cmd, w);
    stops_.clear();
    append_stop_events(stop, stops_);
    set_events(w);
    return w;
  }

  void prepare_step(const ThrustCommand& cmd, TsiWalk<S>& w) {
    if (w.tape && w.regime == w.tape_regime && w.flat_drag == w.tape_flat) return;
    w.tape = &tape_for(cmd, w.regime, w.flat_drag);
    w.tape_regime = w.regime;
    w.tape_flat = w.flat_drag;
  }

  void compute_series(const TsiWalk<S>& w) {
    series_.compute(w.t, w.x.data(), order_);
    this->stats_.rhs_evals += order_ + 1;
  }

  // The step's length and the nearest event, which ends it (a later one
  // at the same time wins).
  TsiStep<S> choose_step(const TsiWalk<S>& w, const S& t_end) const {
    TsiStep<S> s;
    s.h = step_length(w, s.limit);
    if (S(opt_.max_step_s) < s.h) s.h = S(opt_.max_step_s), s.limit = TsiStep<S>::Limit::kState;
    if (w.t + s.h >= t_end) {
      s.h = t_end - w.t;
      s.to_end = true;
    }
    // How far each observable can move within the step (sum_k |c_k| h^k),
    // once per observable, not per event: an event farther than that from
    // its level is not crossed (the step only shortens, so the reach over
    // the first length holds for every later one).
    std::array<S, kNumObservables> reach;
    std::array<bool, kNumObservables> known{};
    for (const Event& e : events_) {
      const int q = static_cast<int>(e.quantity);
      const S* c = series_.coeffs(w.tape->output(q));
      if (!known[q]) reach[q] = polynomial_reach(c, s.h), known[q] = true;
      using std::abs;
      if (abs(c[0] - S(e.level)) > reach[q]) continue;
      auto tau = taylor::first_crossing(c, order_, S(e.level), e.direction, s.h);
      if (tau && *tau <= s.h) {
        s.h = *tau;
        s.hit = &e;
        s.to_end = false;
      }
    }
    return s;
  }

  S polynomial_reach(const S* c, const S& h) const {
    using std::abs;
    S bound(0), hk(1);
    for (int k = 1; k <= order_; ++k) {
      hk *= h;
      bound += abs(c[k]) * hk;
    }
    return bound;
  }

  // Moves w to the step's end; true when the step ends on a stop.
  bool finish_step(const ThrustCommand& cmd, TsiWalk<S>& w, const TsiStep<S>& s, const S& t_end,
                   StepObserver<S>* observer) {
    if (observer) {
      std::array<const S*, kStateSize> c;
      for (int i = 0; i < kStateSize; ++i) c[i] = series_.var(i);
      observer->on_taylor_step(w.t, s.h, order_, c, StepPolynomial::kTaylor);
    }
    for (int i = 0; i < kStateSize; ++i) w.x[i] = taylor::eval_poly(series_.var(i), order_, s.h);
    w.t = s.to_end ? t_end : w.t + s.h;
    w.previous_step = s.h;
    count_step(w, s);
    if (observer) observer->on_step(w.t, w.x);
    if (s.hit && s.hit->stops) return true;
    if (s.hit) {
      const Event e = *s.hit;
      if (e.leaves_flat_drag) {
        w.flat_drag = false;
        w.regime.drag = drag_segment_by_value(cmd, w);
      }
      w.regime.atmosphere += e.regime_step.atmosphere;
      w.regime.drag += e.regime_step.drag;
      update_flat(cmd, w);
      set_events(w);
    } else if (!w.flat_drag && flat_knot_ >= 0 && w.regime.drag >= flat_knot_ && update_flat(cmd, w)) {
      set_events(w);
    }
    return false;
  }

 private:
  void count_step(const TsiWalk<S>& w, const TsiStep<S>& s) {
    using Limit = typename TsiStep<S>::Limit;
    ++this->stats_.steps;
    if (s.hit) ++this->stats_.event_steps;
    else if (!s.to_end && s.limit == Limit::kDrag) ++this->stats_.drag_limited_steps;
    else if (!s.to_end && s.limit == Limit::kMach) ++this->stats_.mach_limited_steps;
    last_step_flat_ = w.flat_drag;
    if (w.flat_drag) ++this->stats_.flat_drag_steps;
  }

  // The current regime's bounds (on the flat tape: the section's, and the
  // Mach bound falling through the flat tail's knot), then the stops.
  void set_events(const TsiWalk<S>& w) {
    events_.clear();
    append_regime_events(fm_, w.regime, events_, !w.flat_drag);
    if (w.flat_drag)
      events_.push_back({Observable::kMach, fm_.drag.mach[flat_knot_], -1, false, StopReason::kTime, {}, true});
    events_.insert(events_.end(), stops_.begin(), stops_.end());
  }

  // Onto or off the flat tape as the Mach number's lower bound at w says
  // (onto it only by the margin); true if it changed.
  bool update_flat(const ThrustCommand& cmd, TsiWalk<S>& w) {
    bool flat = false;
    if (with_drag_ && flat_knot_ >= 0 && w.regime.drag >= flat_knot_) {
      const double knot = fm_.drag.mach[flat_knot_] * (w.flat_drag ? 1.0 : 1.0 + kFlatEntryMargin);
      flat = mach_lower_bound(w) >= S(knot);
    }
    if (flat == w.flat_drag) return false;
    w.flat_drag = flat;
    w.regime.drag = flat ? DragTable::kKnots - 1 : drag_segment_by_value(cmd, w);
    return true;
  }

  // |V_G| / a_max of the section: at most the Mach number.
  S mach_lower_bound(const TsiWalk<S>& w) {
    using std::sqrt;
    const Vec3<S> r_I{w.x[0], w.x[1], w.x[2]}, v_I{w.x[3], w.x[4], w.x[5]};
    const Vec3<S> vg_I = flight_terms::ground_velocity_I(fm_.planet, r_I, v_I);
    const double gamma_r = fm_.atmosphere->gamma * fm_.atmosphere->gas_constant_J_kgK;
    return sqrt(dot(vg_I, vg_I)) / S(std::sqrt(gamma_r * temperature_bound(w.regime.atmosphere)));
  }

  // A region's temperature bound, kept from call to call while the region
  // (its temperature polynomial and altitudes) is the same: a frame's
  // atmosphere may be another.
  double temperature_bound(int region) {
    const auto& atm = *fm_.atmosphere;
    const auto i = static_cast<size_t>(region + 1);
    if (temperature_bounds_.size() <= i) temperature_bounds_.resize(i + 1);
    BoundOf& b = temperature_bounds_[i];
    const auto& poly = atm.region(region).temperature_K;
    const double lo = atm.lower(region), hi = atm.upper(region);
    if (!(b.valid && b.lo_m == lo && b.hi_m == hi && b.poly.degree == poly.degree && b.poly.mid_m == poly.mid_m &&
          b.poly.inv_half == poly.inv_half && b.poly.c == poly.c)) {
      b = {true, poly, lo, hi, temperature_bound_K(atm.region(region), lo, hi)};
    }
    return b.bound_K;
  }

  int drag_segment_by_value(const ThrustCommand& cmd, const TsiWalk<S>& w) const {
    StateT<S> dx;
    Regime r;
    flight_rhs<S>(fm_, cmd, w.t, w.x.data(), dx.data(), &r);
    return r.drag;
  }

  // The step the state's tolerance allows, shortened where the drag's or
  // the Mach number's own series needs it. Under the Jorba-Zou rule a limit
  // is the least over q = p-1, p of (eps/|c_q|)^(1/q) x safety: it can be
  // shorter than h only if eps/|c_q| < (h/safety)^q for some q, so its pow
  // pair is computed only then (one pair a step where the state sets it).
  S step_length(const TsiWalk<S>& w, typename TsiStep<S>::Limit& limit) const {
    using Limit = typename TsiStep<S>::Limit;
    S h = opt_.rule == taylor::StepRule::kJorbaZou
              ? taylor::jorba_zou_step_size(series_, order_, S(opt_.tolerance), safety_state_)
              : taylor::step_size(series_, order_, S(opt_.tolerance), opt_.rule, w.previous_step);
    if (!(h > S(0))) throw StepFailure("tsi: step size collapsed at t = " +
                                       std::to_string(static_cast<double>(w.t)));
    limit = Limit::kState;
    if (!with_drag_) return h;
    const S* drag = series_.coeffs(w.tape->output(static_cast<int>(Observable::kDragAccel)));
    const S eps_drag = drag_tolerance(h);
    if (may_shorten(drag, eps_drag, h)) {
      const S h_drag = jorba_zou_step(drag, eps_drag);
      if (h_drag < h) h = h_drag, limit = Limit::kDrag;
    }
    const S* mach = series_.coeffs(w.tape->output(static_cast<int>(Observable::kMach)));
    const S eps_mach = mach_tolerance(mach, w);
    if (may_shorten(mach, eps_mach, h)) {
      const S h_mach = jorba_zou_step(mach, eps_mach);
      if (h_mach < h) h = h_mach, limit = Limit::kMach;
    }
    return h;
  }

  // Whether jorba_zou_step(c, eps) may be below h: (h/safety)^q by
  // multiplication, with a margin far above its rounding, so a step the
  // exact test would shorten is never passed over.
  bool may_shorten(const S* c, const S& eps, const S& h) const {
    using std::abs;
    const S base = h / safety_limits_;
    S pw(1);
    for (int q = 0; q < order_ - 1; ++q) pw *= base;  // base^(p-1)
    // Near the bottom of double's range the powers lose digits (subnormal)
    // and the margin no longer covers their rounding: the exact test then.
    if (pw < S(1e-290) || pw * base < S(1e-290)) return true;
    const S margin(1.0 + 1e-9);
    const S n_pm1 = abs(c[order_ - 1]), n_p = abs(c[order_]);
    return (n_pm1 > S(0) && eps < pw * margin * n_pm1) || (n_p > S(0) && eps < pw * base * margin * n_p);
  }

  // The state's coefficients do not show a drag series that has not
  // converged yet: exp(ln rho(t)) over a step where ln rho changes by D has
  // its largest terms near order D, beyond the order of the step, while
  // drag is small beside gravity. So the drag acceleration's own series must
  // meet the tolerance too: its truncation error, integrated over the step
  // (|D_p| h^(p+1)/(p+1)), within the velocity's allowance tol max(1, |v|).
  S drag_tolerance(const S& h_state) const {
    using std::abs;
    S vmax(1);
    for (int i = 3; i < 6; ++i) vmax = std::max(vmax, S(abs(series_.var(i)[0])));
    return S(opt_.tolerance) * vmax * S(order_ + 1) / h_state;
  }

  // The Mach polynomial must hold over the step too, or a wild tail finds
  // a knot crossing that is not there. (Altitude is |r| - R, as good as the
  // position.) It need only stay well inside the distance to the segment's
  // knots (on the flat tape, the flat tail's knot); near a knot, where the
  // crossing time matters, sqrt(tol).
  S mach_tolerance(const S* c, const TsiWalk<S>& w) const {
    using std::abs;
    const int seg = w.regime.drag;
    const double lower = w.flat_drag ? fm_.drag.mach[flat_knot_] : fm_.drag.lower(seg);
    const double upper = w.flat_drag ? -1.0 : fm_.drag.upper(seg);
    S dist(HUGE_VAL);
    if (seg > 0) dist = std::min(dist, S(abs(c[0] - S(lower))));
    if (upper > 0) dist = std::min(dist, S(abs(S(upper) - c[0])));
    return std::max(S(std::sqrt(opt_.tolerance)) * std::max(S(1), S(abs(c[0]))), S(0.1) * dist);
  }

  S jorba_zou_step(const S* c, const S& eps) const {
    using std::abs;
    using std::pow;
    const int p = order_;
    S h(HUGE_VAL);
    if (abs(c[p - 1]) > S(0)) h = std::min(h, S(pow(eps / abs(c[p - 1]), S(1) / S(p - 1))));
    if (abs(c[p]) > S(0)) h = std::min(h, S(pow(eps / abs(c[p]), S(1) / S(p))));
    return h * safety_limits_;
  }

  // The regime at (t, x): by value, with ties on a bound broken by the
  // direction the bound is being crossed in.
  Regime settle_regime(const ThrustCommand& cmd, const S& t, const StateT<S>& x) {
    StateT<S> dx;
    Regime regime;
    flight_rhs<S>(fm_, cmd, t, x.data(), dx.data(), &regime);
    if (fm_.atmosphere == nullptr || !fm_.vehicle.drag) return regime;
    taylor::Tape<S>& tape = tape_for(cmd, regime, false);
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

  // The tape for this regime and command, its parameters set; on the flat
  // tape the section's temperature is its bound, a constant.
  taylor::Tape<S>& tape_for(const ThrustCommand& cmd, const Regime& regime, bool flat) {
    static const atmosphere::Region kNoAtmosphere{};
    const bool with_drag = fm_.atmosphere != nullptr && fm_.vehicle.drag;
    atmosphere::Region reg = with_drag ? fm_.atmosphere->region(regime.atmosphere) : kNoAtmosphere;
    if (flat) {
      reg.temperature_K.c[0] = temperature_bound(regime.atmosphere);
      reg.temperature_K.degree = 0;
    }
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
  S safety_state_, safety_limits_;  // exp(-0.7/(p-1)), in S and in double
  int flat_knot_ = -1;              // the flat tail's knot; -1: no flat tape
  bool with_drag_ = false;
  bool last_step_flat_ = false;
  std::map<TapeShape, std::unique_ptr<taylor::Tape<S>>> tapes_;
  std::vector<S> values_;
  std::vector<Event> stops_, events_;          // reused: no allocation a step
  struct BoundOf {
    bool valid = false;
    atmosphere::PolyT<double> poly;
    double lo_m = 0, hi_m = 0, bound_K = 0;
  };
  std::vector<BoundOf> temperature_bounds_;    // by region + 1
  taylor::FlightSeries<S> series_;
  const taylor::Tape<S>* current_ = nullptr;
  int last_tape_size_ = 0;
};

}  // namespace marsim
