// Each instruction set's copy of the propagators (cmake/MarsimIsa.cmake):
// a spec's isa flies in its own copy, Runge-Kutta and TSI alike, and the
// copies agree with each other and with the float128 reference.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "sim/flight/run.h"
#include "sim/flight/setup.h"
#include "sim/isa/isa.h"
#include "sim/propagators/isa_entry.h"

namespace marsim {
namespace {

const std::string kWoolley = std::string(MARSIM_SOURCE_DIR) + "/scenarios/mars_woolley.ini";

FlightSetup woolley(const std::string& isa, const std::string& method) {
  return prepare_flight(load_scenario(kWoolley, {"integrator.isa=" + isa, "integrator.method=" + method}));
}

// The ISAs of this build that this CPU runs.
std::vector<isa::Isa> runnable() {
  std::vector<isa::Isa> out;
  for (isa::Isa i : isa::built())
    if (isa::cpu_supports(i)) out.push_back(i);
  return out;
}

std::map<isa::Isa, long> made_by_copies() {
  std::map<isa::Isa, long> n;
  for (isa::Isa i : isa::kAllIsas)
    if (const IsaEntry* e = isa_entry(i)) n[i] = e->num_made();
  return n;
}

// Largest relative difference of position and velocity (each as a vector).
template <class A, class B>
double rel_diff(const A& a, const B& b) {
  double worst = 0;
  for (int part = 0; part < 2; ++part) {
    double d = 0, n = 0;
    for (int k = 0; k < 3; ++k) {
      const double x = static_cast<double>(a[3 * part + k]), y = static_cast<double>(b[3 * part + k]);
      d += (x - y) * (x - y);
      n += y * y;
    }
    worst = std::max(worst, std::sqrt(d / n));
  }
  return worst;
}

TEST(IsaCopies, EveryBuiltIsaHasItsCopyAndTheBaselineIsTheLibrary) {
  EXPECT_EQ(isa_entry(isa::Isa::kBaseline), nullptr);
  for (isa::Isa i : {isa::Isa::kX86_64_V3, isa::Isa::kX86_64_V4}) {
    const IsaEntry* e = isa_entry(i);
    EXPECT_EQ(e != nullptr, isa::is_built(i)) << isa::name(i);
    if (e) {
      EXPECT_STREQ(e->isa, isa::name(i));
    }
  }
}

// The copy that makes a flight's propagators is the spec's ISA's: the
// baseline makes them in the library itself (no copy's count moves), any
// other ISA in its copy (its count alone moves), for TSI and RKF78.
TEST(IsaCopies, AFlightFliesInItsIsasCopy) {
  for (isa::Isa i : runnable())
    for (const char* method : {"tsi", "rkf78"}) {
      const FlightSetup s = woolley(isa::name(i), method);
      const auto before = made_by_copies();
      run_flight(s);
      const auto after = made_by_copies();
      for (const auto& [copy, n] : after)
        EXPECT_EQ(n - before.at(copy), copy == i ? 1 : 0) << method << " at " << isa::name(i) << ", copy "
                                                          << isa::name(copy);
    }
}

// The ISAs differ in rounding only (FMA contraction, vector code): the
// same flight at tolerance 1e-12 ends within 1e-10 relative of itself in
// every other ISA (TSI: the same steps; the difference is rounding carried
// through 110 steps), and each within 1e-8 of the float128 reference (the
// tolerance's own error, amplified through the coast to the apoapsis, is
// about 2e-9: docs/tsi.md). RKF78 ends within 1e-6 of the reference.
TEST(IsaCopies, EndStatesAgreeAcrossIsasAndWithTheReference) {
  const std::vector<isa::Isa> isas = runnable();
  if (isas.size() < 2) GTEST_SKIP() << "one ISA this CPU runs in this build";
  const FlightResult<quad> ref = run_reference(woolley("baseline", "tsi"));
  for (const char* method : {"tsi", "rkf78"}) {
    std::vector<RunResult> runs;
    for (isa::Isa i : isas) runs.push_back(run_flight(woolley(isa::name(i), method)));
    for (size_t k = 0; k < runs.size(); ++k) {
      const double bound = std::string(method) == "tsi" ? 1e-8 : 1e-6;
      EXPECT_LT(rel_diff(runs[k].flight.coast_end.x, ref.coast_end.x), bound) << method << " " << isa::name(isas[k]);
      if (std::string(method) != "tsi" || k == 0) continue;
      EXPECT_LT(rel_diff(runs[k].flight.burnout.x, runs[0].flight.burnout.x), 1e-10) << isa::name(isas[k]);
      EXPECT_LT(rel_diff(runs[k].flight.coast_end.x, runs[0].flight.coast_end.x), 1e-10) << isa::name(isas[k]);
      EXPECT_EQ(runs[k].flight.stats.steps, runs[0].flight.stats.steps);
    }
  }
}

}  // namespace
}  // namespace marsim
