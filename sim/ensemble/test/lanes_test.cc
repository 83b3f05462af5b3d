// The ensemble mode: jobs on fibers, and flights flown in lanes against the
// same flights flown alone.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sim/ensemble/ensemble.h"
#include "sim/ensemble/fiber.h"
#include "sim/isa/isa.h"
#include "sim/scenario/atmosphere_cache.h"
#include "study/cases.h"
#include "study/csv_file.h"
#include "study/engine.h"
#include "study/run_case.h"
#include "study/sweep_file.h"

namespace marsim::ensemble {
namespace {

TEST(Fiber, SuspendsAndResumesInOrderAndIsReused) {
  Fiber f(64 * 1024);
  std::vector<int> trace;
  for (int job = 0; job < 3; ++job) {
    f.start([&, job] {
      trace.push_back(10 * job + 1);
      f.suspend();
      trace.push_back(10 * job + 2);
    });
    EXPECT_FALSE(f.idle());
    f.resume();
    trace.push_back(10 * job + 5);
    f.resume();
    EXPECT_TRUE(f.idle());
  }
  EXPECT_EQ(trace, (std::vector<int>{1, 5, 2, 11, 15, 12, 21, 25, 22}));
}

TEST(Fiber, AnExceptionInsideIsKeptForTheCaller) {
  Fiber f(64 * 1024);
  f.start([] { throw std::runtime_error("inside"); });
  f.resume();
  EXPECT_TRUE(f.idle());
  const std::exception_ptr e = f.take_error();
  ASSERT_TRUE(e);
  EXPECT_THROW(std::rethrow_exception(e), std::runtime_error);
}

// A job that throws ends the run: the jobs running finish, no new one is
// taken, and the exception comes out of run_in_lanes.
TEST(RunInLanes, AThrowingJobStopsTakingJobsAndIsRethrown) {
  int given = 0, ran = 0;
  auto next = [&](std::function<void()>* job) {
    if (given == 10) return false;
    const int k = given++;
    *job = [&ran, k] {
      ++ran;
      if (k == 2) throw std::runtime_error("job 2");
    };
    return true;
  };
  LaneStats st;
  EXPECT_THROW(run_in_lanes(4, next, &st), std::runtime_error);
  EXPECT_EQ(ran, 3);  // jobs 0, 1, 2: none after the throw
  EXPECT_EQ(st.jobs, 3);
  EXPECT_THROW(run_in_lanes(0, next), std::invalid_argument);
}

const std::string kSweeps = std::string(MARSIM_SOURCE_DIR) + "/study/sweeps/";

// Every instruction set this build has propagators for and this CPU runs:
// the ensemble is tested at each (a flight flies its ISA's copy, and an
// ensemble must see its sweeps whichever copy it is).
std::vector<std::string> isas_here() {
  std::vector<std::string> out;
  for (isa::Isa i : isa::built())
    if (isa::cpu_supports(i)) out.emplace_back(isa::name(i));
  return out;
}

// sp with its cases pinned to `isa` (as marsim-sweep --isa).
study::SweepSpec at_isa(study::SweepSpec sp, const std::string& isa) {
  sp.sets.push_back("integrator.isa=" + isa);
  sp.set_origins.push_back("--isa");
  return sp;
}

// What the scheduler must have done at `isa`: where the build has lane
// kernels for it, swept in lanes (a flight whose sweeps the scheduler never
// sees, or sees but cannot match to its ISA's lane kernels, runs alone and
// would pass the row comparisons all the same); elsewhere, never.
void expect_lanes_used(const LaneStats& st, const std::string& isa, const std::string& what) {
  if (has_lanes(isa)) {
    EXPECT_GT(st.lane_groups, 0) << what << " at " << isa << ": flown alone inside the ensemble";
  } else {
    EXPECT_EQ(st.lane_groups, 0) << what << " at " << isa;
    EXPECT_GT(st.scalar_sweeps, 0) << what << " at " << isa << ": the scheduler saw no sweep";
    std::printf("%s at %s: no lane kernels for this ISA in this build: every sweep alone (%ld)\n", what.c_str(),
                isa.c_str(), st.scalar_sweeps);
  }
}

// A row's fields by column, the timing columns (which differ run to run)
// left out.
std::vector<std::pair<std::string, std::string>> untimed(const study::SweepSpec& sp, const std::string& row) {
  std::vector<std::string> f;
  EXPECT_TRUE(study::csv_split(row, &f)) << row;
  const auto cols = study::csv_columns(sp);
  EXPECT_EQ(f.size(), cols.size());
  std::vector<std::pair<std::string, std::string>> out;
  for (std::size_t i = 0; i < f.size() && i < cols.size(); ++i)
    if (!study::is_timing_column(cols[i])) out.emplace_back(cols[i], f[i]);
  return out;
}

// Flies the cases alone and in `lanes` lanes (one thread): the rows, alone
// and in lanes, and what the scheduler did.
struct Flown {
  std::vector<study::CaseRow> alone, in_lanes;
  LaneStats stats;
};
Flown fly_both(const study::SweepSpec& sp, const std::vector<study::Case>& cases, int lanes) {
  Flown out;
  AtmosphereCache atm_alone, atm_lanes;
  for (const auto& c : cases) out.alone.push_back(study::run_case(sp, c, nullptr, &atm_alone));
  out.in_lanes.resize(cases.size());
  std::size_t next = 0;
  run_in_lanes(lanes, [&](std::function<void()>* job) {
    if (next >= cases.size()) return false;
    const std::size_t i = next++;
    *job = [&, i] { out.in_lanes[i] = study::run_case(sp, cases[i], nullptr, &atm_lanes); };
    return true;
  }, &out.stats);
  return out;
}

// Every case of mc_fixed_no_density's first 40 (one of them impacts) and
// one more made to impact early (a short flight among long ones), flown in
// lanes: its row, apart from the timing columns, is the row of the case
// flown alone, field by field: the ending, the end state (r, v, mass, at
// the sweeps' round-trip digits: every bit), the steps, evaluations and
// event steps. More cases than lanes, so lanes are refilled as flights end.
void every_case_at(const std::string& isa) {
  const study::SweepSpec sp = at_isa(study::parse_sweep_file(kSweeps + "mc_fixed_no_density.sweep"), isa);
  std::vector<study::Case> cases;
  for (long i = 0; i < 40; ++i) cases.push_back(study::case_at(sp, i));
  // Thrust below weight: it falls back within seconds.
  ASSERT_EQ(sp.dispersions[0].key, "vehicle.thrust_N");
  study::Case weak = cases[3];
  weak.draws[0] = "2000";
  cases.insert(cases.begin() + 2, weak);
  const Flown f = fly_both(sp, cases, native_lanes());
  long impacts = 0;
  for (const auto& r : f.alone) impacts += r.ended_by == "impact";
  EXPECT_GE(impacts, 2);
  EXPECT_EQ(f.alone[2].ended_by, "impact");
  ASSERT_EQ(f.stats.jobs, static_cast<long>(cases.size()));
  expect_lanes_used(f.stats, isa, "mc_fixed_no_density");
  // Most sweeps ran in lanes, not alone (4 flights in 6 kernels: a lone
  // request is swept alone after waiting two rounds).
  if (has_lanes(isa)) {
    EXPECT_GT(f.stats.lanes_filled, f.stats.scalar_sweeps) << isa;
  }
  for (std::size_t i = 0; i < cases.size(); ++i) {
    EXPECT_EQ(f.in_lanes[i].ended_by, f.alone[i].ended_by) << isa << " case " << i;
    EXPECT_EQ(untimed(sp, f.in_lanes[i].csv), untimed(sp, f.alone[i].csv)) << isa << " case " << i;
  }
  std::printf("%s, lanes %d: %ld lane sweeps of %ld series, %ld alone\n", isa.c_str(), native_lanes(),
              f.stats.lane_groups, f.stats.lanes_filled, f.stats.scalar_sweeps);
}

TEST(Lanes, EveryCaseFlownInLanesIsTheCaseFlownAlone) {
  for (const std::string& isa : isas_here()) every_case_at(isa);
}

// Lanes of different orders and shapes in one run: the Benito MAV at three
// tolerances (orders 11 and 15 side by side, each grouped with its own
// order, and 19, above the lane kernels' orders: alone), the guided Woolley
// ascent (closed-loop guidance, its attitude-mode burn alone, its coasts in
// lanes) and the Woolley ascent without drag (the vacuum kernels), each
// case's row the row flown alone, at every ISA.
void other_orders_at(const std::string& isa) {
  struct Sweep {
    const char *scenario, *sweep_lines, *axis;
    bool some_without_lane_kernel;  // order 19, the attitude mode's burn
  };
  const Sweep sweeps[] = {
      {"mars_benito.ini", "tolerances = 1e-9, 1e-12, 1e-15\n", "launch.ground_speed_m_s = 0.01, 30, 60", true},
      {"mars_guided.ini", "", "launch.latitude_deg = 0, 0.5, 1, 1.5, 2", true},
      {"mars_woolley.ini", "[set]\nvehicle.drag = off\n", "launch.heading_deg = 80, 85, 90, 95, 100", false}};
  for (const Sweep& w : sweeps) {
    const char* scenario = w.scenario;
    const std::string text = "[sweep]\nscenario = " + std::string(MARSIM_SOURCE_DIR) + "/scenarios/" + scenario +
                             "\nmethods = tsi\n" + w.sweep_lines + "[axes]\n" + w.axis + "\n";
    const study::SweepSpec sp = at_isa(study::parse_sweep_string(text, "t.sweep"), isa);
    std::vector<study::Case> cases;
    for (long i = 0; i < study::num_cases(sp); ++i) cases.push_back(study::case_at(sp, i));
    const Flown f = fly_both(sp, cases, native_lanes());
    std::printf("%s at %s: %zu cases, %ld lane sweeps of %ld series, %ld alone\n", scenario, isa.c_str(),
                cases.size(), f.stats.lane_groups, f.stats.lanes_filled, f.stats.scalar_sweeps);
    expect_lanes_used(f.stats, isa, scenario);
    if (w.some_without_lane_kernel) {
      EXPECT_GT(f.stats.scalar_sweeps, 0) << scenario << " at " << isa;
    }
    for (std::size_t i = 0; i < cases.size(); ++i) {
      EXPECT_EQ(f.in_lanes[i].ended_by, f.alone[i].ended_by) << scenario << " at " << isa << " case " << i;
      EXPECT_EQ(untimed(sp, f.in_lanes[i].csv), untimed(sp, f.alone[i].csv))
          << scenario << " at " << isa << " case " << i;
    }
  }
}

TEST(Lanes, OtherOrdersAndShapesInLanesAreTheCasesFlownAlone) {
  for (const std::string& isa : isas_here()) other_orders_at(isa);
}

// A sweep's result file flown with lanes (two workers, so threads run on
// top of the lanes) is the file flown without, line by line, apart from the
// timing columns.
TEST(Lanes, TheSweepCsvWithLanesIsTheCsvWithout) {
  study::SweepSpec sp = study::parse_sweep_file(kSweeps + "mc_fixed_no_density.sweep");
  sp.samples = 18;  // its first 18 cases (a case's draws depend on the seed and its sample only)
  auto run = [&sp](int lanes, int workers) {
    const std::string path = (std::filesystem::temp_directory_path() /
                              ("marsim_lanes_" + std::to_string(::getpid()) + "_" + std::to_string(lanes) + ".csv"))
                                 .string();
    {
      study::CsvFile out(path, study::csv_header(sp), false);
      study::SweepOptions opt;
      opt.workers = workers;
      opt.lanes = lanes;
      opt.progress = false;
      EXPECT_EQ(study::run_local(sp, out, opt).run, 18);
    }
    std::ifstream in(path);
    std::vector<std::vector<std::pair<std::string, std::string>>> rows;
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, study::csv_header(sp));
    while (std::getline(in, line)) rows.push_back(untimed(sp, line));
    std::filesystem::remove(path);
    return rows;
  };
  const auto without = run(1, 1), with = run(native_lanes(), 2);
  ASSERT_EQ(without.size(), 18u);
  EXPECT_EQ(with, without);
}

}  // namespace
}  // namespace marsim::ensemble
