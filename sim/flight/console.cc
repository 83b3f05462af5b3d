#include "sim/flight/console.h"

#include <cmath>
#include <cstdio>

#include "sim/flight/run.h"
#include "sim/flight/summary.h"
#include "sim/model/reference_frames.h"
#include "sim/propagators/rk_propagator.h"

namespace marsim {
namespace {

void print_point(const char* label, const PhaseEnd<double>& p, const FlightSetup& s, const char* why = nullptr) {
  const Derived d = derive(p.t, p.x, s.scenario.planet, s.model.atmosphere);
  std::printf("  %-10s t = %10.3f s  h = %9.3f km  V = %8.2f m/s  FPA = %8.4f deg  m = %8.3f kg  (%s)\n",
              label, p.t, d.altitude_km, d.inertial_speed_m_s, d.flight_path_deg, p.x[6],
              why ? why : to_string(p.reason));
}

// A fixed step is coarse for the flight when halving it moves the coast's
// end by more than 0.1% of the climb (end altitude over the launch
// altitude, at least 10 m). Checked by flying once more at half the step;
// the fixed-angle flight only (a guided one has its guidance outside this
// library: the check is left to the user).
void check_fixed_step(const FlightSetup& s, const RunResult& r) {
  const double h_s = s.scenario.integrator.fixed_step_s;
  if (s.scenario.guidance.mode != GuidanceMode::kFixed) {
    std::printf("  notice: %s steps at a fixed %g s; not checked for a guided flight: compare a run with "
                "--set integrator.fixed_step_s=%g\n", r.method.c_str(), h_s, h_s / 2);
    return;
  }
  FlightSetup half = s;
  half.scenario.integrator.fixed_step_s = h_s / 2;
  const RunResult rh = run_flight(half);
  const auto alt_km = [&](const PhaseEnd<double>& p) {
    return derive(p.t, p.x, s.scenario.planet, s.model.atmosphere).altitude_km;
  };
  const double at_h = alt_km(r.flight.coast_end), at_half = alt_km(rh.flight.coast_end);
  const double bound_km = std::max(1e-3 * std::abs(at_half - s.scenario.launch.altitude_km), 0.01);
  if (!(std::abs(at_h - at_half) <= bound_km))
    std::printf("  warning: %s's fixed step %g s is coarse for this flight: at %g s the coast ends at "
                "h = %.3f km, not %.3f km (halving the step must move it by less than %.3f km, 0.1%% of "
                "the climb); set a smaller [integrator] fixed_step_s, or an adaptive method\n",
                r.method.c_str(), h_s, h_s / 2, at_half, at_h, bound_km);
}

// One column stands for the atmosphere everywhere: every position is
// "clamped" to it, as expected. Said once, here.
void note_one_column(const FlightSetup& s) {
  if (!s.grid || s.grid->latitudes().size() != 1 || s.grid->longitudes().size() != 1) return;
  std::printf("  notice: the atmosphere table is one column (lat %.4f, lon %.4f); it stands for the "
              "atmosphere everywhere, so every position is clamped to it\n",
              s.grid->latitudes()[0], s.grid->longitudes()[0]);
}

}  // namespace

void print_summary(const FlightSetup& s, const RunResult& r) {
  const auto& f = r.flight;
  const bool fixed = is_fixed_step_method(r.method);
  if (fixed)
    std::printf("%s: %s, fixed step %g s\n", s.scenario.name.c_str(), r.method.c_str(),
                s.scenario.integrator.fixed_step_s);
  else
    std::printf("%s: %s, tolerance %g\n", s.scenario.name.c_str(), r.method.c_str(), r.tolerance);
  const bool as_planned = planned(s.scenario.coast, f.ended_by);
  if (!f.ended_in_burn) print_point("burn-out", f.burnout, s);
  print_point(f.ended_by == EndedBy::kImpact                     ? "impact"
              : !as_planned                                     ? "end"
              : s.scenario.coast.until == CoastUntil::kApoapsis ? "apoapsis"
                                                                : "coast end",
              f.coast_end, s, as_planned ? nullptr : to_string(f.ended_by));
  // Propellant: the mass lost to burn-out less the dry mass dropped at staging.
  const double dropped_kg = dropped_dry_kg(s, f);
  std::printf("  ascent propellant %.4f kg", ascent_propellant_kg(s, f));
  if (dropped_kg > 0) std::printf(" (stage dry mass dropped: %.4f kg)", dropped_kg);
  // Circularised only at a planned end, and with gravity (no orbit without).
  if (f.circularised)
    std::printf("; circularisation dV %.4f m/s (plane change %.4f deg), propellant %.4f kg",
                f.circularisation.dv_m_s, f.circularisation.plane_change_deg, f.circularisation.propellant_kg);
  else if (s.scenario.planet.mu_m3_s2 > 0)
    std::printf("; no circularisation");
  std::printf("\n");
  if (!as_planned)
    std::printf("  ended by %s%s%s (not the scenario's plan)\n", to_string(f.ended_by),
                f.end_detail.empty() ? "" : ": ", f.end_detail.c_str());
  std::printf("  steps %ld, rejected %ld, rhs evaluations %ld, event-ended steps %ld, wall %.6f s\n",
              f.stats.steps, f.stats.rejected, f.stats.rhs_evals, f.stats.event_steps, r.wall_s);
  note_one_column(s);
  if (fixed) check_fixed_step(s, r);
}

void print_compare(const RunResult& a, const RunResult& b) {
  std::printf("comparison %s vs %s (thesis 6.3.6): difference a-b and quotient a/b\n",
              a.method.c_str(), b.method.c_str());
  const char* names[] = {"x", "y", "z", "vx", "vy", "vz", "m"};
  for (int which = 0; which < 2; ++which) {
    const auto& pa = which == 0 ? a.flight.burnout : a.flight.coast_end;
    const auto& pb = which == 0 ? b.flight.burnout : b.flight.coast_end;
    std::printf("  %s (t %.9f vs %.9f s)\n", which == 0 ? "burn-out" : "coast end", pa.t, pb.t);
    for (int i = 0; i < kStateSize; ++i)
      std::printf("    %-2s %24.16e %24.16e  diff %11.3e  quotient %.16f\n", names[i], pa.x[i],
                  pb.x[i], pa.x[i] - pb.x[i], pb.x[i] != 0 ? pa.x[i] / pb.x[i] : NAN);
  }
}

void print_validation(const FlightSetup& s, const SolveResult& sol) {
  const auto& rep = s.scenario.reported;
  const auto& f = sol.run.flight;
  const Derived d = derive(f.burnout.t, f.burnout.x, s.scenario.planet, s.model.atmosphere);
  const double mdot_prop = s.scenario.vehicle.mass_flow_kg_s() * s.burn_end_s;
  std::printf("validation of %s against %s\n", s.scenario.name.c_str(),
              rep.source.empty() ? "(no source)" : rep.source.c_str());
  std::printf("  %-32s %14s %14s\n", "quantity", "given", "computed");
  auto row = [](const char* name, std::optional<double> given, double computed) {
    if (given) std::printf("  %-32s %14.4f %14.4f\n", name, *given, computed);
    else std::printf("  %-32s %14s %14.4f\n", name, "-", computed);
  };
  row("thrust elevation eps_T [deg]", rep.eps_deg, sol.value);
  row("thrust azimuth psi_T [deg]", rep.psi_deg, s.scenario.burn.psi_deg);
  row("propellant [kg]", rep.propellant_kg, s.scenario.vehicle.mass_kg - f.burnout.x[6]);
  std::printf("  %-32s %14s %14.4f\n", "  T/(g0 Isp) x burn time [kg]", "", mdot_prop);
  row("burn-out FPA [deg]", rep.burnout_fpa_deg, d.flight_path_deg);
  row("circularisation dV [m/s]", rep.circularisation_dv_m_s, f.circularisation.dv_m_s);
  row("ascent time [s]", rep.ascent_time_s, f.coast_end.t);
  std::printf("  apoapsis reached %.6f km MOLA with %d simulations\n", sol.apoapsis_km,
              sol.simulations);
}


void print_reference_errors(const RunResult& run, const FlightResult<quad>& ref) {
  std::printf("float128 TSI reference: relative error of %s\n", run.method.c_str());
  for (int which = 0; which < 2; ++which) {
    const auto& p = which == 0 ? run.flight.burnout : run.flight.coast_end;
    const auto& q = which == 0 ? ref.burnout : ref.coast_end;
    double dr = 0, rr = 0, dv = 0, vv = 0;
    for (int i = 0; i < 3; ++i) {
      const double qr = static_cast<double>(q.x[i]), qv = static_cast<double>(q.x[i + 3]);
      dr += (p.x[i] - qr) * (p.x[i] - qr); rr += qr * qr;
      dv += (p.x[i + 3] - qv) * (p.x[i + 3] - qv); vv += qv * qv;
    }
    std::printf("  %-10s position %.3e  velocity %.3e  time %.3e s\n",
                which == 0 ? "burn-out" : "coast end", std::sqrt(dr / rr), std::sqrt(dv / vv),
                p.t - static_cast<double>(q.t));
  }
}

void warn_above_table(const char* program, const FlightSetup& s, const RunResult& r) {
  if (r.flight.ended_by == EndedBy::kAboveTable) return;  // an error, said as the flight's end
  const std::string w = above_table_warning(s.scenario.atmosphere.tables, r.flight.above_table);
  if (!w.empty()) std::fprintf(stderr, "%s: warning: %s\n", program, w.c_str());
}

}  // namespace marsim
