// The scenario cases issue 8 found, each refused with file:line:key (or run
// honestly), and the rules that refuse configuration that cannot fly
// (docs/model.md, "Validation rules"). Each case failed on the old reader.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "sim/scenario/scenario.h"
#include "testing/text_files.h"

namespace marsim {
namespace {

using marsim::test::read_text;

const std::string kDir = std::string(MARSIM_SOURCE_DIR) + "/scenarios";

// A shipped scenario with `from` replaced by `to`, written beside it (so
// that its table resolves); *line: the line `to` starts on.
std::string variant(const std::string& name, const std::string& from, const std::string& to, int* line) {
  std::string text = read_text(kDir + "/" + name);
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at == std::string::npos) return "";
  text.replace(at, from.size(), to);
  *line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
  const std::string path = kDir + "/.test_hardening_" + std::to_string(::getpid()) + ".ini";
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string error_of(const std::string& path, const std::vector<std::string>& sets = {}) {
  std::string msg;
  try {
    load_scenario(path, sets);
  } catch (const ConfigError& e) {
    msg = e.what();
  }
  if (path.find(".test_hardening_") != std::string::npos) std::remove(path.c_str());
  return msg;
}

struct Bad {
  std::string scenario, from, to, expect;  // expect: after "path:line: "
  std::string at = "";  // the line the error names begins so; "": the replacement's first line
};

// The number of the first line of `path` that begins with `start`.
int line_of(const std::string& path, const std::string& start) {
  std::istringstream in(read_text(path));
  std::string l;
  for (int n = 1; std::getline(in, l); ++n)
    if (l.rfind(start, 0) == 0) return n;
  return 0;
}

// Each refused with the file, the line of the replacement and the key.
TEST(ScenarioHardening, FoundCasesAndImpossibleFlightsNameFileLineAndKey) {
  const std::vector<Bad> cases = {
      // Found: a NUL ended the value (267.4 was read, "-5" never seen).
      {"mars_woolley.ini", "mass_kg = 267.4", std::string("mass_kg = 267.4\0 -5", 19), "a NUL byte 0x00 at column 16"},
      {"mars_woolley.ini", "mass_kg = 267.4", "mass_kg = 267.4\x01", "a control byte 0x01 at column 16"},
      {"mars_woolley.ini", "mass_kg = 267.4", "mass_kg = 267\xff.4", "a byte 0xff at column 14 that is not UTF-8"},
      // Found: an altitude no flight reaches became the time limit.
      {"mars_woolley.ini", "until = apoapsis", "until = altitude_km=1e300", "[coast] until: altitude_km must be in"},
      {"coast_only.ini", "until = time_s=20", "until = time_s=1e300", "[coast] until: ends at or after max_time_s"},
      // Strict numbers: decimal only, within a double.
      {"mars_woolley.ini", "thrust_N = 3560", "thrust_N = 0x1p3", "[vehicle] thrust_N: '0x1p3' is not a number"},
      {"mars_woolley.ini", "thrust_N = 3560", "thrust_N = 1e-400", "[vehicle] thrust_N: '1e-400' is out of a double's range"},
      {"mars_woolley.ini", "thrust_N = 3560", "thrust N = 3560", "[vehicle] key 'thrust N' is not a name"},
      // Values that overflow.
      {"mars_woolley.ini", "thrust_N = 3560", "thrust_N = 8.5e305", "[vehicle] thrust_N: 8.5e305 must be in (0, 1e10]"},
      {"lunar_ascent.ini", "thrust_N = 15557.838", "thrust_N = 1e9", "[vehicle] thrust_N: 1e9 N on the 2150 kg left at burn-out is 465116 m/s^2, above 1e5"},
      // Propellant: Woolley's 142.5 s burn needs 202.07 kg.
      {"mars_woolley.ini", "duration_s = 142.5", "duration_s = 300", "[burn] duration_s: 300 s at 1.41804 kg/s burns 425.413 kg, the whole vehicle's 267.4 kg"},
      {"mars_woolley.ini", "mass_kg = 267.4", "mass_kg = 267.4\ndry_mass_kg = 100", "[burn] duration_s: 142.5 s at 1.41804 kg/s burns 202.071 kg, more than the 167.4 kg", "duration_s"},
      {"lunar_ascent.ini", "dry_mass_kg = 2150", "dry_mass_kg = 0", "[burn] duration_s: 1000 s at", "duration_s"},
      // Angles out of range.
      {"mars_woolley.ini", "eps_deg = -0.146046932572", "eps_deg = 100", "[burn] eps_deg: 100 must be in [-90, 90]"},
      {"mars_woolley.ini", "flight_path_deg = 89", "flight_path_deg = 90.5", "[launch] flight_path_deg: 90.5 must be in [-90, 90]"},
      // Orders below the smallest that works (they ran for minutes).
      {"mars_woolley.ini", "tolerance = 1e-12", "tolerance = 1e-12\norder = 3", "[integrator] order: 3 at tolerance 1e-12 steps by about tolerance^(1/(order-1)) = 1e-06 of the flight's time scale: the lowest order that works is 4", "order"},
      {"mars_woolley.ini", "tolerance = 1e-12", "tolerance = 1e-6\norder = 2", "the lowest order that works is 3", "order"},
      // Found here: a table name too long for the system ended
      // marsim-solo with an uncaught std::filesystem_error (SIGABRT).
      {"mars_woolley.ini", "table = ../data/mars-gram/MarsGRAMNominal.txt", "table = " + std::string(5000, 'a'), "[atmosphere] table: no such file: aaaa"},
      {"mars_woolley.ini", "table = ../data/mars-gram/MarsGRAMNominal.txt", "table = /", "[atmosphere] table: not a regular file: /"},
      // Found here: a guidance poll of 1e-9 s never ended.
      {"mars_guided.ini", "period_s = 2", "period_s = 1e-9", "[guidance] period_s: 1e-9 must be in [0.01, 1e4] (s between polls)"},
      // Found: the inclination error named no file or line (it came from the guidance).
      {"mars_guided.ini", "latitude_deg = 0", "latitude_deg = 60", "[target] inclination_deg: 45 deg cannot be reached from latitude 60 deg", "inclination_deg"},
  };
  for (const auto& c : cases) {
    int line = 0;
    const std::string path = variant(c.scenario, c.from, c.to, &line);
    if (!c.at.empty()) line = line_of(path, c.at);
    const std::string msg = error_of(path);
    const std::string want_prefix = path + ":" + std::to_string(line) + ": ";
    EXPECT_EQ(msg.rfind(want_prefix, 0), 0u) << c.to << "\n -> " << msg;
    EXPECT_NE(msg.find(c.expect), std::string::npos) << c.to << "\n -> " << msg;
  }
}

TEST(ScenarioHardening, ProfileAnglesAreInTheBurnsRanges) {
  const std::string msg = error_of(kDir + "/mars_woolley.ini", {"guidance.mode=profile", "guidance.profile=0 0 0; 10 100 0"});
  EXPECT_NE(msg.find("--set guidance.profile=0 0 0; 10 100 0: [guidance] profile: row ' 10 100 0': eps_deg 100 must be in [-90, 90]"),
            std::string::npos) << msg;
  EXPECT_NE(error_of(kDir + "/mars_woolley.ini", {"guidance.mode=profile", "guidance.profile_mode=attitude",
                                                  "guidance.profile=0 90 90; 10 80 400"}).find("azimuth_deg 400 must be in [-360, 360]"),
            std::string::npos);
  EXPECT_NE(error_of(kDir + "/mars_woolley.ini", {"guidance.mode=profile", "guidance.profile=0 0 0; 10 nan 0"})
                .find("'nan' is not a number"),
            std::string::npos);
  // In range, in attitude mode, a pitch of 80 deg is fine.
  EXPECT_EQ(error_of(kDir + "/mars_woolley.ini", {"guidance.mode=profile", "guidance.profile_mode=attitude",
                                                  "guidance.profile=0 90 90; 10 80 90"}), "");
}

// Found: a 20 MB line came back whole in the error. Echoes are cut to about
// 80 characters, and every message stays short.
TEST(ScenarioHardening, HugeLinesAreNotEchoedWhole) {
  const std::string huge(20 << 20, '7'), big(2 << 20, '7');
  for (const std::string& to : {"thrust_N = " + huge, big, "[" + big + "]", big + " = 1", "thrust_N = 3560\nx" + big + " = 1",
                                "thrust_N = 3560\nsource = " + big}) {
    int line = 0;
    const std::string path = variant("mars_woolley.ini", "thrust_N = 3560", to, &line);
    const std::string msg = error_of(path);
    EXPECT_EQ(msg.rfind(path + ":", 0), 0u) << msg.substr(0, 200);
    EXPECT_LT(msg.size(), path.size() + 250) << msg.substr(0, 300);
  }
  const std::string msg = error_of(kDir + "/mars_woolley.ini", {"vehicle.thrust_N=" + huge});
  EXPECT_LT(msg.size(), 400u);
  EXPECT_NE(msg.find("..."), std::string::npos) << msg;
  EXPECT_NE(error_of(kDir + "/mars_woolley.ini", {std::string("vehicle.thrust_N=35\0" "60", 20)}).find("a NUL byte"),
            std::string::npos);
}

TEST(ScenarioHardening, ShippedScenariosStayValid) {
  for (const char* name : {"mars_woolley.ini", "mars_benito.ini", "mars_guided.ini", "lunar_ascent.ini",
                           "staging_one.ini", "staging_two.ini", "coast_only.ini"})
    EXPECT_EQ(error_of(kDir + "/" + name), "") << name;
  // A launch from rest under closed-loop guidance is legal.
  EXPECT_EQ(error_of(kDir + "/mars_guided.ini", {"launch.ground_speed_m_s=0"}), "");
  // The lowest orders that work, and any order for Runge-Kutta.
  EXPECT_EQ(error_of(kDir + "/mars_woolley.ini", {"integrator.order=4"}), "");
  EXPECT_EQ(error_of(kDir + "/mars_woolley.ini", {"integrator.order=3", "integrator.tolerance=1e-8"}), "");
  EXPECT_EQ(error_of(kDir + "/mars_woolley.ini", {"integrator.order=2", "integrator.method=rkf78"}), "");
  // The propellant rule's tolerance, in fixed mode: the 142.5 s burn needs
  // 202.0712 kg; a dry mass of 65.33 kg leaves 202.07 kg (5e-6 short: a
  // rounded figure), 65.5 kg leaves 201.9 kg (8e-4 short: refused).
  EXPECT_EQ(error_of(kDir + "/mars_woolley.ini", {"vehicle.dry_mass_kg=65.33"}), "");
  EXPECT_NE(error_of(kDir + "/mars_woolley.ini", {"vehicle.dry_mass_kg=65.5"}).find("more than the 201.9 kg of propellant"),
            std::string::npos);
}

int sh(const std::string& command, const std::string& out) {
  const int rc = std::system((command + " > " + out + " 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}
int solo(const std::string& args, const std::string& out) { return sh(std::string(MARSIM_SOLO) + " " + args, out); }

// Found: the workshop summary wrote the name unescaped (invalid JSON).
TEST(ScenarioHardening, WorkshopSummaryIsValidJsonWhateverTheName) {
  const std::string tmp = ::testing::TempDir() + "marsim_wsname_" + std::to_string(::getpid());
  const std::string name = "Pu-238 \"nominal\" \\ test \xc3\xa9";
  std::string text = read_text(kDir + "/decay.ini");
  text.replace(text.find("name = decay"), 12, "name = " + name);
  std::ofstream(tmp + ".ini") << text;
  ASSERT_EQ(solo(tmp + ".ini --summary-json " + tmp + ".json", tmp + ".out"), 0) << read_text(tmp + ".out");
  // python3 parses it and gives the name back.
  std::ofstream(tmp + ".py") << "import json, sys\nprint(json.load(open(sys.argv[1], encoding='utf-8'))['scenario'], end='')\n";
  ASSERT_EQ(sh("python3 " + tmp + ".py " + tmp + ".json", tmp + ".name"), 0) << read_text(tmp + ".name");
  EXPECT_EQ(read_text(tmp + ".name"), name);
  for (const char* ext : {".ini", ".json", ".out", ".py", ".name"}) std::remove((tmp + ext).c_str());
}

// Workshop values that overflow or cannot finish.
TEST(ScenarioHardening, WorkshopProblemsThatCannotRunAreRefused) {
  const std::string out = ::testing::TempDir() + "marsim_ws_" + std::to_string(::getpid()) + ".out";
  const std::string decay = kDir + "/decay.ini --check --set ";
  const std::pair<std::string, std::string> cases[] = {
      {"decay.half_life=1e-300", "[decay] half_life: 1e-300 gives ln 2 t_end / half_life = 3.46574e+302"},
      {"integrator.fixed_step_s=1e-6", "[integrator] fixed_step_s: 1e-6 s takes 5e+08 steps"},
      {"integrator.fixed_step_s=400 --set decay.t_end=1e6", "fixed_step_s: 400 s makes rk4 multiply the solution by 1.7"},
      {"integrator.tolerance=1e-30", "[integrator] tolerance: 1e-30 must be in (1e-18, 0.01]"},
  };
  for (const auto& [set, want] : cases) {
    EXPECT_EQ(solo(decay + set, out), 2) << set;
    EXPECT_NE(read_text(out).find(want), std::string::npos) << set << "\n -> " << read_text(out);
    EXPECT_NE(read_text(out).find("--set "), std::string::npos) << read_text(out);
  }
  EXPECT_EQ(solo(kDir + "/shm.ini --check --set shm.omega_rad_s=1e9", out), 2);
  EXPECT_EQ(solo(kDir + "/shm.ini --check --set integrator.method=euler --set integrator.fixed_step_s=1", out), 0);
  std::remove(out.c_str());
}

}  // namespace
}  // namespace marsim
