// The sweep engine: axes and cases, the ordered and resumable CSV, rows the
// same for any number of workers, failed cases as rows.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "guidance/fly.h"
#include "sim/flight/solve.h"
#include "sim/scenario/scenario.h"
#include "study/engine.h"
#include "study/ended_by.h"
#include "study/inputs.h"
#include "study/nominal.h"
#include "testing/text_files.h"

using namespace marsim;
using namespace marsim::study;

namespace {

using marsim::test::read_text;

const std::string kScenarios = std::string(MARSIM_SOURCE_DIR) + "/scenarios/";

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("marsim_study_" + std::to_string(::getpid()) + "_" + name)).string();
}

std::vector<std::string> split(const std::string& line) {  // no quoted fields in these tests
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string f; std::getline(ss, f, ',');) out.push_back(f);
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

// Rows as column -> value maps (header first).
std::vector<std::map<std::string, std::string>> table(const std::string& text) {
  std::stringstream ss(text);
  std::string line;
  std::getline(ss, line);
  const auto header = split(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(ss, line)) {
    const auto f = split(line);
    std::map<std::string, std::string> r;
    for (std::size_t i = 0; i < header.size() && i < f.size(); ++i) r[header[i]] = f[i];
    rows.push_back(r);
  }
  return rows;
}

// The file with the timing columns blanked.
std::string without_timing(const std::string& text, const SweepSpec& sp) {
  const auto cols = csv_columns(sp);
  std::stringstream ss(text), out;
  for (std::string line; std::getline(ss, line);) {
    auto f = split(line);
    for (std::size_t i = 0; i < cols.size() && i < f.size(); ++i)
      if (is_timing_column(cols[i]) && f[0] != "case") f[i] = "-";
    for (std::size_t i = 0; i < f.size(); ++i) out << (i ? "," : "") << f[i];
    out << "\n";
  }
  return out.str();
}

SweepSpec coast_sweep(const std::string& axes) {
  return parse_sweep_string("[sweep]\nscenario = " + kScenarios + "coast_only.ini\n[axes]\n" + axes, "t.sweep");
}

}  // namespace

TEST(AxisValues, RangeIncludesItsEndAndPrintsShortDecimals) {
  const auto v = axis_values("0:90:5", "f:1");
  ASSERT_EQ(v.size(), 19u);
  EXPECT_EQ(v.front(), "0");
  EXPECT_EQ(v.back(), "90");
  const auto w = axis_values("0.1:2:0.1", "f:1");
  ASSERT_EQ(w.size(), 20u);
  EXPECT_EQ(w[2], "0.3");  // not 0.30000000000000004
  EXPECT_EQ(w.back(), "2");
  EXPECT_EQ(axis_values("-0.6:0.5:0.1", "f:1")[6], "0");  // not 1.11022302462516e-16
}

TEST(AxisValues, LogarithmicRangeHasNPerDecade) {
  const auto v = axis_values("1e-4:1:10/decade", "f:1");
  ASSERT_EQ(v.size(), 41u);
  EXPECT_DOUBLE_EQ(std::stod(v[10]), 1e-3);
  EXPECT_DOUBLE_EQ(std::stod(v.back()), 1.0);
}

TEST(AxisValues, ListsAndErrorsNameTheLine) {
  EXPECT_EQ(axis_values("1, 2 ,3", "f:1"), (std::vector<std::string>{"1", "2", "3"}));
  try {
    parse_sweep_string("[sweep]\nscenario = " + kScenarios + "coast_only.ini\n[axes]\nlaunch.heading_deg = 0:x:5\n", "s.ini");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("s.ini:4"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_sweep_string("[sweep]\nmode = fast\n", "s.ini"), ConfigError);
  EXPECT_THROW(parse_sweep_string("[sweep]\nscenario = /nonexistent.ini\n", "s.ini"), ConfigError);
  EXPECT_THROW(parse_sweep_string("[sweep]\nscenario = " + kScenarios + "coast_only.ini\nmethods = tsi, rkf99\n", "s"), ConfigError);
}

TEST(Cases, EveryCombinationOnceFirstAxisSlowest) {
  SweepSpec sp = coast_sweep("launch.heading_deg = 0, 90, 180\nlaunch.altitude_km = 300, 400\n");
  sp.methods = {"tsi", "rkf78"};
  sp.tolerances = {"1e-9", "1e-12"};
  ASSERT_EQ(num_points(sp), 6);
  ASSERT_EQ(num_cases(sp), 24);
  std::set<std::string> seen;
  for (long i = 0; i < num_cases(sp); ++i) {
    const Case c = case_at(sp, i);
    EXPECT_EQ(c.point, i / 4);
    seen.insert(c.values[0] + c.values[1] + c.method + c.tolerance);
  }
  EXPECT_EQ(seen.size(), 24u);
  EXPECT_EQ(case_at(sp, 0).values[0], "0");
  EXPECT_EQ(case_at(sp, 23).values[0], "180");
  EXPECT_EQ(case_at(sp, 4).values[1], "400");
  EXPECT_EQ(case_at(sp, 1).tolerance, "1e-12");
  EXPECT_EQ(case_at(sp, 2).method, "rkf78");
}

TEST(Cases, ABadAxisKeyOrValueNamesTheSweepFileLine) {
  SweepSpec sp = coast_sweep("launch.heading_dgr = 0, 90\n");
  try {
    check_sweep(sp);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("t.sweep:4"), std::string::npos) << e.what();
  }
  EXPECT_THROW(check_sweep(coast_sweep("launch.latitude_deg = 0, 200\n")), ConfigError);
}

TEST(OrderedRows, WritesInCaseOrderWhateverTheOrderOfCompletion) {
  const std::string path = temp_path("ordered.csv");
  {
    CsvFile out(path, "case", false);
    OrderedRows rows(0);
    long failed = 0;
    rows.put(CaseRow{2, true, "", "2"});
    EXPECT_EQ(rows.write_ready(out, std::chrono::milliseconds(0), &failed), 0);
    rows.put(CaseRow{0, false, "impact", "0"});
    EXPECT_EQ(rows.write_ready(out, std::chrono::milliseconds(0), &failed), 1);
    rows.put(CaseRow{1, true, "", "1"});
    EXPECT_EQ(rows.write_ready(out, std::chrono::milliseconds(0), &failed), 2);
    EXPECT_EQ(failed, 1);
    out.close();
  }
  EXPECT_EQ(read_text(path), "case\n0\n1\n2\n");
  std::filesystem::remove(path);
}

TEST(CsvFile, ResumeKeepsCompleteRowsAndDropsATruncatedOne) {
  const std::string path = temp_path("resume.csv");
  { std::ofstream(path) << "case,x\n0,a\n1,b\n2,trunc"; }
  {
    CsvFile out(path, "case,x", true);
    EXPECT_EQ(out.rows_present(), 2);
    out.write_row("2,c");
    out.close();
  }
  EXPECT_EQ(read_text(path), "case,x\n0,a\n1,b\n2,c\n");
  EXPECT_THROW(CsvFile(path, "case,y", true), std::runtime_error);  // another sweep's file
  { std::ofstream(path) << "case,x\n0,a\n5,b\n"; }
  EXPECT_THROW(CsvFile(path, "case,x", true), std::runtime_error);  // not in case order
  std::filesystem::remove(path);
}

TEST(CsvField, QuotesCommasAndQuotes) {
  EXPECT_EQ(csv_field("plain"), "plain");
  EXPECT_EQ(csv_field("a, \"b\""), "\"a, \"\"b\"\"\"");
  EXPECT_EQ(csv_field("two\nlines"), "\"two lines\"");
}

TEST(EndedBy, TheFlightsOwnEndAndWhetherItWasThePlan) {
  FlightSetup s;
  s.scenario.coast.until = CoastUntil::kApoapsis;
  RunResult r;
  r.flight.ended_by = EndedBy::kApoapsis;
  EXPECT_EQ(std::string(to_string(r.flight.ended_by)), "apoapsis");
  EXPECT_TRUE(planned(s, "apoapsis"));
  r.flight.ended_by = EndedBy::kMaxTime;
  EXPECT_EQ(std::string(to_string(r.flight.ended_by)), "max_time");
  EXPECT_FALSE(planned(s, "max_time"));
  EXPECT_FALSE(planned(s, "impact"));
  EXPECT_FALSE(planned(s, "wall_limit"));
  s.scenario.coast.until = CoastUntil::kImpact;
  EXPECT_TRUE(planned(s, "impact"));
  for (CoastUntil u : {CoastUntil::kApoapsis, CoastUntil::kAltitude, CoastUntil::kTime, CoastUntil::kImpact}) {
    s.scenario.coast.until = u;
    EXPECT_FALSE(planned(s, "target_unreachable"));
  }
}

// Runs sweep sp locally into a temporary CSV (removed): its totals and rows.
std::vector<std::map<std::string, std::string>> sweep_rows(const SweepSpec& sp, const std::string& name, int workers,
                                                           SweepTotals* tot) {
  const std::string path = temp_path(name);
  {
    CsvFile out(path, csv_header(sp), false);
    SweepOptions opt;
    opt.workers = workers;
    opt.progress = false;
    *tot = run_local(sp, out, opt);
  }
  auto rows = table(read_text(path));
  std::filesystem::remove(path);
  return rows;
}

// A guided case whose target is out of reach in flight (the lunar module
// with a heavy dry mass and a target speed it cannot make) is a row ended
// target_unreachable, counted as failed: not an "error", not a gap.
TEST(RunLocal, AnUnreachableGuidanceTargetIsARowNotAnError) {
  SweepSpec sp = parse_sweep_string("[sweep]\nscenario = " + kScenarios + "lunar_ascent.ini\n[axes]\n"
                                    "vehicle.dry_mass_kg = 1400\nguidance.target_horizontal_speed_m_s = 3500\n",
                                    "t.sweep");
  SweepTotals tot;
  const auto rows = sweep_rows(sp, "unreachable.csv", 1, &tot);
  EXPECT_EQ(tot.run, 1);
  EXPECT_EQ(tot.failed, 1);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].at("ended_by"), "target_unreachable");
}

// Engine off, no drag: the end state does not depend on the mass (the
// equivalence principle), and the engine must not make it so.
TEST(RunLocal, MassDoesNotChangeAVacuumCoast) {
  SweepSpec sp = coast_sweep("vehicle.mass_kg = 50, 100, 400\n");
  SweepTotals tot;
  const auto rows = sweep_rows(sp, "mass.csv", 2, &tot);
  EXPECT_EQ(tot.run, 3);
  EXPECT_EQ(tot.failed, 0);
  ASSERT_EQ(rows.size(), 3u);
  for (const auto& r : rows) {
    EXPECT_EQ(r.at("ended_by"), "time");
    EXPECT_EQ(r.at("r_end_x_m"), rows[0].at("r_end_x_m"));
    EXPECT_EQ(r.at("v_end_z_m_s"), rows[0].at("v_end_z_m_s"));
    EXPECT_DOUBLE_EQ(std::stod(r.at("t_end_s")), 20.0);  // [coast] until = time_s=20
  }
}

TEST(RunLocal, SameFileForOneAndTwoWorkersAndAfterResume) {
  SweepSpec sp = coast_sweep("launch.heading_deg = 0:330:30\n");
  sp.methods = {"tsi", "rkf78"};
  const std::string a = temp_path("w1.csv"), b = temp_path("w2.csv");
  SweepOptions opt;
  opt.progress = false;
  opt.workers = 1;
  { CsvFile out(a, csv_header(sp), false); run_local(sp, out, opt); }
  // Two workers, resumed from a file cut inside its sixth row.
  const std::string full = read_text(a);
  std::size_t cut = 0;
  for (int nl = 0; nl < 6; ++nl) cut = full.find('\n', cut) + 1;
  { std::ofstream(b, std::ios::binary) << full.substr(0, cut + 10); }
  opt.workers = 2;
  opt.resume = true;
  {
    CsvFile out(b, csv_header(sp), true);
    EXPECT_EQ(out.rows_present(), 5);
    const SweepTotals tot = run_local(sp, out, opt);
    EXPECT_EQ(tot.resumed, 5);
    EXPECT_EQ(tot.run, 24 - 5);
  }
  EXPECT_EQ(table(full).size(), 24u);
  EXPECT_EQ(without_timing(read_text(b), sp), without_timing(full, sp));
  std::filesystem::remove(a);
  std::filesystem::remove(b);
}

// The row of a case is what flying its scenario with its overrides gives.
TEST(RunCase, RowIsTheScenarioFlownWithTheCaseOverrides) {
  SweepSpec sp = parse_sweep_string("[sweep]\nscenario = " + kScenarios + "mars_woolley.ini\nmethods = rkf78\n"
                                    "[axes]\nlaunch.heading_deg = 80\n", "w.sweep");
  const CaseRow row = run_case(sp, case_at(sp, 0), nullptr);
  const FlightSetup s = prepare_flight(load_scenario(kScenarios + "mars_woolley.ini",
                                                     {"launch.heading_deg=80", "integrator.method=rkf78"}));
  const RunResult r = guidance::fly_scenario(s);
  const auto rows = table(csv_header(sp) + "\n" + row.csv + "\n");
  EXPECT_EQ(std::stod(rows[0].at("apoapsis_km")), apoapsis_km(s, r));
  EXPECT_EQ(std::stol(rows[0].at("steps")), r.flight.stats.steps);
  EXPECT_EQ(rows[0].at("method"), "rkf78");
  EXPECT_EQ(rows[0].at("ended_by"), "apoapsis");
  EXPECT_EQ(std::stod(rows[0].at("propellant_kg")), s.x0[6] - r.flight.burnout.x[6]);
}

TEST(RunCase, SolveModeReachesTheTarget) {
  SweepSpec sp = parse_sweep_string("[sweep]\nscenario = " + kScenarios + "mars_woolley.ini\nmode = solve\n"
                                    "target_apoapsis_km = 300\n", "w.sweep");
  const CaseRow row = run_case(sp, case_at(sp, 0), nullptr);
  const auto rows = table(csv_header(sp) + "\n" + row.csv + "\n");
  EXPECT_EQ(rows[0].at("ended_by"), "apoapsis");
  EXPECT_NEAR(std::stod(rows[0].at("apoapsis_km")), 300.0, 1e-3);
  EXPECT_GT(std::stoi(rows[0].at("simulations")), 2);
}

TEST(SweepFile, ASolveKeyTheScenarioLacksNamesTheSweepFileLine) {
  try {
    parse_sweep_string("[sweep]\nscenario = " + kScenarios + "mars_woolley.ini\nmode = solve\n"
                       "solve_key = launch.flight_path_dgr\ntarget_apoapsis_km = 300\n", "w.sweep");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("w.sweep:4"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("launch.flight_path_dgr"), std::string::npos) << e.what();
  }
  // An axis may give the value the solve starts from (mars_woolley.ini has
  // no [guidance] section).
  EXPECT_NO_THROW(parse_sweep_string("[sweep]\nscenario = " + kScenarios + "mars_woolley.ini\nmode = solve\n"
                                     "solve_key = guidance.period_s\n[axes]\nguidance.period_s = 1, 2\n", "w.sweep"));
  EXPECT_THROW(parse_sweep_string("[sweep]\nscenario = " + kScenarios + "mars_woolley.ini\nmode = solve\n"
                                  "solve_key = guidance.period_s\n", "w.sweep"),
               ConfigError);
}

// The scenario is read once, with the sweep file: its cases (hold and
// heading derived, the solve's every trial) are made in memory, so they fly
// the same with the file gone.
TEST(RunCase, CasesAndSolveTrialsAreMadeWithoutReadingTheScenarioAgain) {
  const std::string copy = temp_path("once.ini");
  std::filesystem::copy_file(kScenarios + "mars_woolley.ini", copy, std::filesystem::copy_options::overwrite_existing);
  const std::string head = "[sweep]\nscenario = " + copy + "\n";
  const std::vector<std::string> sweeps{
      head + "mode = solve\nsolve_key = burn.duration_s\ntarget_apoapsis_km = 300\n",
      head + "hold = propellant\nheading = inclination\n[set]\ntarget.inclination_deg = 30\n[axes]\nvehicle.thrust_N = *0.9, 1.1\n"};
  std::vector<SweepSpec> specs;
  std::vector<std::string> rows_with_file;
  for (const std::string& text : sweeps) {
    specs.push_back(parse_sweep_string(text, "once.sweep"));
    for (long i = 0; i < num_cases(specs.back()); ++i) rows_with_file.push_back(run_case(specs.back(), case_at(specs.back(), i), nullptr).csv);
  }
  std::filesystem::remove(copy);
  std::size_t k = 0;
  for (const SweepSpec& sp : specs) {
    EXPECT_NO_THROW(check_sweep(sp));
    for (long i = 0; i < num_cases(sp); ++i, ++k) {
      const CaseRow row = run_case(sp, case_at(sp, i), nullptr);
      const auto rows = table(csv_header(sp) + "\n" + row.csv + "\n");
      EXPECT_NE(rows[0].at("ended_by"), "error") << row.csv;  // (thrust 0.9 with the held propellant impacts)
      EXPECT_EQ(without_timing(row.csv, sp), without_timing(rows_with_file.at(k), sp));
    }
  }
  const auto solved = table(csv_header(specs[0]) + "\n" + run_case(specs[0], case_at(specs[0], 0), nullptr).csv + "\n");
  EXPECT_NEAR(std::stod(solved[0].at("apoapsis_km")), 300.0, 1e-3);
  EXPECT_GT(std::stoi(solved[0].at("simulations")), 2);
}

// The sweep file goes through the scenarios' INI reader: its errors name the
// file and line, the new ones (bytes, names, a repeated section, a scenario
// file that does not parse) too.
TEST(SweepFile, TheIniReadersErrorsNameTheSweepFileLine) {
  const std::string head = "[sweep]\nscenario = " + kScenarios + "coast_only.ini\n";
  const std::string bad_scenario = temp_path("bad.ini");
  std::ofstream(bad_scenario) << "[vehicle]\nthrust_N 5\n";
  const std::vector<std::pair<std::string, std::string>> files{
      {head + "[axes]\nlaunch.heading_deg = 0, \x01\n", "b.sweep:4: a control byte 0x01"},
      {head + "[axes]\nlaunch heading = 0\n", "b.sweep:4: [axes] key 'launch heading' is not a name"},
      {head + "[set]\nlaunch.heading_deg = 1\n[set]\n", "b.sweep:5: duplicate section [set] (first at b.sweep:3)"},
      {head + "[axes]\nlaunch.heading_deg = \n", "b.sweep:4: [axes] launch.heading_deg: empty value"},
      {head + "[sweep]\n", "b.sweep:3: duplicate section [sweep] (first at b.sweep:1)"},
      {head + "[grid]\n", "b.sweep:3: unknown section [grid] (sweep, set, axes, dispersions)"},
      {head + "[axes]\nlaunch.heading_deg = 1\nlaunch.heading_deg = 2\n",
       "b.sweep:5: [axes] launch.heading_deg: duplicate key (first at b.sweep:4)"},
      {"[sweep]\nscenario = " + bad_scenario + "\n", "b.sweep:2: [sweep] scenario: " + bad_scenario + ":2: expected 'key = value'"},
      {"[axes]\nlaunch.heading_deg = 1\n", "b.sweep: no [sweep] section"},
  };
  for (const auto& [text, expect] : files) {
    try {
      parse_sweep_string(text, "b.sweep");
      ADD_FAILURE() << "no error for " << text;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(expect), std::string::npos) << e.what();
    }
  }
  std::filesystem::remove(bad_scenario);
}

TEST(RunCase, ACaseOverItsWallLimitIsARowWithItsReason) {
  SweepSpec sp = parse_sweep_string("[sweep]\nscenario = " + kScenarios + "mars_woolley.ini\n"
                                    "case_wall_limit_s = 1e-9\n", "w.sweep");
  const CaseRow row = run_case(sp, case_at(sp, 0), nullptr);
  EXPECT_FALSE(row.ok);
  EXPECT_EQ(row.ended_by, "wall_limit");
  EXPECT_NE(row.csv.find("wall-clock limit"), std::string::npos);
}

TEST(AxisValues, FactorsScaleTheScenariosOwnValue) {
  const SweepSpec sp = parse_sweep_string(
      "[sweep]\nscenario = " + kScenarios + "coast_only.ini\n[axes]\nvehicle.thrust_N = *0.5:1.5:0.5\n", "f.sweep");
  ASSERT_EQ(sp.axes[0].values.size(), 3u);  // coast_only: thrust_N = 3560
  EXPECT_EQ(sp.axes[0].values[0], "1780");
  EXPECT_EQ(sp.axes[0].values[1], "3560");
  EXPECT_EQ(sp.axes[0].values[2], "5340");
  EXPECT_THROW(parse_sweep_string("[sweep]\nscenario = " + kScenarios + "coast_only.ini\n[axes]\nburn.eps_deg = *1\n", "f"),
               ConfigError);  // coast_only has no eps_deg
}

TEST(Thin, KeepsFirstMiddleAndLast) {
  SweepSpec sp = coast_sweep("launch.heading_deg = 0:330:30\nlaunch.altitude_km = 300, 400\n");
  sp.tolerances = {"1e-5", "1e-6", "1e-7", "1e-8", "1e-9"};
  thin(&sp, 3);
  EXPECT_EQ(sp.axes[0].values, (std::vector<std::string>{"0", "180", "330"}));  // 12 values: 0, 5.5 -> 6, 11
  EXPECT_EQ(sp.axes[1].values.size(), 2u);
  EXPECT_EQ(sp.tolerances, (std::vector<std::string>{"1e-5", "1e-7", "1e-9"}));
}

TEST(Dispersion, DrawsHaveTheirDistributionsMoments) {
  const int n = 200000;
  double s1 = 0, s2 = 0, u_min = 1, u_max = 0;
  for (int i = 0; i < n; ++i) {
    const double z = standard_normal(7, i);
    s1 += z;
    s2 += z * z;
    const double u = uniform01(7, i);
    u_min = std::min(u_min, u);
    u_max = std::max(u_max, u);
  }
  const double mean = s1 / n, var = s2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.0, 5.0 / std::sqrt(n));  // 5 standard errors
  EXPECT_NEAR(var, 1.0, 5.0 * std::sqrt(2.0 / n));
  EXPECT_GE(u_min, 0.0);
  EXPECT_LT(u_max, 1.0);
  EXPECT_LT(u_min, 1e-3);
  EXPECT_GT(u_max, 1.0 - 1e-3);
}

TEST(Dispersion, RelativeWidthAndReproducibleBySeedAndSample) {
  const Dispersion d = parse_dispersion("vehicle.thrust_N", "normal(1%)", 3560, "f:1");
  EXPECT_TRUE(d.relative);
  double s2 = 0;
  const int n = 50000;
  for (int j = 0; j < n; ++j) s2 += std::pow(d.value(3, j, 0) - 3560, 2);
  EXPECT_NEAR(std::sqrt(s2 / n), 35.6, 35.6 * 5.0 / std::sqrt(2.0 * n));
  EXPECT_EQ(d.value(3, 17, 0), d.value(3, 17, 0));
  EXPECT_NE(d.value(3, 17, 0), d.value(4, 17, 0));
  EXPECT_NE(d.value(3, 17, 0), d.value(3, 17, 1));
  const Dispersion u = parse_dispersion("launch.altitude_km", "uniform(0.2)", -0.6, "f:1");
  for (int j = 0; j < 1000; ++j) EXPECT_LE(std::abs(u.value(1, j, 0) + 0.6), 0.2);
  EXPECT_THROW(parse_dispersion("k.x", "gauss(1)", 1, "f:1"), ConfigError);
  EXPECT_THROW(parse_dispersion("k.x", "normal(-1)", 1, "f:1"), ConfigError);
}

TEST(Dispersion, ACasesDrawDependsOnlyOnTheSeedAndItsSample) {
  const std::string head = "[sweep]\nscenario = " + kScenarios + "coast_only.ini\n";
  const SweepSpec a = parse_sweep_string(head + "[dispersions]\nseed = 5\nsamples = 10\nvehicle.mass_kg = normal(2%)\n", "a");
  const SweepSpec b = parse_sweep_string(head + "methods = tsi, rkf78\n[axes]\nlaunch.heading_deg = 0, 90\n"
                                         "[dispersions]\nseed = 5\nsamples = 10\nvehicle.mass_kg = normal(2%)\n", "b");
  ASSERT_EQ(num_cases(a), 10);
  ASSERT_EQ(num_cases(b), 40);
  for (long i = 0; i < num_cases(b); ++i) {
    const Case cb = case_at(b, i);
    EXPECT_EQ(cb.draws, case_at(a, cb.sample).draws);
  }
  EXPECT_THROW(parse_sweep_string(head + "[axes]\nvehicle.mass_kg = 1, 2\n[dispersions]\nsamples = 2\nvehicle.mass_kg = normal(1)\n", "c"),
               ConfigError);
}

TEST(Dispersion, IntegerDrawsAreWholeSeedsSpreadOverTheirRange) {
  const Dispersion d = parse_dispersion("atmosphere.density_seed", "integer()", 0, "f:1");
  EXPECT_EQ(d.kind, Dispersion::kInteger);
  std::set<double> seen;
  double sum = 0;
  const int n = 20000;
  for (int j = 0; j < n; ++j) {
    const double v = d.value(9, j, 3);
    ASSERT_EQ(v, std::floor(v));
    ASSERT_GE(v, 0.0);
    ASSERT_LT(v, 2147483647.0);
    seen.insert(v);
    sum += v;
  }
  EXPECT_GT(seen.size(), static_cast<std::size_t>(n - 2));  // distinct seeds (a collision in 2^31 is rare)
  // Uniform on [0, 2^31 - 1): mean 2^30 - 1/2, sigma of the mean (2^31 / sqrt(12)) / sqrt(n).
  EXPECT_NEAR(sum / n, 1073741823.5, 5.0 * 2147483647.0 / std::sqrt(12.0 * n));
  EXPECT_EQ(d.value(9, 5, 3), d.value(9, 5, 3));
  EXPECT_THROW(parse_dispersion("atmosphere.density_seed", "integer(3)", 0, "f:1"), ConfigError);
}

namespace {

double set_value(const std::vector<std::string>& sets, const std::string& key) {
  double v = NAN;
  for (const std::string& s : sets)
    if (s.rfind(key + "=", 0) == 0) v = std::stod(s.substr(key.size() + 1));  // the last one wins
  return v;
}

}  // namespace

TEST(Cases, HeadingFromInclinationIsTheNorthboundAzimuth) {
  const std::string head = "[sweep]\nscenario = " + kScenarios + "mars_woolley.ini\nheading = inclination\n";
  const SweepSpec eq = parse_sweep_string(head + "[axes]\ntarget.inclination_deg = 0, 90, 160\n", "eq");
  // Equator: sin(az) = cos(i), az = 90 - i on the northbound branch, 160 deg -> -70 = 290.
  EXPECT_NEAR(set_value(case_sets(eq, case_at(eq, 0)), "launch.heading_deg"), 90.0, 1e-12);
  EXPECT_NEAR(set_value(case_sets(eq, case_at(eq, 1)), "launch.heading_deg"), 0.0, 1e-12);
  EXPECT_NEAR(set_value(case_sets(eq, case_at(eq, 2)), "launch.heading_deg"), 290.0, 1e-12);
  // Latitude 60: cos(60) = 1/2, so i = 60 is due east and i = 90 due north.
  const SweepSpec hi = parse_sweep_string(head + "[set]\nlaunch.latitude_deg = 60\n[axes]\ntarget.inclination_deg = 60, 90\n", "hi");
  EXPECT_NEAR(set_value(case_sets(hi, case_at(hi, 0)), "launch.heading_deg"), 90.0, 1e-6);
  EXPECT_NEAR(set_value(case_sets(hi, case_at(hi, 1)), "launch.heading_deg"), 0.0, 1e-12);
  // Below the latitude the plane cannot pass over the site: no error of
  // the file, a row that says so (and flies nothing).
  const SweepSpec lo = parse_sweep_string(head + "[set]\nlaunch.latitude_deg = 60\n[axes]\ntarget.inclination_deg = 30\n", "lo");
  EXPECT_NO_THROW(check_sweep(lo));
  EXPECT_THROW(case_sets(lo, case_at(lo, 0)), Unreachable);
  EXPECT_THROW(parse_sweep_string(head.substr(0, head.size() - 12) + "north\n", "bad"), ConfigError);
}

// Issue 19: sweep file bounds and error lines (these use only the
// interfaces the previous code had: each fails on it).
TEST(SweepFile, AHugeAxisOrSweepIsRefusedBeforeItIsExpanded) {
  const auto start = std::chrono::steady_clock::now();
  for (const char* axis : {"launch.altitude_km = 1:1e300:1000000/decade\n", "launch.altitude_km = 1:1e7:1000000/decade\n",
                           "launch.altitude_km = 0:2e6:1\n"}) {
    try {
      coast_sweep(axis);
      FAIL() << "no error for " << axis;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("t.sweep:4: the axis has"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("more than the 1000000 an axis may have"), std::string::npos) << e.what();
    }
  }
  std::string list = "launch.heading_deg = 0";
  for (int i = 0; i < 1000000; ++i) list += ",1";
  EXPECT_THROW(coast_sweep(list + "\n"), ConfigError);
  try {  // 10^4 x 10^4 points: each axis allowed, the sweep not
    coast_sweep("launch.heading_deg = 0:9999:1\nlaunch.altitude_km = 0:9999:1\n");
    FAIL() << "no error for 1e8 cases";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("t.sweep:5: [axes] launch.altitude_km: the sweep would have 1e+08 cases, more "
                                         "than the 10000000"),
              std::string::npos)
        << e.what();
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10.0);
  EXPECT_EQ(coast_sweep("launch.heading_deg = 0:999999:1\n").axes[0].values.size(), 1000000u);  // the cap itself
}

TEST(SweepFile, AnImpossibleScenarioPathIsAnErrorOfItsLine) {
  for (const std::string& path : {std::string(300, '9'), std::string(5000, 'a') + "/b.ini", std::string("/")}) {
    try {
      parse_sweep_string("[sweep]\nscenario = " + path + "\n", "p.sweep");
      FAIL() << "no error";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("p.sweep:2: [sweep] scenario"), std::string::npos) << e.what();
      EXPECT_LT(std::string(e.what()).size(), 400u) << "the path is echoed whole";
    }
  }
}

TEST(Cases, ScenarioErrorsNameTheSweepFilesLineNotSet) {
  const std::string head = "[sweep]\nscenario = " + kScenarios + "mars_woolley.ini\n";
  const std::vector<std::pair<std::string, std::string>> files{
      {"[set]\nvehicle.isp_s = -1\n", "e.sweep:4: [set]"},
      {"[set]\nvehicle.isp_dgr = 1\n", "e.sweep:4: [set]"},
      {"[set]\nvehicle = 1\n", "e.sweep:4: [set]"},
      {"[axes]\nvehicle.isp_s = 300, -1\n", "e.sweep:4: [axes]"},
      {"[axes]\nvehicle.nokey = 1, 2\n", "e.sweep:4: [axes]"},
      {"tolerances = 2\n", "e.sweep:3: [sweep] tolerances"},
      {"methods = tsi\n[set]\nintegrator.order = 0\n", "e.sweep:5: [set]"},
      {"[set]\nintegrator.order = 12\n[dispersions]\nsamples = 2\nintegrator.order = normal(1)\n", "e.sweep:7: [dispersions]"},
      {"hold = propellant\n[set]\nvehicle.isp_s = -1\n", "e.sweep:5: [set]"},
      {"[set]\nvehicle = 1\n[axes]\nvehicle.thrust_N = *1, 2\n", "e.sweep:4: [set]"},
      {"mode = solve\nsolve_key = guidance.period_s\n[set]\nvehicle = 1\n", "e.sweep:6: [set]"},
      // (An inclination below the latitude is a row, not an error of the
      // file: Inclination.AnUnreachableTargetIsARowWithItsReason.)
  };
  for (const auto& [text, where] : files) {
    try {
      check_sweep(parse_sweep_string(head + text, "e.sweep"));
      ADD_FAILURE() << "no error for " << text;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << text << e.what();
      EXPECT_EQ(std::string(e.what()).find("--set"), std::string::npos) << text << e.what();
    }
  }
}

TEST(Inputs, Fnv1a64OfKnownStrings) {
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ull);  // the offset basis
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ull);
  EXPECT_EQ(hex64(0xaf63dc4c8601ec8cull), "af63dc4c8601ec8c");
}

namespace {

// A sweep of its own scenario (a copy of coast_only.ini) in a temporary folder.
struct SweepInTemp {
  std::string dir = temp_path("inputs");
  std::string scenario = dir + "/s.ini";
  std::string sweep = dir + "/s.sweep";
  explicit SweepInTemp(const std::string& axes = "launch.heading_deg = 0:90:30\n") {
    std::filesystem::create_directories(dir);
    std::filesystem::copy_file(kScenarios + "coast_only.ini", scenario, std::filesystem::copy_options::overwrite_existing);
    std::ofstream(sweep) << "[sweep]\nscenario = s.ini\nmethods = tsi, rkf78\n[axes]\n" << axes;
  }
  ~SweepInTemp() { std::filesystem::remove_all(dir); }
  SweepSpec spec() const { return parse_sweep_file(sweep); }
};

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::runtime_error("no '" + from + "' in the text");
  return text.replace(at, from.size(), to);
}

}  // namespace

TEST(Inputs, TheRecordNamesTheInputThatChanged) {
  SweepInTemp t;
  const std::vector<std::string> lines = input_lines(record_inputs(t.spec(), "1.0"));
  ASSERT_GE(lines.size(), 6u);
  EXPECT_EQ(lines[0].rfind("# marsim-sweep result file", 0), 0u);
  EXPECT_EQ(changed_input(lines, record_inputs(t.spec(), "1.0")), "");
  EXPECT_NE(changed_input(lines, record_inputs(t.spec(), "1.1")).find("the marsim"), std::string::npos);
  SweepSpec thinned = t.spec();
  thin(&thinned, 2);
  EXPECT_NE(changed_input(lines, record_inputs(thinned, "1.0")).find("the options"), std::string::npos);
  std::ofstream(t.scenario, std::ios::app) << "\n# an edit\n";
  const std::string scenario_changed = changed_input(lines, record_inputs(t.spec(), "1.0"));
  EXPECT_NE(scenario_changed.find("the scenario " + t.scenario), std::string::npos) << scenario_changed;
  std::ofstream(t.sweep, std::ios::app) << "launch.altitude_km = 1, 2\n";
  EXPECT_NE(changed_input(lines, record_inputs(t.spec(), "1.0")).find("the sweep " + t.sweep), std::string::npos);
  EXPECT_NE(changed_input({}, record_inputs(t.spec(), "1.0")).find("records no inputs"), std::string::npos);
  EXPECT_NE(changed_input({"# input marsim 1.0"}, record_inputs(t.spec(), "1.0")).find("the inputs differ"),
            std::string::npos);
}

TEST(Inputs, TheRecordHoldsEveryAtmosphereTableAndItsNamelist) {
  SweepInTemp t;
  const std::string table = std::string(MARSIM_SOURCE_DIR) + "/data/mars-gram/MarsGRAMNominal.txt";
  std::ofstream(t.sweep, std::ios::app) << "[set]\natmosphere.enabled = on\natmosphere.table = " << table << "\n";
  std::vector<std::string> roles;
  for (const Input& in : record_inputs(t.spec(), "1.0")) roles.push_back(in.role + " " + in.path);
  EXPECT_NE(std::find(roles.begin(), roles.end(), "atmosphere_table " + table), roles.end());
  const std::string namelist = std::string(MARSIM_SOURCE_DIR) + "/data/mars-gram/MarsGRAM_namelist.txt";
  EXPECT_NE(std::find(roles.begin(), roles.end(), "atmosphere_namelist " + namelist), roles.end());
}

// --resume: every kept row is checked against the sweep's own cases.
TEST(Resume, RefusesARowTheSweepWouldNotHaveWrittenNamingItsLine) {
  SweepInTemp t;
  const SweepSpec sp = t.spec();
  const std::string path = t.dir + "/r.csv";
  const std::vector<Input> inputs = record_inputs(sp, "1.0");
  SweepOptions opt;
  opt.progress = false;
  {
    CsvFile out(path, result_file_head(sp, inputs), false);
    EXPECT_EQ(run_local(sp, out, opt).run, 8);
  }
  const std::string full = read_text(path);
  const long comments = static_cast<long>(input_lines(inputs).size());
  // A row's line: the record, the header, then case i at comments + 2 + i.
  auto row_of = [&](long i) {
    std::string line = marsim::test::lines_of(full).at(comments + 1 + i);
    line.pop_back();  // its '\n'
    return line;
  };
  const std::string row5 = row_of(5);  // point 2 (heading 60), rkf78
  ASSERT_EQ(row5.rfind("5,2,60,rkf78,", 0), 0u) << row5;
  const std::vector<std::pair<std::string, std::string>> edits{
      {row5 + ",x", "fields, the sweep's rows have " + std::to_string(csv_columns(sp).size())},  // an extra column
      {replaced(row5, "5,2,60,", "5,2,61,"), "case 5: launch.heading_deg is '61', the sweep's is '60'"},
      {replaced(row5, "5,2,60,", "5,2,06,"), "case 5: launch.heading_deg is '06', the sweep's is '60'"},
      {replaced(row5, "5,2,", "5,3,"), "case 5: point is '3', the sweep's is '2'"},
      {replaced(row5, "5,2,", "6,2,"), "case 5: case is '6', the sweep's is '5'"},
      {replaced(row5, ",rkf78,", ",tsi,"), "case 5: method is 'tsi', the sweep's is 'rkf78'"},
      {replaced(row5, "5,2,60,rkf78,", "5,2,\"60,rkf78,"), "quoting"},
  };
  for (const auto& [row, why] : edits) {
    std::ofstream(path, std::ios::binary) << replaced(full, row5 + "\n", row + "\n");
    try {
      CsvFile out(path, result_file_head(sp, inputs), true);
      ADD_FAILURE() << "kept " << row;
    } catch (const ResumeRefused& e) {
      const std::string at = path + ":" + std::to_string(comments + 2 + 5) + ": --resume: ";
      EXPECT_NE(std::string(e.what()).find(at), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  }
  // Unchanged but cut inside the last row: kept, the cut row flown again.
  std::ofstream(path, std::ios::binary) << full.substr(0, full.size() - 5);
  CsvFile out(path, result_file_head(sp, inputs), true);
  EXPECT_EQ(out.rows_present(), 7);
}

TEST(Resume, RefusesAFileOfOtherInputsOrRecordingNone) {
  SweepInTemp t;
  const SweepSpec sp = t.spec();
  const std::string path = t.dir + "/r.csv";
  { CsvFile out(path, result_file_head(sp, record_inputs(sp, "1.0")), false); }
  EXPECT_THROW(CsvFile(path, result_file_head(sp, record_inputs(sp, "2.0")), true), ResumeRefused);
  std::ofstream(path) << csv_header(sp) << "\n";  // no record: written by the previous marsim-sweep
  try {
    CsvFile out(path, result_file_head(sp, record_inputs(sp, "1.0")), true);
    FAIL() << "kept";
  } catch (const ResumeRefused& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":1: --resume: the file records no inputs"), std::string::npos) << e.what();
  }
}

TEST(CsvSplit, ReadsWhatCsvFieldWrites) {
  std::vector<std::string> f;
  const std::string row = csv_field("a") + "," + csv_field("b, \"c\"") + ",," + csv_field("two\nlines");
  ASSERT_TRUE(csv_split(row, &f));
  EXPECT_EQ(f, (std::vector<std::string>{"a", "b, \"c\"", "", "two lines"}));
  EXPECT_FALSE(csv_split("a,\"b", &f));
  EXPECT_FALSE(csv_split("a,b\"c", &f));
  EXPECT_FALSE(csv_split("\"a\"b,c", &f));
}

// Issue 21: every row's d_propellant_kg is against the one nominal row, in
// a two-axis grid too (it was measured against a different row for each
// value of the second axis), and the nominal's own is 0.
TEST(Nominal, OneNominalRowOnTheGridAndItsDPropellantIsZero) {
  SweepSpec sp = parse_sweep_string("[sweep]\nscenario = " + kScenarios + "mars_woolley.ini\nhold = propellant\n"
                                    "nominal = scenario\nmethods = tsi, rkf78\n[axes]\n"
                                    "vehicle.thrust_N = *0.75, 1\nvehicle.isp_s = *1, 1.25\n", "n.sweep");
  const long nominal = nominal_case(sp);
  // thrust 3560 (index 1) x isp 256 (index 0), method tsi (index 0): case (1 * 2 + 0) * 2 + 0.
  ASSERT_EQ(nominal, 4);
  const Case nc = case_at(sp, nominal);
  EXPECT_EQ(nc.values, (std::vector<std::string>{"3560", "256"}));
  EXPECT_EQ(nc.method, "tsi");
  fly_nominal(&sp);
  std::vector<std::map<std::string, std::string>> rows;
  for (long i = 0; i < num_cases(sp); ++i)
    rows.push_back(table(csv_header(sp) + "\n" + run_case(sp, case_at(sp, i), nullptr).csv + "\n")[0]);
  EXPECT_EQ(rows[nominal].at("d_propellant_kg"), "0");
  EXPECT_EQ(rows[nominal].at("reason"), "");
  const double nominal_kg = std::stod(rows[nominal].at("total_propellant_kg"));
  int nonzero = 0;
  for (const auto& r : rows) {
    EXPECT_NEAR(std::stod(r.at("d_propellant_kg")), std::stod(r.at("total_propellant_kg")) - nominal_kg, 1e-12);
    nonzero += std::stod(r.at("d_propellant_kg")) != 0.0;
  }
  EXPECT_GE(nonzero, 6);  // the other thrust or Isp changes the propellant: only the nominal's TSI and RKF78 are 0 or near
}

TEST(Nominal, OffTheGridOrNotAnAxisIsAnErrorOfItsLineAndThinKeepsIt) {
  const std::string head = "[sweep]\nscenario = " + kScenarios + "mars_woolley.ini\n";
  for (const std::string& bad : {std::string("nominal = scenario\n[axes]\nlaunch.flight_path_deg = 0:90:5\n"),
                                 std::string("nominal = launch.heading_deg=90\n[axes]\nlaunch.flight_path_deg = 89, 90\n"),
                                 std::string("nominal = method=rkf78\nmethods = tsi\n[axes]\nlaunch.flight_path_deg = 89\n")}) {
    try {
      parse_sweep_string(head + bad, "n.sweep");
      FAIL() << "accepted: " << bad;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("n.sweep:3: [sweep] nominal"), std::string::npos) << e.what();
    }
  }
  SweepSpec sp = parse_sweep_string(head + "nominal = scenario\n[axes]\nlaunch.flight_path_deg = 0, 5, 10, 89, 90\n", "n.sweep");
  thin(&sp, 2);
  EXPECT_EQ(sp.axes[0].values, (std::vector<std::string>{"0", "89", "90"}));
  EXPECT_EQ(case_at(sp, nominal_case(sp)).values[0], "89");
}

// Issue 21: the inclination sweep flies its targets (it flew 47 deg for 0,
// 86 for 40): every flight that reaches its apoapsis is within 0.5 deg of
// its target inclination; a target it cannot reach is a row with a reason.
TEST(Inclination, TheInclinationSweepFliesItsTargets) {
  SweepSpec sp = parse_sweep_file(std::string(MARSIM_SOURCE_DIR) + "/study/sweeps/f2_inclination.sweep");
  sp.methods = {"tsi"};
  int reached = 0;
  for (long i = 0; i < num_cases(sp); ++i) {
    const Case c = case_at(sp, i);
    const auto r = table(csv_header(sp) + "\n" + run_case(sp, c, nullptr).csv + "\n")[0];
    SCOPED_TRACE("target " + c.values[0] + ": " + r.at("ended_by") + " " + r.at("message"));
    if (r.at("ended_by") != "apoapsis") {
      EXPECT_NE(r.at("reason"), "");  // a row with its reason, not a number
      continue;
    }
    ++reached;
    EXPECT_EQ(r.at("reason"), "");
    EXPECT_NEAR(std::stod(r.at("inclination_deg")), std::stod(c.values[0]), 0.5);
    EXPECT_NEAR(std::stod(r.at("apoapsis_km")), 390.0, 1e-3);  // the radial speed re-solved
  }
  // 0 to 45 deg: prograde of the pole the rotation helps enough. 60 and 75
  // deg burn all 202.07 kg before the guidance's cut-off (the solve still
  // finds the radial speed that makes 390 km): propellant_exhausted, the
  // flight's own verdict (sim/flight), a row with its reason.
  EXPECT_EQ(reached, 4);
}

// A target below the latitude is a row with its reason, not a wrong number.
TEST(Inclination, AnUnreachableTargetIsARowWithItsReason) {
  SweepSpec sp = parse_sweep_string("[sweep]\nscenario = " + kScenarios + "mars_guided.ini\nheading = inclination\n"
                                    "[set]\nlaunch.latitude_deg = 30\n[axes]\ntarget.inclination_deg = 10, 45\n", "i.sweep");
  const auto r = table(csv_header(sp) + "\n" + run_case(sp, case_at(sp, 0), nullptr).csv + "\n")[0];
  EXPECT_EQ(r.at("ended_by"), "unreachable");
  EXPECT_EQ(r.at("reason"), "unreachable");
  EXPECT_EQ(r.at("apoapsis_km"), "");
  EXPECT_NE(r.at("message").find("latitude 30"), std::string::npos) << r.at("message");
  EXPECT_NE(r.at("message").find("i.sweep:3: [sweep] heading"), std::string::npos) << r.at("message");
}
