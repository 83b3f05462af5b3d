// trajectory.csv's rows from step polynomials and events, against the
// polynomials' own values at the sample times.
#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "logger/trajectory/trajectory_csv.h"

using namespace marsim;

namespace {

// x_i(t0 + tau) = a_i + b_i tau: a straight line, exact in binary at these times.
TaylorStepRecord line(double t0, double h, const State& a, const State& b) {
  TaylorStepRecord s;
  s.t0_s = t0;
  s.h_s = h;
  s.order = 1;
  for (int i = 0; i < kStateSize; ++i) {
    s.coefficients.push_back(a[i]);
    s.coefficients.push_back(b[i]);
  }
  return s;
}

struct Row {
  double t_s, x0, mass;
  std::string phase, event;
};

std::vector<Row> rows_of(std::FILE* f) {
  std::rewind(f);
  std::vector<Row> out;
  char buf[4096];
  bool header = true;
  while (std::fgets(buf, sizeof buf, f)) {
    if (header) {
      header = false;
      continue;
    }
    std::vector<std::string> cols;
    std::stringstream ss(buf);
    std::string c;
    while (std::getline(ss, c, ',')) cols.push_back(c);
    EXPECT_EQ(cols.size(), 19u);
    if (cols.back().back() == '\n') cols.back().pop_back();
    out.push_back({std::stod(cols[0]), std::stod(cols[1]), std::stod(cols[7]), cols[17], cols[18]});
  }
  return out;
}

const State kA{3.4e6, 0, 0, 10, 20, 0, 200};
const State kB{10, 20, 0, 0, 0, 0, -2};  // velocity [m/s] and mass flow [kg/s]

// Two frames: steps [0, 1.5], [1.5, 2] (an event ends the first), [2, 3.25].
std::vector<Row> fly(double sample_s) {
  std::FILE* f = std::tmpfile();
  Planet mars;
  TrajectoryCsv csv(f, mars, nullptr, sample_s);
  csv.start(kA);
  State b_coast = kB;
  b_coast[6] = 0;
  State a2 = kA, a3 = kA;
  for (int i = 0; i < kStateSize; ++i) {
    a2[i] = kA[i] + 1.5 * kB[i];
    a3[i] = a2[i] + 0.5 * b_coast[i];
  }
  FlightEvent burnout{1.5, "burnout", "", a2};
  csv.frame(0, kA, {line(0, 1.5, kA, kB), line(1.5, 0.5, a2, b_coast)}, {burnout});
  csv.frame(2, a3, {line(2, 1.25, a3, b_coast)}, {FlightEvent{3.25, "apoapsis", "", a3}});
  auto rows = rows_of(f);
  std::fclose(f);
  return rows;
}

}  // namespace

TEST(TrajectoryCsv, SamplesEverySecondFromThePolynomialsPlusEveryEvent) {
  const auto r = fly(1.0);
  ASSERT_EQ(r.size(), 6u);
  // launch, t = 1 (burning), burn-out at 1.5, t = 2 (the boundary of two
  // steps and two frames: once), t = 3, apoapsis.
  const double want_t[] = {0, 1, 1.5, 2, 3, 3.25};
  const char* want_event[] = {"launch", "", "burnout", "", "", "apoapsis"};
  const char* want_phase[] = {"burn", "burn", "coast", "coast", "coast", "coast"};
  for (size_t k = 0; k < r.size(); ++k) {
    EXPECT_EQ(r[k].t_s, want_t[k]) << k;
    EXPECT_EQ(r[k].event, want_event[k]) << k;
    EXPECT_EQ(r[k].phase, want_phase[k]) << k;
  }
  EXPECT_EQ(r[1].x0, kA[0] + 1 * kB[0]);
  EXPECT_EQ(r[1].mass, kA[6] - 2);  // burning at 2 kg/s
  EXPECT_EQ(r[3].x0, kA[0] + 2 * kB[0]);
  EXPECT_EQ(r[3].mass, kA[6] - 3);  // burnt out at 1.5 s
  EXPECT_EQ(r[4].x0, kA[0] + 3 * kB[0]);
}

TEST(TrajectoryCsv, SampleZeroGivesEveryStepEnd) {
  const auto r = fly(0.0);
  // launch, the ends of the three steps (1.5, 2, 3.25) and the two events.
  ASSERT_EQ(r.size(), 6u);
  const double want_t[] = {0, 1.5, 1.5, 2, 3.25, 3.25};
  const char* want_event[] = {"launch", "", "burnout", "", "", "apoapsis"};
  for (size_t k = 0; k < r.size(); ++k) {
    EXPECT_EQ(r[k].t_s, want_t[k]) << k;
    EXPECT_EQ(r[k].event, want_event[k]) << k;
  }
  EXPECT_EQ(r[4].x0, kA[0] + 3.25 * kB[0]);
}

TEST(TrajectoryCsv, FramesWithoutPolynomialsGiveTheirStartsAndEvents) {
  std::FILE* f = std::tmpfile();
  Planet mars;
  TrajectoryCsv csv(f, mars, nullptr, 1.0);
  csv.start(kA);
  csv.frame(0, kA, {}, {FlightEvent{0, "liftoff", "", kA}});
  csv.frame(2, kA, {}, {});
  const auto r = rows_of(f);
  std::fclose(f);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[1].event, "liftoff");
  EXPECT_EQ(r[2].t_s, 2.0);
  EXPECT_EQ(r[2].event, "");
}
