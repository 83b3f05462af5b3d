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
