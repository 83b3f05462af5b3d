#include "sim/workshop/workshop.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <set>

#include "sim/rk/stepper.h"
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
  throw ConfigError(v->origin + ": [scenario] problem: '" + v->text + "' is not flight, decay or shm");
}

WorkshopProblem parse_workshop(Ini& ini) {
  auto num = [&](const std::string& s, const std::string& k, double def, bool required, double lo, double hi) {
    IniValue* v = ini.find(s, k);
    if (!v) {
      if (required) throw ConfigError(ini.where(s) + ": [" + s + "] " + k + ": missing required key");
      return def;
    }
    char* e = nullptr;
    errno = 0;
    const double x = std::strtod(v->text.c_str(), &e);
    if (v->text.empty() || *e != '\0' || errno == ERANGE || !std::isfinite(x))
      throw ConfigError(v->origin + ": [" + s + "] " + k + ": '" + v->text + "' is not a number");
    if (!(x > lo && x <= hi))
      throw ConfigError(v->origin + ": [" + s + "] " + k + ": " + v->text + " is out of range");
    return x;
  };
  WorkshopProblem p;
  p.kind = ini.get("scenario", "problem").text;
  if (IniValue* v = ini.find("scenario", "name")) p.name = v->text;
  if (p.name.empty()) p.name = p.kind;
  p.method = "rk4";
  if (IniValue* v = ini.find("integrator", "method")) {
    if (v->text != "euler" && v->text != "rk4" && v->text != "tsi")
      throw ConfigError(v->origin + ": [integrator] method: '" + v->text + "' is not euler, rk4 or tsi");
    p.method = v->text;
  }
  p.step_s = num("integrator", "fixed_step_s", p.step_s, false, 0, 1e9);
  p.tolerance = num("integrator", "tolerance", p.tolerance, false, 0, 1e-2);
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
  ini.reject_unused({"scenario", "integrator", "decay", "shm"});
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
