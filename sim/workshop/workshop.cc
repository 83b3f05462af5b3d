#include "sim/workshop/workshop.h"

#include <cmath>
#include <complex>
#include <set>

#include "sim/rk/stepper.h"
#include "sim/scenario/section_reader.h"
#include "sim/taylor/integrator.h"

namespace marsim {

bool is_workshop_scenario(Ini& ini) {
  IniValue* v = ini.find("scenario", "problem");
  if (!v) return false;
  if (v->text == "flight") return false;
  if (v->text == "decay" || v->text == "shm") {
    v->used = false;  // read again by parse_workshop
    return true;
  }
  throw ConfigError(v->origin + ": [scenario] problem: " + in_quotes(v->text) + " is not flight, decay or shm");
}

namespace {

std::string g(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", x);
  return b;
}

// |R(z)| of one step of y' = z y: Euler 1 + z, RK4 the Taylor polynomial of e^z.
double amplification(const std::string& method, std::complex<double> z) {
  if (method == "euler") return std::abs(1.0 + z);
  return std::abs(1.0 + z + z * z / 2.0 + z * z * z / 6.0 + z * z * z * z / 24.0);
}

// What makes a problem impossible to run (docs/model.md, "Validation
// rules"): more than 1e6 fixed steps (each one a row); a span of more than
// 1e5 natural time scales (lambda t_end or omega t_end: TSI's steps are a
// fraction of one); a fixed-step method whose amplification over the run
// overflows a double (the unstable Euler of a stiff decay).
void check_runnable(Ini& ini, const WorkshopProblem& p) {
  const bool decay = p.kind == "decay";
  const std::string sec = decay ? "decay" : "shm";
  SectionReader rd(ini, sec);
  const double rate = decay ? std::log(2.0) / p.half_life : p.omega;
  if (rate * p.t_end > 1e5)
    rd.bad(decay ? "half_life" : "omega_rad_s", std::string("gives ") + (decay ? "ln 2 t_end / half_life" : "omega t_end_s") +
                                                    " = " + g(rate * p.t_end) + " natural time scales, more than 1e5");
  if (p.method == "tsi") return;
  SectionReader ig(ini, "integrator");
  // The step's line, or without one, t_end's.
  auto refuse = [&](const std::string& what) {
    if (ig.has("fixed_step_s")) ig.bad("fixed_step_s", "s " + what);
    rd.bad(decay ? "t_end" : "t_end_s", "with the default fixed_step_s of " + g(p.step_s) + " s " + what);
  };
  const double steps = std::ceil(p.t_end / p.step_s - 1e-9);
  if (steps > 1e6) refuse("takes " + g(steps) + " steps to t_end, more than 1e6");
  const double h = p.t_end / steps;
  const std::complex<double> z = decay ? std::complex<double>(-rate * h, 0) : std::complex<double>(0, rate * h);
  const double growth = steps * std::log(amplification(p.method, z));
  if (growth > 600)
    refuse("makes " + p.method + " multiply the solution by " + g(amplification(p.method, z)) + " a step, e^" +
           g(growth) + " over the run: beyond a double");
}

}  // namespace

const KeyTable& workshop_scenario_keys() {
  static const KeyTable table{
      {"scenario", {"name", "problem"}},
      {"integrator", {"method", "fixed_step_s", "tolerance"}},
      {"decay", {"half_life", "n0", "t_end"}},
      {"shm", {"omega_rad_s", "x0", "v0", "t_end_s"}},
  };
  return table;
}

WorkshopProblem parse_workshop(Ini& ini) {
  // lo < x <= hi.
  auto num = [&](const std::string& s, const std::string& k, double def, bool required, double lo, double hi) {
    SectionReader rd(ini, s);
    if (!rd.has(k)) {
      if (required) throw ConfigError(ini.where(s) + ": [" + s + "] " + k + ": missing required key");
      return def;
    }
    return rd.number(k, def, {lo, hi, true});
  };
  WorkshopProblem p;
  p.kind = ini.get("scenario", "problem").text;
  if (IniValue* v = ini.find("scenario", "name")) p.name = v->text;
  if (p.name.empty()) p.name = p.kind;
  p.method = "rk4";
  if (IniValue* v = ini.find("integrator", "method")) {
    if (v->text != "euler" && v->text != "rk4" && v->text != "tsi")
      throw ConfigError(v->origin + ": [integrator] method: " + in_quotes(v->text) + " is not euler, rk4 or tsi");
    p.method = v->text;
  }
  p.step_s = num("integrator", "fixed_step_s", p.step_s, false, 0, 1e9);
  // Below 1e-18 the TSI cannot meet the tolerance in double precision.
  p.tolerance = num("integrator", "tolerance", p.tolerance, false, 1e-18, 1e-2);
  if (p.kind == "decay") {
    p.half_life = num("decay", "half_life", p.half_life, true, 0, 1e12);
    p.n0 = num("decay", "n0", p.n0, false, 0, 1e30);
    p.t_end = num("decay", "t_end", 0, true, 0, 1e12);
  } else {
    p.omega = num("shm", "omega_rad_s", p.omega, true, 0, 1e9);
    p.x0 = num("shm", "x0", p.x0, false, -1e12, 1e12);
    p.v0 = num("shm", "v0", p.v0, false, -1e12, 1e12);
    p.t_end = num("shm", "t_end_s", 0, true, 0, 1e12);
  }
  check_runnable(ini, p);
  std::set<std::string> known;
  for (const auto& [section, keys] : workshop_scenario_keys()) known.insert(section);
  ini.reject_unused(known);
  ini.check_asked_within(workshop_scenario_keys());
  return p;
}

std::vector<WorkshopRow> run_workshop(const WorkshopProblem& p) {
  const bool decay = p.kind == "decay";
  const double lambda = std::log(2.0) / p.half_life;
  const int n = decay ? 1 : 2;
  auto analytic = [&](double t) -> std::vector<double> {
    if (decay) return {p.n0 * std::exp(-lambda * t)};
    const double w = p.omega;
    return {p.x0 * std::cos(w * t) + p.v0 / w * std::sin(w * t),
            -p.x0 * w * std::sin(w * t) + p.v0 * std::cos(w * t)};
  };
  std::vector<double> x = decay ? std::vector<double>{p.n0} : std::vector<double>{p.x0, p.v0};
  std::vector<WorkshopRow> rows{{0.0, x, analytic(0.0)}};
  if (p.method == "tsi") {
    taylor::Tape<double> tape(n);
    using E = taylor::Expr<double>;
    if (decay) {
      tape.set_deriv(0, (-lambda * E::var(&tape, 0)).node_on(&tape));
    } else {
      tape.set_deriv(0, E::var(&tape, 1).node_on(&tape));
      tape.set_deriv(1, (-(p.omega * p.omega) * E::var(&tape, 0)).node_on(&tape));
    }
    taylor::Integrator<double> ti(tape, p.tolerance);
    double t = 0;
    while (t < p.t_end) {
      const double left = p.t_end - t;
      const auto r = ti.step(t, x, left);
      if (r.h == left) t = p.t_end;
      rows.push_back({t, x, analytic(t)});
    }
    return rows;
  }
  const rk::Tableau& tb = p.method == "euler" ? rk::euler() : rk::rk4();
  const long steps = std::lround(std::ceil(p.t_end / p.step_s - 1e-9));
  const double h = p.t_end / steps;
  if (decay) {
    rk::Stepper<1> st(tb);
    auto f = [&](const rk::Vec<1>& y, rk::Vec<1>& d, double) { d[0] = -lambda * y[0]; };
    rk::Vec<1> y{x[0]}, out;
    for (long i = 0; i < steps; ++i) {
      st.step(f, i * h, y, h, out, nullptr);
      y = out;
      rows.push_back({(i + 1) * h, {y[0]}, analytic((i + 1) * h)});
    }
  } else {
    rk::Stepper<2> st(tb);
    const double w2 = p.omega * p.omega;
    auto f = [&](const rk::Vec<2>& y, rk::Vec<2>& d, double) { d[0] = y[1]; d[1] = -w2 * y[0]; };
    rk::Vec<2> y{x[0], x[1]}, out;
    for (long i = 0; i < steps; ++i) {
      st.step(f, i * h, y, h, out, nullptr);
      y = out;
      rows.push_back({(i + 1) * h, {y[0], y[1]}, analytic((i + 1) * h)});
    }
  }
  return rows;
}

}  // namespace marsim
