#include "sim/propagators/make_propagator.h"

#include <atomic>
#include <stdexcept>

#include "sim/isa/isa.h"
#include "sim/propagators/compiled/flight_series.h"
#include "sim/propagators/isa_entry.h"
#include "sim/propagators/rk_propagator.h"
#include "sim/propagators/tsi_propagator.h"
#include "sim/taylor/series.h"

namespace marsim {

IntegratorSpec reference_spec(double tolerance) {
  IntegratorSpec s;
  s.method = "tsi";
  s.tolerance = tolerance;
  return s;
}

namespace {

std::atomic<long> made_count{0};  // make_here calls: which copy made a run's propagators (tests)

// The propagators of this copy (this file is compiled once per ISA, cmake/MarsimIsa.cmake).
template <class S>
Propagators<S> make_here(const IntegratorSpec& spec, const FlightModel& model) {
  ++made_count;
  Propagators<S> p;
  if (spec.method == "tsi") {
    TsiOptions o;
    o.tolerance = spec.tolerance;
    o.order = spec.order;
    o.rule = spec.step_rule;
    o.engine = spec.tsi_compiled ? taylor::Engine::kCompiled : taylor::Engine::kInterpreter;
    p.main = std::make_unique<TsiPropagator<S>>(model, o);
    if (spec.prephase_s > 0) {
      if constexpr (std::is_same_v<S, double>) {
        RkOptions ro;
        ro.tolerance = 1e-15;
        p.prephase = make_rk_propagator("rkf78", model, ro);
        p.prephase_s = spec.prephase_s;
      } else {
        throw std::invalid_argument("the Runge-Kutta pre-phase runs in double precision only");
      }
    }
    return p;
  }
  if constexpr (std::is_same_v<S, double>) {
    RkOptions ro;
    ro.tolerance = spec.tolerance;
    ro.fixed_step_s = spec.fixed_step_s;
    ro.stop_at_knots = spec.rk_stop_at_knots;
    ro.predict_knots = spec.rk_predict_knots;
    p.main = make_rk_propagator(spec.method, model, ro);
    return p;
  } else {
    throw std::invalid_argument("method '" + spec.method + "' runs in double precision only");
  }
}

// This copy's interpreter on `tape` (IsaEntry::interpret).
[[maybe_unused]] void interpret_here(const taylor::Tape<double>& tape, double t0, const double* x0, int order,
                                     double* out) {
  taylor::Series<double> s(&tape, order);
  s.compute(t0, x0, order);
  for (int n = 0; n < tape.size(); ++n)
    for (int k = 0; k <= order; ++k) out[static_cast<size_t>(n) * (order + 1) + k] = s.coeffs(n)[k];
}

}  // namespace

#ifndef MARSIM_ISA_VARIANT
// The baseline copy: the spec's ISA chosen here, and flown by its copy.
template <class S>
Propagators<S> make_propagators(const IntegratorSpec& spec, const FlightModel& model) {
  const isa::Isa which = isa::resolve(spec.isa);  // std::invalid_argument: the scenario reader checked it
  if (which == isa::Isa::kBaseline) return make_here<S>(spec, model);
  const IsaEntry* e = isa_entry(which);
  if (e == nullptr) throw std::logic_error(std::string("no linked copy of the propagators for ") + isa::name(which));
  if constexpr (std::is_same_v<S, double>) return e->make_double(spec, model);
  else return e->make_quad(spec, model);
}

template Propagators<double> make_propagators<double>(const IntegratorSpec&, const FlightModel&);
template Propagators<quad> make_propagators<quad>(const IntegratorSpec&, const FlightModel&);
#endif

}  // namespace marsim

#ifdef MARSIM_ISA_VARIANT
// This copy's entry, the one symbol of its object that keeps its name.
#define MARSIM_ISA_CAT2(a, b) a##b
#define MARSIM_ISA_CAT(a, b) MARSIM_ISA_CAT2(a, b)
extern "C" const marsim::IsaEntry* MARSIM_ISA_CAT(marsim_isa_entry_, MARSIM_ISA_VARIANT)() {
  namespace tc = marsim::taylor::compiled;
  static const marsim::IsaEntry entry{MARSIM_ISA_VARIANT_NAME,
                                      &marsim::make_here<double>,
                                      &marsim::make_here<marsim::quad>,
                                      &tc::CompiledSeries::num_compiled,
                                      &tc::CompiledSeries::num_fallbacks,
                                      &tc::num_kernels,
                                      &tc::kernel,
                                      [] { return marsim::made_count.load(); },
                                      &marsim::interpret_here};
  return &entry;
}
#endif
