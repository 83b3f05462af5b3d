// marsim-atmosphere's command lines (issue 8, section 5): every number is
// parsed strictly; a bad one is exit 2 with a message naming the argument,
// never a default (ask read "--height-km abc" as 0 km through atof).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "testing/text_files.h"

namespace {

struct Result {
  int status = -1;  // exit status, or -1 after a signal
  std::string err;
};

Result run(const std::string& args) {
  const std::string err = ::testing::TempDir() + "marsim_cli_" + std::to_string(::getpid()) + ".err";
  const int st = std::system((std::string(MARSIM_ATMOSPHERE_TOOL) + " " + args + " > /dev/null 2> " + err).c_str());
  Result r;
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.err = marsim::test::read_text(err);
  std::remove(err.c_str());
  return r;
}

const std::string kTable = std::string(MARSIM_SOURCE_DIR) + "/data/mars-gram/MarsGRAMNominal.txt";

TEST(AtmosphereCli, AskParsesEveryNumberStrictly) {
  // Each fails before any LCM traffic: no server is needed.
  for (auto [args, msg] : std::vector<std::pair<std::string, std::string>>{
           {"--height-km abc", "marsim-atmosphere ask: --height-km: 'abc' is not a number\n"},
           {"--height-km 5km", "marsim-atmosphere ask: --height-km: '5km' is not a number\n"},
           {"--height-km ''", "marsim-atmosphere ask: --height-km: '' is not a number\n"},
           {"--height-km nan", "marsim-atmosphere ask: --height-km: 'nan' is not finite\n"},
           {"--height-km 1e999", "marsim-atmosphere ask: --height-km: '1e999' is out of range\n"},
           {"--height-km 5 --lat 0x10", "marsim-atmosphere ask: --lat: '0x10' is not a number\n"},
           {"--height-km 5 --lat 91", "marsim-atmosphere ask: --lat: 91 is outside [-90, 90]\n"},
           {"--height-km 5 --lon", "marsim-atmosphere ask: --lon needs a value\n"},
           {"--height-km 5 --wait 1e300", "marsim-atmosphere ask: --wait: 1e300 is outside (0, 3600] s\n"},
           {"--height-km 5 --wait -1", "marsim-atmosphere ask: --wait: -1 is outside (0, 3600] s\n"},
           {"--height-km 5 --hieght 3", "marsim-atmosphere ask: unknown argument --hieght\n"},
       }) {
    const Result r = run("ask " + args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(r.err, msg) << args;
  }
}

TEST(AtmosphereCli, FitAndQueryParseEveryNumberStrictly) {
  for (auto [args, msg] : std::vector<std::pair<std::string, std::string>>{
           {"query --table " + kTable + " --height-km 5x", "marsim-atmosphere: --height-km: '5x' is not a number\n"},
           {"query --table " + kTable + " --height-km 5 --lat ' 5'", "marsim-atmosphere: --lat: ' 5' is not a number\n"},
           {"fit " + kTable + " --t-tol 0", "marsim-atmosphere: --t-tol: 0 is outside (0, 1000]\n"},
           {"fit " + kTable + " --rho-tol nan", "marsim-atmosphere: --rho-tol: 'nan' is not finite\n"},
           {"fit " + kTable + " --rho-tol -0.1", "marsim-atmosphere: --rho-tol: -0.1 is outside (0, 10]\n"},
       }) {
    const Result r = run(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(r.err, msg) << args;
  }
  // And a good query answers.
  EXPECT_EQ(run("query --table " + kTable + " --height-km 50").status, 0);
}

// The table cases of issue 8 end to end: a flight on a table with a 1e-300
// density never ended; a cut table flew with the apoapsis 0.3 km off. Both
// are now refused before the flight (exit 2, the file and the line).
TEST(MarsimSolo, RefusesAnOutlierOrACutTableNamingTheLine) {
  const std::string text = marsim::test::read_text(kTable);
  const std::string dir = ::testing::TempDir() + "marsim_solo_table_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(std::string(MARSIM_SOURCE_DIR) + "/data/mars-gram/MarsGRAM_namelist.txt",
                             dir + "/MarsGRAM_namelist.txt");
  const std::string table = dir + "/MarsGRAMNominal.txt";
  auto fly = [&](const std::string& t) {
    std::ofstream(table) << t;
    const std::string err = dir + "/err.txt";
    const int st = std::system((std::string(MARSIM_SOLO) + " " + MARSIM_SOURCE_DIR +
                                "/scenarios/mars_woolley.ini --set atmosphere.table=" + table + " > /dev/null 2> " + err)
                                   .c_str());
    return std::make_pair(WIFEXITED(st) ? WEXITSTATUS(st) : -1, marsim::test::read_text(err));
  };
  // Line 3 is the 0.5 km row, density 1.394E-02.
  std::string outlier = text;
  ASSERT_NE(outlier.find("1.394E-02"), std::string::npos);
  outlier.replace(outlier.find("1.394E-02"), 9, "1.000E-300");
  auto [rc, err] = fly(outlier);
  EXPECT_EQ(rc, 2) << err;
  EXPECT_NE(err.find(table + ":3: the ln rho fit misses its criteria in section 1"), std::string::npos) << err;
  // The first 300 lines: header and 299 of the namelist's NPOS = 401 rows.
  size_t at = 0;
  for (int i = 0; i < 300; ++i) at = text.find('\n', at) + 1;
  std::tie(rc, err) = fly(text.substr(0, at));
  EXPECT_EQ(rc, 2) << err;
  EXPECT_NE(err.find(table + ":300: the table ends after 299 rows"), std::string::npos) << err;
  // The table as shipped, in the same folder, flies.
  std::tie(rc, err) = fly(text);
  EXPECT_EQ(rc, 0) << err;
  std::filesystem::remove_all(dir);
}

}  // namespace
