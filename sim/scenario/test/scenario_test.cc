// Every rejection of bad scenario input names the file, line and key; the
// tool exits with code 2. And a run is deterministic: the same scenario twice
// gives byte-identical summary and CSV.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "sim/scenario/scenario.h"
#include "testing/text_files.h"

namespace marsim {
namespace {

using marsim::test::read_text;

const std::string kDir = std::string(MARSIM_SOURCE_DIR) + "/scenarios";

// Writes the Woolley scenario with one line replaced (or text appended)
// into a temporary file next to the real one, so that the table path
// resolves; *line is the line number of the replaced (or first appended) text.
std::string variant(const std::string& from, const std::string& to, int* line) {
  std::string text = read_text(kDir + "/mars_woolley.ini");
  size_t at = text.size();
  if (!from.empty()) {
    at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  } else {
    text += to;
  }
  *line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
  const std::string path = kDir + "/.test_variant_" + std::to_string(::getpid()) + ".ini";
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::string& path, const std::vector<std::string>& sets = {}) {
  try {
    load_scenario(path, sets);
  } catch (const ConfigError& e) {
    std::remove(path.c_str());
    return e.what();
  }
  std::remove(path.c_str());
  return "";
}

struct Bad {
  std::string from, to;
  int line_offset;  // from the replaced line to the one the error names
  std::string expect;
};

TEST(Scenario, ShippedScenariosLoad) {
  for (const char* name : {"mars_woolley.ini", "mars_benito.ini"}) {
    const Scenario s = load_scenario(kDir + "/" + name);
    EXPECT_GT(s.vehicle.thrust_N, 0);
  }
  const Scenario w = load_scenario(kDir + "/mars_woolley.ini");
  EXPECT_EQ(w.vehicle.isp_s, 256);
  EXPECT_EQ(w.launch.longitude_deg, 74.5);
  EXPECT_EQ(w.coast.until, CoastUntil::kApoapsis);
  EXPECT_EQ(*w.target.apoapsis_km, 390);
}

TEST(Scenario, RejectsBadInputNamingFileLineAndKey) {
  const std::vector<Bad> cases = {
      {"isp_s = 256", "isp_s = 0", 0, "[vehicle] isp_s: 0 must be in (0, 1e5]"},
      {"mass_kg = 267.4", "mass_kg = -5", 0, "[vehicle] mass_kg: -5 must be in (0, 1e10]"},
      {"latitude_deg = 0", "latitude_deg = 100", 0, "[launch] latitude_deg: 100 must be in [-90, 90]"},
      {"thrust_N = 3560", "thrust_N = 3.5.6", 0, "[vehicle] thrust_N: '3.5.6' is not a number"},
      {"thrust_N = 3560", "thrust_N = abc", 0, "[vehicle] thrust_N: 'abc' is not a number"},
      {"thrust_N = 3560", "thrust_N = 3560\nthrust_newtons = 3560", 1, "[vehicle] thrust_newtons: unknown key"},
      {"thrust_N = 3560", "", -1, "[vehicle] thrust_N: missing required key"},
      {"thrust_N = 3560", "thrust_n = 3560", 0, "[vehicle] thrust_n: unknown key; did you mean thrust_N?"},
      {"isp_s = 256", "isp_s = 256\ndrag_area_m2 = 1", 1, "[vehicle] drag_area_m2: unknown key"},
      {"until = apoapsis", "until = apoapsis\nmax_time = 10", 1, "[coast] max_time: unknown key; did you mean max_time_s?"},
      {"duration_s = 142.5", "duration_s = 142.5\nduration_s = 100", 1, "[burn] duration_s: duplicate key"},
      {"drag = on", "drag = maybe", 0, "[vehicle] drag: 'maybe' is not on/off"},
      {"until = apoapsis", "until = forever", 0, "[coast] until: 'forever' is not one of"},
      {"method = tsi", "method = rk9", 0, "[integrator] method: 'rk9' is not one of"},
      {"tolerance = 1e-12", "tolerance = 0", 0, "[integrator] tolerance: 0 must be in"},
      {"", "\n[vehical]\nx = 1\n", 1, "[vehical]: unknown section"},
      {"heading_deg = 90", "heading_deg 90", 0, "expected 'key = value'"},
      {"table = ../data/mars-gram/MarsGRAMNominal.txt", "table = nowhere.txt", 0, "[atmosphere] table: no such file"},
      {"apoapsis_km = 390", "apoapsis_km = -3", 0, "[target] apoapsis_km: -3 must be in (0, 1e6] (above the surface, km MOLA)"},
      {"tolerance = 1e-12", "tolerance = 1e-12\norder = 7.5", 1, "[integrator] order: must be 'auto' or a whole number"},
  };
  for (const auto& c : cases) {
    int line = 0;
    const std::string path = variant(c.from, c.to, &line);
    const std::string want = path + ":" + std::to_string(line + c.line_offset) + ": " + c.expect;
    const std::string msg = error_of(path);
    EXPECT_EQ(msg.substr(0, want.size()), want);
  }
}

// Every range an error states is the range checked: a value just past each
// bound docs/model.md gives is refused with exactly that range. (Ground
// speed said "must be > 0" for 1e7, whose real range is (0, 1e5].)
TEST(Scenario, ErrorsStateTheRangeTheyCheck) {
  struct Past {
    const char* scenario;
    std::string set;
    const char* expect;
  };
  const std::vector<Past> cases = {
      {"mars_woolley.ini", "launch.ground_speed_m_s=1e7", "[launch] ground_speed_m_s: 1e7 must be in (0, 1e5]"},
      {"mars_woolley.ini", "launch.ground_speed_m_s=100000.001", "100000.001 must be in (0, 1e5]"},
      {"mars_woolley.ini", "launch.ground_speed_m_s=0", "0 must be in (0, 1e5] (gimbal angles need a velocity direction)"},
      {"mars_guided.ini", "launch.ground_speed_m_s=1e7", "[launch] ground_speed_m_s: 1e7 must be in [0, 1e5]"},
      {"mars_guided.ini", "launch.ground_speed_m_s=-1", "-1 must be in [0, 1e5]"},
      {"mars_woolley.ini", "burn.duration_s=2e6", "[burn] duration_s: 2e6 must be in [0, 1e6]"},
      {"mars_woolley.ini", "burn.duration_s=-1", "[burn] duration_s: -1 must be in [0, 1e6]"},
      {"mars_woolley.ini", "target.apoapsis_km=2e6", "[target] apoapsis_km: 2e6 must be in (0, 1e6]"},
      {"mars_guided.ini", "guidance.target_altitude_km=2e5", "[guidance] target_altitude_km: 2e5 must be in (0, 1e5]"},
      {"mars_guided.ini", "guidance.period_s=2e4", "[guidance] period_s: 2e4 must be in [0.01, 1e4]"},
      {"mars_woolley.ini", "vehicle.thrust_N=2e10", "[vehicle] thrust_N: 2e10 must be in (0, 1e10]"},
      {"mars_woolley.ini", "vehicle.isp_s=2e5", "[vehicle] isp_s: 2e5 must be in (0, 1e5]"},
      {"mars_woolley.ini", "vehicle.reference_area_m2=2e4", "[vehicle] reference_area_m2: 2e4 must be in [0, 1e4]"},
      {"mars_woolley.ini", "planet.mu_m3_s2=2e21", "[planet] mu_m3_s2: 2e21 must be in [0, 1e21] (0: no gravity)"},
  };
  for (const auto& c : cases) {
    try {
      load_scenario(kDir + "/" + c.scenario, {c.set});
      ADD_FAILURE() << c.set << " accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(c.expect), std::string::npos) << c.set << ": " << e.what();
    }
  }
}

TEST(Scenario, SetOverridesAndItsErrorsNameTheOption) {
  const Scenario s = load_scenario(kDir + "/mars_woolley.ini", {"burn.eps_deg=-0.5", "integrator.method=rkf78"});
  EXPECT_EQ(s.burn.eps_deg, -0.5);
  EXPECT_EQ(s.integrator.method, "rkf78");
  try {
    load_scenario(kDir + "/mars_woolley.ini", {"vehicle.isp_s=-1"});
    FAIL() << "accepted a negative Isp";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("--set vehicle.isp_s=-1: [vehicle] isp_s: -1 must be in (0, 1e5]"),
              std::string::npos) << e.what();
  }
  EXPECT_THROW(load_scenario(kDir + "/mars_woolley.ini", {"vehicle.colour=red"}), ConfigError);
  EXPECT_THROW(load_scenario(kDir + "/mars_woolley.ini", {"nodot=1"}), ConfigError);
}

// A file read once gives, with overrides in memory, the scenario the file
// read with them gives; the text it was read from is not changed by them,
// and the file is not read again (it is gone when the scenarios are made).
TEST(ScenarioText, OverridesInMemoryGiveWhatTheFileReadWithThemGives) {
  int line = 0;
  const std::string path = variant("", "\n", &line);
  const ScenarioText text = ScenarioText::read(path);
  EXPECT_EQ(text.bytes(), read_text(path));
  const Scenario direct = load_scenario(path, {"burn.eps_deg=-0.5"});
  std::remove(path.c_str());
  const ScenarioText set = text.with({"burn.eps_deg=-0.5"});
  EXPECT_EQ(set.load().burn.eps_deg, -0.5);
  EXPECT_EQ(text.load({"burn.eps_deg=-0.5"}).burn.eps_deg, direct.burn.eps_deg);
  EXPECT_EQ(set.load({"burn.eps_deg=0.25"}).burn.eps_deg, 0.25);  // the later override wins, as with --set
  EXPECT_NE(text.load().burn.eps_deg, -0.5);                      // the text read is unchanged
  EXPECT_EQ(set.value("burn", "eps_deg")->text, "-0.5");
  EXPECT_EQ(set.value("burn", "eps_deg")->origin, "--set burn.eps_deg=-0.5");
  EXPECT_EQ(text.value("burn", "no_such_key"), nullptr);
  try {
    text.load({"vehicle.isp_dgr=1"});
    FAIL() << "accepted an unknown key";
  } catch (const ConfigError& e) {  // the key table still refuses it, naming the override
    EXPECT_NE(std::string(e.what()).find("--set vehicle.isp_dgr=1: [vehicle] isp_dgr: unknown key"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(text.with({"nodot=1"}), ConfigError);
  EXPECT_THROW(ScenarioText().load(), std::logic_error);
  EXPECT_THROW(ScenarioText::read(path), ConfigError);  // removed above
}

// What a sweep file needs of the reader: dotted keys, each section once,
// the order of sections and keys as written; the scenarios' rules stay.
TEST(Ini, SweepSyntaxDottedKeysUniqueSectionsAndFileOrder) {
  const IniSyntax sweep{true, false};
  const Ini ini = Ini::parse_string("[sweep]\nb = 1\na = 2\n[axes]\nz.k = 1\nlaunch.x = 2\n", "s.sweep", sweep);
  EXPECT_EQ(ini.sections(), (std::vector<std::string>{"sweep", "axes"}));
  EXPECT_EQ(ini.keys("sweep"), (std::vector<std::string>{"b", "a"}));
  EXPECT_EQ(ini.keys("axes"), (std::vector<std::string>{"z.k", "launch.x"}));
  EXPECT_EQ(ini.peek("axes", "launch.x")->origin, "s.sweep:6");
  auto error = [](const std::string& text, const IniSyntax& syntax) {
    try {
      Ini::parse_string(text, "s.sweep", syntax);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error("[a]\nx = 1\n[a]\ny = 2\n", sweep), "s.sweep:3: duplicate section [a] (first at s.sweep:1)");
  EXPECT_EQ(error("[a]\nx = 1\n[a]\ny = 2\n", IniSyntax{}), "");  // a scenario may repeat a header
  EXPECT_NE(error("[a]\nx.y = 1\n", IniSyntax{}).find("s.sweep:2: [a] key 'x.y' is not a name"), std::string::npos);
  EXPECT_NE(error("[a]\nx y = 1\n", sweep).find("s.sweep:2: [a] key 'x y' is not a name (letters, digits, _ and ."),
            std::string::npos);
  EXPECT_NE(error("[a]\nx.y = 1\nx.y = 2\n", sweep).find("s.sweep:3: [a] x.y: duplicate key (first at s.sweep:2)"),
            std::string::npos);
  EXPECT_NE(error("[a]\nx = \x01\n", sweep).find("s.sweep:2: a control byte 0x01"), std::string::npos);
}

int run(const std::string& args) {
  const int rc = std::system((std::string(MARSIM_SOLO) + " " + args + " >/dev/null 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

TEST(MarsimSolo, ExitsWithCode2OnBadScenario) {
  EXPECT_EQ(run(kDir + "/mars_woolley.ini --set vehicle.isp_s=0"), 2);
  EXPECT_EQ(run(kDir + "/does_not_exist.ini"), 2);
  EXPECT_EQ(run(kDir + "/mars_woolley.ini --integrator nope"), 2);
}

// --check reads and checks, and runs nothing: no trajectory is written,
// for a flight or a workshop problem; a bad value is still exit code 2.
TEST(MarsimSolo, CheckValidatesWithoutRunning) {
  for (const char* name : {"mars_woolley.ini", "decay.ini", "shm.ini"}) {
    const std::string csv = ::testing::TempDir() + "marsim_check_" + std::to_string(::getpid()) + ".csv";
    std::remove(csv.c_str());
    EXPECT_EQ(run(kDir + "/" + name + " --check --trajectory-csv " + csv), 0) << name;
    std::ifstream written(csv);
    EXPECT_FALSE(written.good()) << name << ": --check wrote a trajectory";
  }
  EXPECT_EQ(run(kDir + "/decay.ini --check --set integrator.method=nope"), 2);
}

TEST(MarsimSolo, CorruptAtmosphereTableIsAConfigurationError) {
  // A copy of the shipped table with one density made negative.
  const std::string table = ::testing::TempDir() + "marsim_bad_table_" + std::to_string(::getpid()) + ".txt";
  std::string text = read_text(std::string(MARSIM_SOURCE_DIR) + "/data/mars-gram/MarsGRAMNominal.txt");
  const auto at = text.find("1.394E-02");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 9, "-1.39E-02");
  std::ofstream(table) << text;
  const std::string err = ::testing::TempDir() + "marsim_bad_table.err";
  const int rc = std::system((std::string(MARSIM_SOLO) + " " + kDir + "/mars_woolley.ini --set atmosphere.table=" +
                              table + " > /dev/null 2> " + err).c_str());
  EXPECT_EQ(WEXITSTATUS(rc), 2);
  EXPECT_NE(read_text(err).find(table + ":3: column Denkgm3: density must be > 0"), std::string::npos) << read_text(err);
  std::remove(table.c_str());
  std::remove(err.c_str());
}

TEST(MarsimSolo, WorkshopExercisesAgainstTheirAnalyticSolutions) {
  const std::string tmp = ::testing::TempDir() + "marsim_ws_" + std::to_string(::getpid()) + ".json";
  auto max_error = [&](const std::string& scenario, const std::string& method) {
    EXPECT_EQ(run(kDir + "/" + scenario + " --integrator " + method + " --summary-json " + tmp), 0);
    // The largest of the components' errors (marsim.workshop.v2: "max_error": {"n": ...}).
    const std::string j = read_text(tmp);
    const auto at = j.find("\"max_error\": {");
    EXPECT_NE(at, std::string::npos) << j;
    if (at == std::string::npos) return std::nan("");
    const std::string body = j.substr(at + 14, j.find('}', at) - at - 14);
    double largest = -1;
    for (auto c = body.find(": "); c != std::string::npos; c = body.find(": ", c + 2))
      largest = std::max(largest, std::stod(body.substr(c + 2)));
    EXPECT_GE(largest, 0) << j;
    return largest;
  };
  // Decay over 500 yr in 20-yr steps: Euler is off by percents, RK4 by 1e-6, TSI exact.
  EXPECT_GT(max_error("decay.ini", "euler"), 1e-2);
  EXPECT_LT(max_error("decay.ini", "rk4"), 5e-6);
  EXPECT_LT(max_error("decay.ini", "tsi"), 1e-14);
  // Harmonic motion over 20 s in 0.1 s steps.
  EXPECT_GT(max_error("shm.ini", "euler"), 0.5);
  EXPECT_LT(max_error("shm.ini", "rk4"), 5e-5);
  EXPECT_LT(max_error("shm.ini", "tsi"), 1e-13);
  std::remove(tmp.c_str());
  EXPECT_EQ(run(kDir + "/decay.ini --set decay.half_life=-1"), 2);
}

TEST(MarsimSolo, SameScenarioTwiceGivesIdenticalSummaryAndCsv) {
  const std::string tmp = ::testing::TempDir() + "marsim_det_" + std::to_string(::getpid());
  for (const char* method : {"tsi", "rkf78"}) {
    for (int i = 0; i < 2; ++i) {
      const std::string a = tmp + "_" + std::to_string(i);
      ASSERT_EQ(run(kDir + "/mars_woolley.ini --integrator " + method + " --no-wall-time --summary-json " +
                    a + ".json --trajectory-csv " + a + ".csv"),
                0);
    }
    const std::string j0 = read_text(tmp + "_0.json"), j1 = read_text(tmp + "_1.json");
    const std::string c0 = read_text(tmp + "_0.csv"), c1 = read_text(tmp + "_1.csv");
    EXPECT_FALSE(j0.empty());
    EXPECT_NE(j0.find("\"schema\": \"marsim.summary.v2\""), std::string::npos);
    EXPECT_GT(c0.size(), 1000u);
    EXPECT_EQ(j0, j1) << method;
    EXPECT_EQ(c0, c1) << method;
  }
}

}  // namespace
}  // namespace marsim
