#include "sim/propagators/rk_propagator.h"

#include <boost/numeric/odeint/stepper/controlled_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/generation.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_fehlberg78.hpp>
#include <cmath>
#include <stdexcept>

#include "sim/propagators/methods.h"
#include "sim/propagators/rk_dense.h"
#include "sim/rk/stepper.h"

namespace marsim {
namespace {

using rk::Vec;
using V7 = Vec<kStateSize>;

struct Rhs {
  const FlightModel* fm;
  const ThrustCommand* cmd;
  long* evals;
  void operator()(const V7& x, V7& dxdt, double t) {
    ++*evals;
    flight_rhs<double>(*fm, *cmd, t, x.data(), dxdt.data());
  }
};

double altitude_m(const FlightModel& fm, const V7& x) {
  return std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) - fm.planet.radius_m;
}

double mach_of(const FlightModel& fm, const V7& x) {
  double temp, rho;
  fm.atmosphere->eval(altitude_m(fm, x), temp, rho);
  const double w = fm.planet.omega_rad_s;
  const double gx = x[3] + w * x[1], gy = x[4] - w * x[0], gz = x[5];
  return std::sqrt(gx * gx + gy * gy + gz * gz) /
         std::sqrt(fm.atmosphere->gamma * fm.atmosphere->gas_constant_J_kgK * temp);
}

// The regime by value (atmosphere region, C_D segment) at a state.
Regime regime_at(const FlightModel& fm, const V7& x) {
  if (!fm.atmosphere || !fm.vehicle.drag) return {};
  return {fm.atmosphere->index(altitude_m(fm, x)), fm.drag.segment(mach_of(fm, x))};
}

// The stop events of a request, evaluated at states: zero on the event.
struct StopFunctions {
  const FlightModel* fm;
  std::vector<Event> events;
  double value(const V7& x, const Event& e) const {
    switch (e.quantity) {
      case Observable::kRadialRate: return x[0] * x[3] + x[1] * x[4] + x[2] * x[5] - e.level;
      case Observable::kAltitude: return altitude_m(*fm, x) - e.level;
      default: throw std::logic_error("Runge-Kutta stops watch altitude and r.v only");
    }
  }
  // The first stop (in the request's order) the step from x0 to x1 crosses.
  const Event* crossed(const V7& x0, const V7& x1) const {
    for (const Event& e : events)
      if (crosses(e, value(x0, e), value(x1, e))) return &e;
    return nullptr;
  }
};

// Shared driver: subclasses take an adaptive (or fixed) step and a plain
// step of a given size (for locating stops).
class RkPropagatorBase : public Propagator<double> {
 public:
  RkPropagatorBase(const FlightModel& fm, const RkOptions& opt) : fm_(fm), opt_(opt) {}

  Stop<double> propagate(const ThrustCommand& cmd, const double& t0, const State& x0,
                         const StopRequest& stop, StepObserver<double>* observer) override {
    Rhs f{&fm_, &cmd, &stats_.rhs_evals};
    const StopFunctions sf{&fm_, stop_events(stop)};
    double t = t0;
    V7 x = x0;
    if (!(dt_ > 0.0)) dt_ = initial_step();
    bool cut = false;
    last_t_ = HUGE_VAL;
    while (true) {
      if (t >= stop.t_end_s) return {t, x, StopReason::kTime};
      const double remaining = stop.t_end_s - t;
      bool clamp = dt_ >= remaining;
      double h = clamp ? remaining : dt_;
      const bool knots = opt_.stop_at_knots && fm_.atmosphere && fm_.vehicle.drag;
      if (knots && opt_.predict_knots) {
        const double tau = time_to_knot(t, x);
        if (tau < h) {
          h = tau;
          clamp = false;
          cut = true;
        }
      }
      const V7 x_start = x;
      const double t_start = t;
      if (!attempt(f, t, x, h)) {  // rejected: h holds the next try
        ++stats_.rejected;
        dt_ = h;
        if (!(dt_ > 1e-14 * std::max(1.0, std::abs(t))))
          throw StepFailure(name() + ": step size underflow at t = " + std::to_string(t));
        continue;
      }
      // attempt() advanced t and x and proposed the next step in h.
      if (clamp) t = stop.t_end_s;
      // A cut step's proposal only ever lengthens the next.
      if ((!clamp && !cut) || h > dt_) dt_ = h;
      cut = false;
      ++stats_.steps;
      if (knots) end_at_knot(f, t_start, x_start, t, x);
      if (knots && opt_.predict_knots) {
        last_t_ = t_start;
        last_mach_ = mach_of(fm_, x_start);
      }
      if (const Event* e = sf.crossed(x_start, x)) {
        auto g = [&](const V7& y) { return sf.value(y, *e); };
        locate(f, g, t_start, x_start, t - t_start, t, x);
        ++stats_.event_steps;
        publish_polynomials(cmd, t_start, x_start, t, x, observer);
        if (observer) observer->on_step(t, x);
        return {t, x, e->stop};
      }
      publish_polynomials(cmd, t_start, x_start, t, x, observer);
      if (observer) observer->on_step(t, x);
    }
  }

 protected:
  // Takes a step of size h from (t, x); on success advances t, x and sets h
  // to the proposed next step; on rejection leaves t, x and sets h to retry.
  virtual bool attempt(Rhs& f, double& t, V7& x, double& h) = 0;
  // Plain step of size h from (t, x) into out.
  virtual void plain_step(Rhs& f, double t, const V7& x, double h, V7& out) = 0;
  virtual double initial_step() const { return opt_.initial_step_s; }

  const FlightModel& fm_;
  RkOptions opt_;
  double dt_ = 0.0;

 private:
  // The step from (t0, x0) to (t1, x1) as its Hermite interpolant, to an
  // observer that wants it (rk_dense.h). Its RHS evaluations are made at and
  // between the step's integrated states, by their own counter
  // (dense_rhs_evals): nothing here changes the integration.
  void publish_polynomials(const ThrustCommand& cmd, double t0, const V7& x0, double t1, const V7& x1,
                           StepObserver<double>* observer) {
    if (!observer || !observer->wants_polynomials() || !(t1 > t0)) return;
    Rhs g{&fm_, &cmd, &stats_.dense_rhs_evals};
    const StepPolynomial kind = hermite_kind_for(name());
    const double h = t1 - t0;
    HermiteEnd a, b;
    a.x = x0;
    b.x = x1;
    g(x0, a.dxdt, t0);
    g(x1, b.dxdt, t1);
    if (kind == StepPolynomial::kHermite5) {
      const double d = difference_step_s(h);
      a.d2xdt2 = second_derivative(g, t0, x0, a.dxdt, d);
      b.d2xdt2 = second_derivative(g, t1, x1, b.dxdt, -d);
    }
    const std::vector<double> c = hermite_coefficients(kind, h, a, b);
    const int p = hermite_order(kind);
    std::array<const double*, kStateSize> rows;
    for (int i = 0; i < kStateSize; ++i) rows[i] = c.data() + i * (p + 1);
    observer->on_taylor_step(t0, h, p, rows, kind);
  }

  // Illinois regula falsi on the step size from the step start: the
  // smallest step that ends on g's far side. g(x0) and g(x) differ in sign.
  // With slack_s > 0 (knots, not stops) a point within slack_s of the zero
  // (at the bracket's mean rate) ends the search, on either side.
  template <class G>
  void locate(Rhs& f, const G& g, double t0, const V7& x0, double h, double& t, V7& x,
              double slack_s = 0.0) {
    double a = 0.0, b = h;
    double ga = g(x0), gb = g(x);
    V7 xb = x, xm;
    int side = 0;
    for (int it = 0; it < 80; ++it) {
      if (b - a <= 4e-16 * std::max(1.0, std::abs(t0 + b))) break;
      double m = (a * gb - b * ga) / (gb - ga);
      if (!(m > a && m < b)) m = 0.5 * (a + b);
      plain_step(f, t0, x0, m, xm);
      const double gm = g(xm);
      if (slack_s > 0 && std::abs(gm) < slack_s * std::abs(gb - ga) / (b - a)) {
        t = t0 + m;
        x = xm;
        return;
      }
      if (gm == 0.0) { b = m; xb = xm; break; }
      if ((gm > 0.0) == (ga > 0.0)) {
        a = m; ga = gm;
        if (side == -1) gb *= 0.5;
        side = -1;
      } else {
        b = m; gb = gm; xb = xm;
        if (side == +1) ga *= 0.5;
        side = +1;
      }
    }
    t = t0 + b;
    x = xb;
  }

  template <class G>
  static bool at_an_end(const G& g, const V7& x0, const V7& x1, double h) {
    const double g0 = g(x0), g1 = g(x1);
    const double rate = std::abs(g1 - g0) / h;
    return rate > 0.0 && std::min(std::abs(g0), std::abs(g1)) < kKnotSlack_s * rate;
  }

  // Time from (t, x) to the nearest bound of its regime, at the present
  // rate: the altitude's exactly (r.v/|r|), the Mach number's from the last
  // step. HUGE_VAL when moving away or too close to matter.
  double time_to_knot(double t, const V7& x) const {
    const Regime r = regime_at(fm_, x);
    const auto& atm = *fm_.atmosphere;
    double tau = HUGE_VAL;
    const double rn = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    const double alt = rn - fm_.planet.radius_m;
    const double alt_rate = (x[0] * x[3] + x[1] * x[4] + x[2] * x[5]) / rn;
    if (alt_rate > 0 && std::isfinite(atm.upper(r.atmosphere)))
      tau = std::min(tau, (atm.upper(r.atmosphere) - alt) / alt_rate);
    if (alt_rate < 0 && std::isfinite(atm.lower(r.atmosphere)))
      tau = std::min(tau, (atm.lower(r.atmosphere) - alt) / alt_rate);
    if (last_t_ < t) {
      const double m = mach_of(fm_, x);
      const double m_rate = (m - last_mach_) / (t - last_t_);
      if (m_rate > 0 && fm_.drag.upper(r.drag) > 0) tau = std::min(tau, (fm_.drag.upper(r.drag) - m) / m_rate);
      if (m_rate < 0 && r.drag > 0) tau = std::min(tau, (fm_.drag.lower(r.drag) - m) / m_rate);
    }
    return tau < kKnotSlack_s ? HUGE_VAL : tau;
  }

  double last_t_ = HUGE_VAL, last_mach_ = 0.0;

  // Whether g (a bound's g0 -> g1 over a step of h) is crossed at the
  // step's start, within the slack.
  static bool starts_on(double g0, double g1, double h) {
    const double rate = std::abs(g1 - g0) / h;
    return rate > 0.0 && std::abs(g0) < kKnotSlack_s * rate;
  }

  // The regime a step from x0 to x1 (regime r1) runs in after its start:
  // x0's, or when x0 lies within the slack short of bounds the step crosses
  // (the step before ended just short of them), the regime beyond them. So
  // a second bound the step crosses is located, not skipped.
  Regime regime_past_start(Regime r0, const Regime& r1, const V7& x0, const V7& x1, double h) const {
    const auto& atm = *fm_.atmosphere;
    while (r0.atmosphere != r1.atmosphere) {
      const bool up = r1.atmosphere > r0.atmosphere;
      const double bound = up ? atm.upper(r0.atmosphere) : atm.lower(r0.atmosphere);
      if (!starts_on(altitude_m(fm_, x0) - bound, altitude_m(fm_, x1) - bound, h)) break;
      r0.atmosphere += up ? 1 : -1;
    }
    while (r0.drag != r1.drag) {
      const bool up = r1.drag > r0.drag;
      const double knot = up ? fm_.drag.upper(r0.drag) : fm_.drag.lower(r0.drag);
      if (!starts_on(mach_of(fm_, x0) - knot, mach_of(fm_, x1) - knot, h)) break;
      r0.drag += up ? 1 : -1;
    }
    return r0;
  }

  // Ends the step from (t0, x0) to (t, x) at the first C_D knot or
  // atmosphere section bound it crosses, where the model's derivatives jump.
  void end_at_knot(Rhs& f, double t0, const V7& x0, double& t, V7& x) {
    const Regime r1 = regime_at(fm_, x);
    const Regime r0 = regime_past_start(regime_at(fm_, x0), r1, x0, x, t - t0);
    if (r0 == r1) return;
    double best_t = t;
    V7 best_x = x;
    // The crossing of g's zero, if the step crosses it inside, when earliest.
    auto earliest = [&](const auto& g) {
      if (at_an_end(g, x0, x, t - t0)) return;
      double tt = t;
      V7 xx = x;
      locate(f, g, t0, x0, t - t0, tt, xx, kKnotSlack_s);
      if (tt < best_t) { best_t = tt; best_x = xx; }
    };
    if (r1.atmosphere != r0.atmosphere) {
      const auto& atm = *fm_.atmosphere;
      const double bound = r1.atmosphere > r0.atmosphere ? atm.upper(r0.atmosphere) : atm.lower(r0.atmosphere);
      earliest([&](const V7& y) { return altitude_m(fm_, y) - bound; });
    }
    if (r1.drag != r0.drag) {
      const double knot = r1.drag > r0.drag ? fm_.drag.upper(r0.drag) : fm_.drag.lower(r0.drag);
      earliest([&](const V7& y) { return mach_of(fm_, y) - knot; });
    }
    t = best_t;
    x = best_x;
    ++stats_.event_steps;
  }
};

class GenericRk : public RkPropagatorBase {
 public:
  GenericRk(const FlightModel& fm, const RkOptions& opt, const rk::Tableau& tb)
      : RkPropagatorBase(fm, opt), stepper_(tb) {}
  std::string name() const override { return stepper_.tableau().name; }

 protected:
  bool attempt(Rhs& f, double& t, V7& x, double& h) override {
    const auto& tb = stepper_.tableau();
    V7 out;
    if (!tb.embedded()) {
      stepper_.step(f, t, x, h, out, nullptr);
      x = out;
      t += h;
      h = opt_.fixed_step_s;
      return true;
    }
    V7 err;
    stepper_.step(f, t, x, h, out, &err);
    const double e = rk::error_norm(err, x, stepper_.first_stage(), h, opt_.tolerance, opt_.tolerance);
    const double next = rk::next_step(h, e, tb.error_order);
    if (e > 1.0) { h = next; return false; }
    x = out;
    t += h;
    h = next;
    return true;
  }
  void plain_step(Rhs& f, double t, const V7& x, double h, V7& out) override {
    stepper_.step(f, t, x, h, out, nullptr);
  }
  double initial_step() const override {
    return stepper_.tableau().embedded() ? opt_.initial_step_s : opt_.fixed_step_s;
  }

 private:
  rk::Stepper<kStateSize> stepper_;
};

// Odeint's steppers copy members it leaves uninitialised until first use.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
class OdeintRkf78 : public RkPropagatorBase {
 public:
  using ErrorStepper = boost::numeric::odeint::runge_kutta_fehlberg78<V7>;
  using Controlled = boost::numeric::odeint::controlled_runge_kutta<ErrorStepper>;
  OdeintRkf78(const FlightModel& fm, const RkOptions& opt)
      : RkPropagatorBase(fm, opt),
        controlled_(boost::numeric::odeint::make_controlled(opt.tolerance, opt.tolerance,
                                                            ErrorStepper())) {}
  std::string name() const override { return "rkf78"; }

 protected:
  bool attempt(Rhs& f, double& t, V7& x, double& h) override {
    auto sys = [&f](const V7& xx, V7& dd, double tt) { f(xx, dd, tt); };
    const auto res = controlled_.try_step(sys, x, t, h);
    return res == boost::numeric::odeint::success;
  }
  void plain_step(Rhs& f, double t, const V7& x, double h, V7& out) override {
    auto sys = [&f](const V7& xx, V7& dd, double tt) { f(xx, dd, tt); };
    plain_.do_step(sys, x, t, out, h);
  }

 private:
  Controlled controlled_;
  ErrorStepper plain_;
};
#pragma GCC diagnostic pop

}  // namespace

bool is_rk_method(const std::string& m) {
  const MethodInfo* info = find_method(m);
  return info && info->runge_kutta;
}

bool is_fixed_step_method(const std::string& m) {
  const MethodInfo* info = find_method(m);
  return info && info->fixed_step;
}

std::unique_ptr<Propagator<double>> make_rk_propagator(const std::string& method,
                                                       const FlightModel& fm,
                                                       const RkOptions& opt) {
  if (!is_rk_method(method))
    throw std::invalid_argument("unknown Runge-Kutta method '" + method + "' (the methods: " + method_names() + ")");
  if (method == "rkf78") return std::make_unique<OdeintRkf78>(fm, opt);  // Odeint's stepper, not a tableau of sim/rk
  // The tableaux of sim/rk, each known by its own name.
  for (const rk::Tableau* t : {&rk::euler(), &rk::rk4(), &rk::rkf45(), &rk::rkf56(), &rk::dopri87()})
    if (t->name == method) return std::make_unique<GenericRk>(fm, opt, *t);
  throw std::logic_error("internal: the Runge-Kutta method '" + method + "' of methods.h has no tableau in sim/rk");
}

}  // namespace marsim
