#include "study/run_case.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "guidance/fly.h"
#include "guidance/guidance.h"
#include "sim/flight/run.h"
#include "sim/flight/solve.h"
#include "sim/flight/summary.h"
#include "sim/model/reference_frames.h"
#include "sim/scenario/scenario.h"
#include "sim/text/number_text.h"
#include "study/ended_by.h"
#include "study/nominal.h"

namespace marsim::study {
namespace {

using Clock = std::chrono::steady_clock;

// Ends a flight that runs past the case's wall-clock limit: checked at
// every accepted step, it throws out of the propagation.
struct WallLimitExceeded : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class WallLimit : public StepObserver<double> {
 public:
  WallLimit(Clock::time_point start, double limit_s) : start_(start), limit_s_(limit_s) {}
  void on_step(const double&, const State&) override {
    if (limit_s_ > 0 && std::chrono::duration<double>(Clock::now() - start_).count() > limit_s_)
      throw WallLimitExceeded("the case ran past its wall-clock limit of " + num(limit_s_) + " s");
  }
  StepObserver<double>* get() { return limit_s_ > 0 ? this : nullptr; }
  static std::string num(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", v);
    return b;
  }

 private:
  Clock::time_point start_;
  double limit_s_;
};

double norm3(double a, double b, double c) { return std::sqrt(a * a + b * b + c * c); }

double target_km(const SweepSpec& sp, const FlightSetup& s) {
  if (sp.target_apoapsis_km > 0) return sp.target_apoapsis_km;
  if (s.scenario.target.apoapsis_km) return *s.scenario.target.apoapsis_km;
  throw ConfigError(origin_of(sp, "mode") + ": mode = solve needs [sweep] target_apoapsis_km or the scenario's [target] apoapsis_km");
}

// Re-solves the case's solve_key for the target apoapsis, every trial
// under the wall-clock limit. burn.eps_deg is set in the prepared flight;
// any other key is set in the case's scenario text, in memory.
SolveResult solve_case(const SweepSpec& sp, const ScenarioText& text, const FlightSetup& base,
                       WallLimit* limit, AtmosphereCache* atm) {
  const double km = target_km(sp, base);
  if (sp.solve_key == "burn.eps_deg")
    return solve_eps_for_apoapsis(base, km, {}, [&](const FlightSetup& s) {
      return guidance::fly_scenario(s, 0.0, limit->get());
    });
  guidance::SolveOptions o;
  o.observer = limit->get();
  o.atmosphere = atm;
  o.asked_by = sp.path + ": [sweep] solve_key";
  return guidance::solve_key_for_apoapsis(text, sp.solve_key, km, o);
}

ReferenceCache::End reference_end(const FlightSetup& s, double tol) {
  ReferenceCache::End e;
  try {
    const FlightResult<quad> ref = run_reference(s, tol);
    for (int i = 0; i < kStateSize; ++i) e.x[i] = static_cast<double>(ref.coast_end.x[i]);
    e.ok = true;
  } catch (const std::exception& ex) {
    e.error = std::string("reference: ") + ex.what();
  }
  return e;
}

// A case's flight as it ended: its setup (re-made with the solved value),
// the run, what solving took, how it ended and why.
struct Flown {
  std::optional<FlightSetup> setup;
  std::optional<RunResult> run;
  double solved = NAN;
  int simulations = 0;
  std::string ended_by, message;
};

// mode = solve: re-solves the case and re-makes its setup with the solved
// value. A solve without solution ends the case "no_solution"; the wall
// limit and scenario errors go on to fly_case.
void solve_and_remake(const SweepSpec& sp, const ScenarioText& text, WallLimit* limit, AtmosphereCache* atm,
                      Flown* fl) {
  try {
    SolveResult sol = solve_case(sp, text, *fl->setup, limit, atm);
    fl->solved = sol.value;
    fl->simulations = sol.simulations;
    fl->run = std::move(sol.run);
    if (sp.solve_key == "burn.eps_deg") {
      fl->setup->scenario.burn.eps_deg = fl->solved;
      fl->setup->burn_command.eps_rad = fl->solved * kDegToRad;
    } else {
      fl->setup = prepare_flight(text.load({sp.solve_key + "=" + round_trip_text(fl->solved)}), atm);
    }
    fl->ended_by = to_string(fl->run->flight.ended_by);
  } catch (const WallLimitExceeded&) {
    throw;
  } catch (const ConfigError&) {
    throw;
  } catch (const std::runtime_error& e) {
    fl->ended_by = "no_solution";
    fl->message = e.what();
  }
}

// Flies the case (or solves it) under its wall-clock limit; never throws:
// a case past its limit ends "wall_limit", any other failure "error".
Flown fly_case(const SweepSpec& sp, const std::vector<std::string>& sets, WallLimit* limit, AtmosphereCache* atm) {
  Flown fl;
  try {
    fl.setup = prepare_flight(sp.scenario.load(sets), atm);  // the case, made in memory
    if (sp.mode == SweepMode::kSolve) {
      solve_and_remake(sp, sp.scenario.with(sets), limit, atm, &fl);
    } else {
      fl.run = guidance::fly_scenario(*fl.setup, 0.0, limit->get());
      fl.ended_by = to_string(fl.run->flight.ended_by);
    }
  } catch (const WallLimitExceeded& e) {
    fl.ended_by = "wall_limit";
    fl.message = e.what();
    fl.run.reset();
  } catch (const guidance::TargetOutOfReach& e) {  // the case's inputs put the target beyond the vehicle
    fl.ended_by = "unreachable";
    fl.message = e.what();
    fl.run.reset();
  } catch (const std::exception& e) {
    fl.ended_by = "error";
    fl.message = e.what();
    fl.run.reset();
  }
  return fl;
}

// With [sweep] reference: the distance of the case's end position from the
// float128 reference's [m], shared by every method of the point; NaN
// without one (a failed reference is said in the message).
double error_vs_reference(const SweepSpec& sp, const std::vector<std::string>& sets, ReferenceCache* refs,
                          Flown* fl) {
  if (!(sp.reference && fl->run && fl->setup)) return NAN;
  const FlightSetup& s = *fl->setup;
  auto compute = [&] { return reference_end(s, sp.reference_tolerance); };
  std::string key;
  for (const auto& o : sets)
    if (o.rfind("integrator.", 0) != 0) key += o + "\n";
  if (!std::isnan(fl->solved)) key += sp.solve_key + "=" + round_trip_text(fl->solved);
  const ReferenceCache::End ref = refs ? refs->get(key, compute) : compute();
  if (!ref.ok) {
    fl->message += (fl->message.empty() ? "" : "; ") + ref.error;
    return NAN;
  }
  const State& x = fl->run->flight.coast_end.x;
  return norm3(x[0] - ref.x[0], x[1] - ref.x[1], x[2] - ref.x[2]);
}

// The case's own columns: its numbers, axis values, draws, method and
// tolerance (the scenario's when the case sets none) and how it ended.
std::vector<std::string> case_fields(const SweepSpec& sp, const Case& c, const Flown& fl) {
  std::vector<std::string> f{std::to_string(c.index), std::to_string(c.point)};
  for (const auto& v : c.values) f.push_back(v);
  if (sp.samples > 0) f.push_back(std::to_string(c.sample));
  for (const auto& v : c.draws) f.push_back(v);
  f.push_back(c.method.empty() && fl.setup ? fl.setup->scenario.integrator.method : c.method);
  f.push_back(c.tolerance.empty() && fl.setup ? round_trip_text(fl.setup->scenario.integrator.tolerance) : c.tolerance);
  f.push_back(fl.ended_by);
  return f;
}

// The flight's columns, apoapsis_km to wall_s (empty without a flight);
// d_propellant_kg against the sweep's nominal (empty without one).
void append_flight_fields(const SweepSpec& sp, const Flown& flown, double error_m, std::vector<std::string>* f) {
  if (!(flown.run && flown.setup)) {
    for (int i = 0; i < 28; ++i) f->push_back("");
    return;
  }
  const FlightSetup& setup = *flown.setup;
  const auto& fl = flown.run->flight;
  const State& xb = fl.burnout.x;
  const State& xe = fl.coast_end.x;
  const double apo = apoapsis_km(setup, *flown.run);
  const double R = setup.scenario.planet.radius_m;
  const Derived db = derive(fl.burnout.t, xb, setup.scenario.planet, nullptr);
  const double ascent_kg = ascent_propellant_kg(setup, fl);
  const double total_kg = ascent_kg + fl.circularisation.propellant_kg;
  const std::size_t d_at = f->size() + 8;  // d_propellant_kg's field
  for (double v : {std::abs(apo) == 1e9 ? NAN : apo, inclination_deg(xe), fl.burnout.t, fl.coast_end.t, ascent_kg,
                   fl.circularisation.dv_m_s, fl.circularisation.propellant_kg, total_kg,
                   total_kg - sp.nominal_total_propellant_kg, (norm3(xb[0], xb[1], xb[2]) - R) * 1e-3,
                   norm3(xb[3], xb[4], xb[5]), db.flight_path_deg, xe[0], xe[1], xe[2], xe[3], xe[4], xe[5], xe[6]})
    f->push_back(round_trip_text(v));
  if (std::isnan(sp.nominal_total_propellant_kg)) (*f)[d_at] = "";
  f->push_back(std::isnan(flown.solved) ? "" : round_trip_text(flown.solved));
  f->push_back(std::to_string(flown.simulations));
  for (long v : {fl.stats.steps, fl.stats.rejected, fl.stats.rhs_evals, fl.stats.event_steps})
    f->push_back(std::to_string(v));
  // The fitted atmosphere's sections at the launch site (0: vacuum).
  f->push_back(std::to_string(setup.atmosphere ? setup.atmosphere->num_sections() : 0));
  f->push_back(std::isnan(error_m) ? "" : round_trip_text(error_m));
  f->push_back(round_trip_text(flown.run->wall_s));
}

// With [sweep] reference (the sweeps that compare integrators): the steps
// of each phase (sim/flight/setup.h, StepPhase) and their mean, shortest
// and longest length [s]; empty without a flight, the lengths empty for a
// phase without steps.
void append_phase_fields(const Flown& flown, std::vector<std::string>* f) {
  for (int p = 0; p < kStepPhases; ++p) {
    if (!flown.run) {
      f->insert(f->end(), 4, "");
      continue;
    }
    const PhaseSteps& ps = flown.run->flight.steps_by_phase[p];
    f->push_back(std::to_string(ps.steps));
    for (double v : {ps.mean_s(), ps.min_s, ps.max_s}) f->push_back(ps.steps ? round_trip_text(v) : "");
  }
}

constexpr const char* kSingular =
    "singular: the launch velocity is vertical, where the gimbal-mode thrust angles (measured from the velocity's "
    "vertical plane) are undefined: the flight is whatever the integrator's first steps make of it";

// Why a row is not a result of the sweep, "" when it is (docs/sweeps.md,
// the reason column): an end the scenario does not plan (its ended_by word),
// or `singular`, a fixed gimbal-mode burn launched straight up.
std::string reason_of(const Flown& fl, bool ok) {
  if (!ok) return fl.ended_by;
  const Scenario& sc = fl.setup->scenario;
  if (sc.guidance.mode == GuidanceMode::kFixed && sc.burn.mode == ThrustMode::kGimbal && sc.launch.flight_path_deg == 90.0)
    return "singular";
  return "";
}

}  // namespace

void fly_nominal(SweepSpec* sp) {
  const long i = nominal_case(*sp);
  if (i < 0) return;
  SweepSpec plain = *sp;
  plain.reference = false;  // the propellant does not depend on it
  plain.nominal_total_propellant_kg = NAN;
  AtmosphereCache atm;
  const CaseRow row = run_case(plain, case_at(plain, i), nullptr, &atm);
  if (!row.ok || !std::isfinite(row.total_propellant_kg))
    throw ConfigError(origin_of(*sp, "nominal") + ": [sweep] nominal: the nominal (case " + std::to_string(i) +
                      ") ended " + row.ended_by + ", not as its scenario plans: no row to measure d_propellant_kg against");
  sp->nominal_total_propellant_kg = row.total_propellant_kg;
}

std::vector<std::string> csv_columns(const SweepSpec& sp) {
  std::vector<std::string> c{"case", "point"};
  for (const Axis& a : sp.axes) c.push_back(a.key);
  if (sp.samples > 0) c.push_back("sample");
  for (const Dispersion& d : sp.dispersions) c.push_back(d.key);
  for (const char* n : {"method", "tolerance", "ended_by", "reason", "apoapsis_km", "inclination_deg", "t_burnout_s",
                        "t_end_s", "propellant_kg", "circularisation_dv_m_s", "circularisation_propellant_kg",
                        "total_propellant_kg", "d_propellant_kg", "burnout_altitude_km", "burnout_speed_m_s", "burnout_fpa_deg",
                        "r_end_x_m", "r_end_y_m", "r_end_z_m", "v_end_x_m_s", "v_end_y_m_s", "v_end_z_m_s",
                        "mass_end_kg", "solved_value", "simulations", "steps", "rejected", "evaluations",
                        "event_steps", "atm_sections", "error_vs_reference_m", "wall_s", "case_wall_s", "message"})
    c.push_back(n);
  if (sp.reference)
    for (const char* p : kStepPhaseNames)
      for (const char* n : {"steps_", "mean_step_", "min_step_", "max_step_"})
        c.push_back(std::string(n) + p + (n[0] == 's' ? "" : "_s"));
  if (sp.timing_columns)
    for (const char* n : {"cpu_s_min", "cpu_s_spread"}) c.push_back(n);
  return c;
}

bool is_timing_column(const std::string& name) {
  return name == "wall_s" || name == "case_wall_s" || name == "cpu_s_min" || name == "cpu_s_spread";
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) {
    if (ch == '"') q += "\"\"";
    else if (ch == '\n' || ch == '\r') q += ' ';
    else q += ch;
  }
  return q + "\"";
}

bool csv_split(const std::string& row, std::vector<std::string>* fields) {
  fields->assign(1, "");
  bool quoted = false;
  for (std::size_t i = 0; i < row.size(); ++i) {
    const char ch = row[i];
    if (quoted) {
      if (ch != '"') fields->back() += ch;
      else if (i + 1 < row.size() && row[i + 1] == '"') fields->back() += row[++i];
      else if (i + 1 < row.size() && row[i + 1] != ',') return false;  // text after the closing quote
      else quoted = false;
    } else if (ch == ',') {
      fields->emplace_back();
    } else if (ch == '"' && fields->back().empty()) {
      quoted = true;
    } else if (ch == '"' || ch == '\r' || ch == '\n') {
      return false;  // a quote inside an unquoted field; a line break
    } else {
      fields->back() += ch;
    }
  }
  return !quoted;
}

CaseRow run_case(const SweepSpec& sp, const Case& c, ReferenceCache* refs, AtmosphereCache* atm,
                 std::optional<FlightSetup>* flown) {
  const auto start = Clock::now();
  WallLimit limit(start, sp.case_wall_limit_s);
  std::vector<std::string> sets;
  Flown fl;
  try {
    sets = case_sets(sp, c);
    fl = fly_case(sp, sets, &limit, atm);
  } catch (const Unreachable& e) {  // heading = inclination: no direct ascent reaches the plane
    fl.ended_by = "unreachable";
    fl.message = e.what();
  }
  CaseRow row;
  row.index = c.index;
  row.ended_by = fl.ended_by;
  row.ok = fl.run && fl.setup && planned(*fl.setup, row.ended_by);
  const std::string reason = reason_of(fl, row.ok);
  if (reason == "singular") fl.message += (fl.message.empty() ? "" : "; ") + std::string(kSingular);
  const double error_m = error_vs_reference(sp, sets, refs, &fl);
  const double case_wall_s = std::chrono::duration<double>(Clock::now() - start).count();

  std::vector<std::string> f = case_fields(sp, c, fl);
  f.push_back(reason);
  append_flight_fields(sp, fl, error_m, &f);
  if (fl.run && fl.setup) {
    row.wall_s = fl.run->wall_s;
    row.total_propellant_kg = ascent_propellant_kg(*fl.setup, fl.run->flight) + fl.run->flight.circularisation.propellant_kg;
  }
  f.push_back(round_trip_text(case_wall_s));
  f.push_back(fl.message);
  if (sp.reference) append_phase_fields(fl, &f);
  for (std::size_t i = 0; i < f.size(); ++i) row.csv += (i ? "," : "") + csv_field(f[i]);
  if (flown) *flown = fl.run ? std::move(fl.setup) : std::nullopt;
  return row;
}

}  // namespace marsim::study
