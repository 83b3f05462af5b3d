// A guided Monte Carlo case is a mission: one that can reach the target
// ends on it (study/sweeps/mc_guided.sweep's own cases), one that cannot is
// a failure row that says why (propellant_exhausted, burn_limit).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>

#include "study/engine.h"
#include "study/ended_by.h"

using namespace marsim;
using namespace marsim::study;

namespace {

const std::string kSource = MARSIM_SOURCE_DIR;

std::map<std::string, std::string> row_of(const SweepSpec& sp, const CaseRow& row) {
  std::vector<std::string> names = csv_columns(sp), f;
  EXPECT_TRUE(csv_split(row.csv, &f));
  std::map<std::string, std::string> r;
  for (std::size_t i = 0; i < names.size() && i < f.size(); ++i) r[names[i]] = f[i];
  return r;
}

// The study's guided ascent (mc_guided.sweep's [set]) undispersed, Isp 2 %
// low, with the dry mass and burn time given.
SweepSpec guided_sweep(const std::string& dry_kg, const std::string& burn_s) {
  return parse_sweep_string("[sweep]\nscenario = " + kSource + "/scenarios/mars_guided.ini\n[set]\n"
                            "guidance.cutoff_apoapsis_km = 390.351908696\nvehicle.isp_s = 250.88\n"
                            "vehicle.dry_mass_kg = " + dry_kg + "\nburn.duration_s = " + burn_s + "\n", "g.sweep");
}

}  // namespace

// Samples of the study's own sweep, sample 865 among them (thrust 2.7 %
// low: the former 142.5 s burn cap ended it with 6 kg of propellant left,
// far short of 390 km): each reaches 390 km to 1 km, propellant to spare.
TEST(GuidedMonteCarlo, AReachableDispersedCaseEndsOnTarget) {
  const SweepSpec sp = parse_sweep_file(kSource + "/study/sweeps/mc_guided.sweep");
  for (long i : {0L, 1L, 865L}) {
    const CaseRow row = run_case(sp, case_at(sp, i), nullptr);
    const auto r = row_of(sp, row);
    EXPECT_TRUE(row.ok) << i << ": " << r.at("ended_by") << " " << r.at("message");
    EXPECT_EQ(r.at("ended_by"), "apoapsis") << i;
    EXPECT_LT(std::abs(std::stod(r.at("apoapsis_km")) - 390.0), 1.0) << i;
    EXPECT_GT(std::stod(r.at("mass_end_kg")), 55.33) << i;
    if (i == 865) {
      EXPECT_LT(std::stod(r.at("vehicle.thrust_N")), 0.975 * 3560) << "the draw of sample 865 changed";
      EXPECT_GT(std::stod(r.at("t_burnout_s")), 142.5);
    }
  }
}

// Without the reserve (dry mass 65.33 kg) and 2 % less Isp the propellant
// runs out before the apoapsis target: a failure row, short of 390 km; with
// a burn cap of 140 s the cap ends it: a failure row too.
TEST(GuidedMonteCarlo, AnUnreachableCaseIsAFailureRow) {
  for (const auto& [sp, word] : {std::pair{guided_sweep("65.33", "1000"), "propellant_exhausted"},
                                  std::pair{guided_sweep("55.33", "140"), "burn_limit"}}) {
    const CaseRow row = run_case(sp, case_at(sp, 0), nullptr);
    const auto r = row_of(sp, row);
    EXPECT_FALSE(row.ok) << word;
    EXPECT_EQ(r.at("ended_by"), word) << r.at("message");
    EXPECT_LT(std::stod(r.at("apoapsis_km")), 389.0) << word;
  }
}

// The set flies a tank 10 kg larger at the same lift-off mass, so the
// chapter tells success at the scenario's own load from each case's ascent
// propellant (scripts/results/mc.py): at that load (dry mass 65.33 kg, the
// scenario's) a case whose ascent burned less flies to the same cut-off (to
// the cut-off prediction's rounding: its last horizon ends at the smaller
// tank's end), and one whose ascent burned more runs out (sample 3:
// 202.073 kg of the 202.07 kg load).
TEST(GuidedMonteCarlo, AtTheScenariosOwnLoadACaseSucceedsWhenItsAscentFits) {
  const SweepSpec reserve = parse_sweep_file(kSource + "/study/sweeps/mc_guided.sweep");
  SweepSpec own = reserve;
  own.sets.push_back("vehicle.dry_mass_kg=65.33");  // the later --set wins
  own.set_origins.push_back("test");
  const double load_kg = 267.4 - 65.33;
  int fits = 0, not_fits = 0;
  for (long i : {0L, 1L, 2L, 3L}) {
    const auto a = row_of(reserve, run_case(reserve, case_at(reserve, i), nullptr));
    const auto b = row_of(own, run_case(own, case_at(own, i), nullptr));
    ASSERT_EQ(a.at("ended_by"), "apoapsis") << i;
    if (std::stod(a.at("propellant_kg")) <= load_kg) {
      ++fits;
      EXPECT_EQ(b.at("ended_by"), "apoapsis") << i;
      EXPECT_NEAR(std::stod(b.at("propellant_kg")), std::stod(a.at("propellant_kg")), 1e-5) << i;
      EXPECT_NEAR(std::stod(b.at("apoapsis_km")), std::stod(a.at("apoapsis_km")), 1e-3) << i;
    } else {
      ++not_fits;
      EXPECT_EQ(b.at("ended_by"), "propellant_exhausted") << i;
    }
  }
  EXPECT_EQ(fits, 3);
  EXPECT_EQ(not_fits, 1);
}
