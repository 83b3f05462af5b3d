// A scenario's data paths: beside the scenario first, then the data folders,
// so a scenario copied out of scenarios/ still finds the shipped tables.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "sim/scenario/data_path.h"
#include "sim/scenario/scenario.h"
#include "testing/text_files.h"

namespace fs = std::filesystem;

namespace marsim {
namespace {

using marsim::test::read_text;

const fs::path kSource(MARSIM_SOURCE_DIR);
const std::string kTable = "../data/mars-gram/MarsGRAMNominal.txt";

// A fresh folder outside the source tree, removed at the end of the test.
class DataPath : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("marsim_data_path_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "scenarios");
    unsetenv("MARSIM_DATA_DIR");
  }
  void TearDown() override {
    unsetenv("MARSIM_DATA_DIR");
    fs::remove_all(dir_);
  }
  fs::path dir_;
};

TEST_F(DataPath, ACopiedScenarioFindsTheShippedTable) {
  const fs::path copy = dir_ / "scenarios" / "woolley_copy.ini";
  fs::copy_file(kSource / "scenarios/mars_woolley.ini", copy);
  const Scenario sc = load_scenario(copy.string());
  ASSERT_EQ(sc.atmosphere.tables.size(), 1u);
  EXPECT_TRUE(fs::equivalent(sc.atmosphere.table, kSource / "data/mars-gram/MarsGRAMNominal.txt"))
      << sc.atmosphere.table;
}

TEST_F(DataPath, TheScenariosOwnFolderComesFirst) {
  fs::create_directories(dir_ / "data/mars-gram");
  fs::copy_file(kSource / "data/mars-gram/MarsGRAMNominal.txt", dir_ / "data/mars-gram/MarsGRAMNominal.txt");
  const auto got = resolve_data_path(kTable, (dir_ / "scenarios/x.ini").string(), nullptr);
  ASSERT_TRUE(got);
  EXPECT_TRUE(fs::equivalent(*got, dir_ / "data/mars-gram/MarsGRAMNominal.txt")) << *got;
}

TEST_F(DataPath, MarsimDataDirIsSearchedBeforeTheShippedData) {
  fs::create_directories(dir_ / "mydata/mars-gram");
  std::ofstream(dir_ / "mydata/mars-gram/MarsGRAMNominal.txt") << "x";
  setenv("MARSIM_DATA_DIR", (dir_ / "mydata").c_str(), 1);
  const auto got = resolve_data_path(kTable, (dir_ / "scenarios/x.ini").string(), nullptr);
  ASSERT_TRUE(got);
  EXPECT_TRUE(fs::equivalent(*got, dir_ / "mydata/mars-gram/MarsGRAMNominal.txt")) << *got;
  // The path as written, too: "mars-gram/..." in a data folder.
  const auto plain = resolve_data_path("mars-gram/MarsGRAMNominal.txt", (dir_ / "scenarios/x.ini").string(), nullptr);
  ASSERT_TRUE(plain);
  EXPECT_TRUE(fs::equivalent(*plain, dir_ / "mydata/mars-gram/MarsGRAMNominal.txt")) << *plain;
}

TEST_F(DataPath, AMissingFileNamesEveryPlaceTried) {
  const fs::path sc = dir_ / "scenarios/missing.ini";
  std::string text = read_text(kSource / "scenarios/mars_woolley.ini");
  const std::string from = "table = " + kTable;
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "table = ../data/nowhere/none.txt");
  std::ofstream(sc) << text;
  try {
    load_scenario(sc.string());
    FAIL() << "a missing table was accepted";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("missing.ini:"), std::string::npos) << what;
    EXPECT_NE(what.find("[atmosphere] table: no such file: ../data/nowhere/none.txt"), std::string::npos) << what;
    EXPECT_NE(what.find((dir_ / "data/nowhere/none.txt").lexically_normal().string()), std::string::npos) << what;
    EXPECT_NE(what.find((kSource / "data/nowhere/none.txt").lexically_normal().string()), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace marsim
