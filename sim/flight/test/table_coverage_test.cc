// A flight against the top of its atmosphere table (table_coverage.h): the
// time above the top, when the flight first rose above it and the highest
// altitude, against analytic trajectories; and a flight under a table cut
// to its first 5.5 km, in warn and in error mode.
#include "sim/flight/table_coverage.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/flight/run.h"
#include "testing/text_files.h"

namespace marsim {
namespace {

// h(t) and the drag a(t) sampled at step ends t0, t0 + dt, ..., t1 (the
// last one exactly t1).
template <class H, class A>
TableCoverage fly_samples(double top_m, double t0, double t1, double dt, H h, A a) {
  TableCoverage c;
  c.start(top_m, t0, h(t0), a(t0));
  for (double t = t0 + dt; t < t1; t += dt) c.observe(t, h(t), a(t));
  c.observe(t1, h(t1), a(t1));
  return c;
}
template <class H>
TableCoverage fly_samples(double top_m, double t0, double t1, double dt, H h) {
  return fly_samples(top_m, t0, t1, dt, h, [](double) { return 0.0; });
}

TEST(TableCoverage, LinearClimbIsExact) {
  // h = 100 t [m]: above 5.5 km from t = 55 s; to t = 100 s that is 45 s
  // and 4.5 km, whatever the steps (7 s: the crossing inside a step).
  const TableCoverage c = fly_samples(5500, 0, 100, 7, [](double t) { return 100 * t; });
  EXPECT_TRUE(c.exceeded());
  EXPECT_NEAR(c.first_above_t_s, 55.0, 1e-12);
  EXPECT_NEAR(c.above_s, 45.0, 1e-12);
  EXPECT_DOUBLE_EQ(c.highest_m, 10000.0);
  EXPECT_DOUBLE_EQ(c.span_above_m(), 4500.0);
}

TEST(TableCoverage, BallisticArcUpAndDown) {
  // h = v t - g t^2 / 2 over a top of 100 km: above it between the roots
  // t = (v -+ sqrt(v^2 - 2 g top)) / g, i.e. for 2 sqrt(v^2 - 2 g top) / g.
  const double v = 1000, g = 4, top = 1e5;
  const auto h = [&](double t) { return v * t - g * t * t / 2; };
  const double root = std::sqrt(v * v - 2 * g * top);
  const double t_in = (v - root) / g, t_out = (v + root) / g;
  // Steps ending on both crossings (as a flight's steps end on the table's
  // top): exact but for rounding.
  TableCoverage c;
  c.start(top, 0, 0);
  for (double t : {50.0, t_in, 200.0, 250.0, t_out, 400.0, 500.0}) c.observe(t, h(t));
  EXPECT_NEAR(c.first_above_t_s, t_in, 1e-9);
  EXPECT_NEAR(c.above_s, t_out - t_in, 1e-9);
  EXPECT_DOUBLE_EQ(c.highest_m, h(250.0));  // the apex, v^2 / (2 g) = 125 km
  // 1 s steps through the crossings: the chord's error in each crossing
  // time is below (g dt^2 / 8) / |h'| with |h'| = root there.
  const TableCoverage d = fly_samples(top, 0, 500, 1, h);
  const double bound = 2 * (g / 8) / root;
  EXPECT_NEAR(d.above_s, t_out - t_in, bound);
  EXPECT_NEAR(d.first_above_t_s, t_in, bound / 2);
}

TEST(TableCoverage, CoveredFlightAndNoTable) {
  const TableCoverage c = fly_samples(200e3, 0, 100, 1, [](double t) { return 1000 * t; });  // to 100 km
  EXPECT_FALSE(c.exceeded());
  EXPECT_EQ(c.above_s, 0.0);
  EXPECT_TRUE(std::isnan(c.first_above_t_s));
  EXPECT_EQ(c.span_above_m(), 0.0);
  EXPECT_EQ(above_table_warning({"t.txt"}, c), "");
  TableCoverage none;  // vacuum: never started
  none.observe(10, 1e6);
  EXPECT_FALSE(none.has_table());
  EXPECT_FALSE(none.exceeded());
}

TEST(TableCoverage, StartAboveTheTop) {
  const TableCoverage c = fly_samples(1000, 3, 13, 1, [](double) { return 2000.0; });
  EXPECT_EQ(c.first_above_t_s, 3.0);
  EXPECT_NEAR(c.above_s, 10.0, 1e-12);
}

TEST(TableCoverage, DragLostAboveTheTopIsItsIntegral) {
  // a = 1e-3 t [m/s^2], linear, so the trapezoid is exact: the integral
  // of a from the crossing at 55 s to 100 s is 0.5e-3 (100^2 - 55^2).
  const TableCoverage c =
      fly_samples(5500, 0, 100, 7, [](double t) { return 100 * t; }, [](double t) { return 1e-3 * t; });
  EXPECT_NEAR(c.drag_dv_above_m_s, 0.5e-3 * (100.0 * 100.0 - 55.0 * 55.0), 1e-12);
  EXPECT_TRUE(c.matters());
}

TEST(TableCoverage, NegligibleDragAboveTheTopIsNoWarning) {
  // 45 s above the top at 1e-8 m/s^2: 4.5e-7 m/s lost, under the threshold.
  const TableCoverage c =
      fly_samples(5500, 0, 100, 7, [](double t) { return 100 * t; }, [](double) { return 1e-8; });
  EXPECT_TRUE(c.exceeded());
  EXPECT_NEAR(c.drag_dv_above_m_s, 4.5e-7, 1e-18);
  EXPECT_FALSE(c.matters());
  EXPECT_EQ(above_table_warning({"t.txt"}, c), "");
}

TEST(TableCoverage, WarningNamesTheTableAndTheFigures) {
  const TableCoverage c =
      fly_samples(5500, 0, 100, 7, [](double t) { return 100 * t; }, [](double) { return 0.01; });
  const std::string w = above_table_warning({"cut.txt", "b.txt"}, c);
  for (const char* part : {"table cut.txt, b.txt ends at 5.500 km", "rose to 10.000 km", "45.000 s",
                           "from t = 55.000 s", "4.500 km of altitude", "isothermal", "lost 0.45 m/s to drag",
                           "above_table = error"})
    EXPECT_NE(w.find(part), std::string::npos) << part << " not in: " << w;
}

// The shipped table cut to its header and first 12 rows (0 to 5.5 km).
std::string cut_table() {
  const std::string src = std::string(MARSIM_SOURCE_DIR) + "/data/mars-gram/MarsGRAMNominal.txt";
  const auto lines = test::lines_of(test::read_text(src));
  const std::string dir = testing::TempDir() + "/table_coverage";
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/cut12.txt";
  test::write_text(path, test::join(std::vector<std::string>(lines.begin(), lines.begin() + 13)));
  return path;
}

FlightSetup woolley(const std::vector<std::string>& extra) {
  std::vector<std::string> sets{"atmosphere.table=" + cut_table()};
  sets.insert(sets.end(), extra.begin(), extra.end());
  return prepare_flight(load_scenario(std::string(MARSIM_SOURCE_DIR) + "/scenarios/mars_woolley.ini", sets));
}

double altitude_m(const FlightSetup& s, const State& x) {
  return std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) - s.scenario.planet.radius_m;
}

TEST(TableCoverage, WoolleyOverACutTableWarns) {
  const FlightSetup s = woolley({});
  const RunResult r = run_flight(s);
  const TableCoverage& c = r.flight.above_table;
  ASSERT_EQ(r.flight.ended_by, EndedBy::kApoapsis);
  EXPECT_DOUBLE_EQ(c.table_top_m, 5500.0);
  // The ascent climbs all the way to apoapsis: above the top from the
  // crossing (inside the burn) to the flight's end, up to the apoapsis.
  EXPECT_GT(c.first_above_t_s, 0.0);
  EXPECT_LT(c.first_above_t_s, r.flight.burnout.t);
  EXPECT_NEAR(c.above_s, r.flight.coast_end.t - c.first_above_t_s, 1e-9 * r.flight.coast_end.t);
  EXPECT_DOUBLE_EQ(c.highest_m, altitude_m(s, r.flight.coast_end.x));
  EXPECT_GT(c.span_above_m(), 300e3);
  // From 5.5 km up the flight is in the dense atmosphere: the extension's
  // drag is far from negligible (the flight loses tens of m/s there).
  EXPECT_GT(c.drag_dv_above_m_s, 1.0);
  EXPECT_TRUE(c.matters());
}

TEST(TableCoverage, WoolleyOverTheShippedTableIsAboveItOnlyWhereDragIsNegligible) {
  // The shipped table ends at 200 km; the ascent climbs to 390 km, but the
  // density there (under 1e-12 kg/m^3) costs less than the threshold.
  const FlightSetup s = prepare_flight(load_scenario(std::string(MARSIM_SOURCE_DIR) + "/scenarios/mars_woolley.ini"));
  const RunResult r = run_flight(s);
  const TableCoverage& c = r.flight.above_table;
  EXPECT_DOUBLE_EQ(c.table_top_m, 200e3);
  EXPECT_TRUE(c.exceeded());
  EXPECT_GT(c.drag_dv_above_m_s, 0.0);
  EXPECT_LT(c.drag_dv_above_m_s, kNegligibleDragAboveTable_m_s);
  EXPECT_EQ(above_table_warning({"MarsGRAMNominal.txt"}, c), "");
}

// Every step end of a flight, as (t, altitude).
struct StepEnds : StepObserver<double> {
  const FlightSetup* s = nullptr;
  std::vector<std::pair<double, double>> ends;
  void on_step(const double& t, const State& x) override { ends.emplace_back(t, altitude_m(*s, x)); }
};

TEST(TableCoverage, WoolleyOverACutTableErrsWhenAsked) {
  // The same flight, warned: its first step end above the top is where the
  // erring flight must end.
  const FlightSetup warned = woolley({});
  StepEnds steps;
  steps.s = &warned;
  run_flight(warned, &steps);
  auto first = steps.ends.begin();
  while (first != steps.ends.end() && !(first->second > 5500.0)) ++first;
  ASSERT_NE(first, steps.ends.end());

  const FlightSetup s = woolley({"atmosphere.above_table=error"});
  const RunResult r = run_flight(s);
  EXPECT_EQ(r.flight.ended_by, EndedBy::kAboveTable);
  EXPECT_FALSE(planned(s.scenario.coast, r.flight.ended_by));
  EXPECT_NE(r.flight.end_detail.find("cut12.txt ends at 5.500 km"), std::string::npos) << r.flight.end_detail;
  EXPECT_EQ(r.flight.coast_end.t, first->first);
  EXPECT_EQ(altitude_m(s, r.flight.coast_end.x), first->second);
  EXPECT_TRUE(r.flight.ended_in_burn);
}

}  // namespace
}  // namespace marsim
