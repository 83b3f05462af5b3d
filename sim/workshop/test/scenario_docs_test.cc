// docs/scenarios.md against the readers' own key tables, both ways: every
// key parse_scenario and parse_workshop accept is documented in its
// section's table, and every documented key is accepted. A section's keys
// are the first cell of the rows of the table under its "## `[section]`"
// heading (a flight) or "### `[section]`" heading under "## Workshop
// problems"; a cell may name several keys ("`eps_deg`, `psi_deg`").
// And the scenarios' comments cite documents the repository has.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "sim/scenario/scenario.h"
#include "sim/workshop/workshop.h"
#include "testing/text_files.h"

namespace marsim {
namespace {

// A file's lines without their '\n'.
std::vector<std::string> lines_in(const std::string& path) {
  std::vector<std::string> out = test::lines_of(test::read_text(path));
  for (auto& l : out)
    if (!l.empty() && l.back() == '\n') l.pop_back();
  return out;
}

struct DocKeys {
  KeyTable flight, workshop;
};

DocKeys documented_keys() {
  DocKeys d;
  const std::regex section_heading(R"(^(##|###) `\[([a-z_]+)\]`)"), key_cell("`([A-Za-z0-9_]+)`");
  KeyTable* part = &d.flight;
  std::string section;
  for (const std::string& line : lines_in(MARSIM_SOURCE_DIR "/docs/scenarios.md")) {
    std::smatch m;
    if (line.rfind("## Workshop problems", 0) == 0) {
      part = &d.workshop;
      section.clear();
    } else if (std::regex_search(line, m, section_heading)) {
      section = m[2];
      (*part)[section];
    } else if (line.rfind("#", 0) == 0) {
      section.clear();  // another heading: no key table
    } else if (!section.empty() && line.rfind("| `", 0) == 0) {
      const std::string cell = line.substr(1, line.find('|', 1) - 1);
      for (std::sregex_iterator it(cell.begin(), cell.end(), key_cell), end; it != end; ++it)
        (*part)[section].insert((*it)[1]);
    }
  }
  return d;
}

// Every key of `a` that `b` lacks, as "[section] key" lines.
std::string missing_from(const KeyTable& a, const KeyTable& b) {
  std::string out;
  for (const auto& [section, keys] : a)
    for (const auto& key : keys) {
      auto it = b.find(section);
      if (it == b.end() || !it->second.count(key)) out += "[" + section + "] " + key + "\n";
    }
  return out;
}

TEST(ScenarioKeysDoc, EveryFlightKeyTheParserAcceptsIsDocumented) {
  EXPECT_EQ(missing_from(flight_scenario_keys(), documented_keys().flight), "");
}

TEST(ScenarioKeysDoc, EveryDocumentedFlightKeyIsAccepted) {
  EXPECT_EQ(missing_from(documented_keys().flight, flight_scenario_keys()), "");
}

TEST(ScenarioKeysDoc, EveryWorkshopKeyTheParserAcceptsIsDocumented) {
  EXPECT_EQ(missing_from(workshop_scenario_keys(), documented_keys().workshop), "");
}

TEST(ScenarioKeysDoc, EveryDocumentedWorkshopKeyIsAccepted) {
  EXPECT_EQ(missing_from(documented_keys().workshop, workshop_scenario_keys()), "");
}

// The doc reader finds tables at all (a heading format change would
// otherwise make both directions vacuous for a section).
TEST(ScenarioKeysDoc, TheDocumentHasEverySectionsTable) {
  DocKeys d = documented_keys();
  for (const auto& [section, keys] : flight_scenario_keys()) EXPECT_FALSE(d.flight[section].empty()) << section;
  for (const auto& [section, keys] : workshop_scenario_keys()) EXPECT_FALSE(d.workshop[section].empty()) << section;
}

// A reader that asks for a key outside its table is stopped (the table is
// its whole vocabulary, so the document check above covers what it reads).
TEST(ScenarioKeysDoc, AskingOutsideTheTableIsAnInternalError) {
  Ini ini = Ini::parse_string("[planet]\nmu_m3_s2 = 1\n", "t.ini");
  ini.find("planet", "not_in_the_table");
  EXPECT_THROW(ini.check_asked_within(flight_scenario_keys()), std::logic_error);
  Ini fine = Ini::parse_string("[planet]\nmu_m3_s2 = 1\n", "t.ini");
  fine.find("planet", "mu_m3_s2");
  EXPECT_NO_THROW(fine.check_asked_within(flight_scenario_keys()));
}

// The shipped scenarios' comments cite what the repository has: every
// "docs/NAME.md, Section" names a file there with that heading, and no
// comment points outside the repository ("../").
TEST(ScenarioComments, CiteDocsThatExist) {
  const std::regex cite(R"(docs/([a-z_]+\.md)(, ([A-Z][a-z]+( [a-z]+)*))?)");
  int cited = 0;
  for (const auto& entry : std::filesystem::directory_iterator(MARSIM_SOURCE_DIR "/scenarios")) {
    if (entry.path().extension() != ".ini") continue;
    for (const std::string& line : lines_in(entry.path().string())) {
      if (line.rfind("#", 0) != 0) continue;
      EXPECT_EQ(line.find("../"), std::string::npos) << entry.path() << ": " << line;
      for (std::sregex_iterator it(line.begin(), line.end(), cite), end; it != end; ++it) {
        const std::string doc = MARSIM_SOURCE_DIR "/docs/" + (*it)[1].str();
        ASSERT_TRUE(std::filesystem::is_regular_file(doc)) << entry.path() << " cites " << (*it)[0];
        if ((*it)[3].matched) {
          const std::string heading = (*it)[3];
          bool found = false;
          for (const std::string& l : lines_in(doc))
            found = found || l == "## " + heading || l == "### " + heading;
          EXPECT_TRUE(found) << entry.path() << " cites " << (*it)[0] << ": no such heading";
        }
        ++cited;
      }
    }
  }
  EXPECT_GT(cited, 5);  // the flight scenarios cite docs/model.md and docs/guidance.md
}

}  // namespace
}  // namespace marsim
