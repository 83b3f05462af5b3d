#include "study/inputs.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "atmosphere/table.h"
#include "sim/isa/isa.h"
#include "sim/scenario/scenario.h"
#include "sim/text/number_text.h"

#ifndef MARSIM_SWEEP_TSI_ISA
#define MARSIM_SWEEP_TSI_ISA ""
#endif
#ifndef MARSIM_SWEEP_TSI_EXACT
#define MARSIM_SWEEP_TSI_EXACT 0
#endif

namespace marsim::study {
namespace {

const char kTitle[] =
    "# marsim-sweep result file. Its inputs, files by FNV-1a 64 of their bytes (--resume refuses a change; "
    "docs/sweeps.md):";
const char kInputPrefix[] = "# input ";

std::string file_hash(const std::string& path, const std::string& role) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  if (in) bytes << in.rdbuf();
  if (!in || in.bad()) throw ConfigError(path + ": cannot read the " + role + " to record it: " + std::strerror(errno));
  return hex64(fnv1a64(bytes.str()));
}

// A path as one line shows it: control bytes (a newline) as '?'.
std::string printable(std::string s) {
  for (char& ch : s)
    if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f) ch = '?';
  return s;
}

// The tables the cases read: the scenario's with [set], and those of an
// axis of atmosphere.table.
std::vector<std::string> atmosphere_tables(const SweepSpec& sp) {
  std::vector<std::string> tables = sp.scenario.load(sp.sets).atmosphere.tables;
  for (const Axis& a : sp.axes) {
    if (a.key != "atmosphere.table") continue;
    for (const std::string& v : a.values) {
      auto sets = sp.sets;
      sets.push_back(a.key + "=" + v);
      for (const std::string& t : sp.scenario.load(sets).atmosphere.tables)
        if (std::find(tables.begin(), tables.end(), t) == tables.end()) tables.push_back(t);
    }
  }
  return tables;
}

Input parse_input_line(const std::string& line) {
  Input in;
  std::istringstream ss(line.substr(sizeof kInputPrefix - 1));
  ss >> in.role >> in.value;
  std::getline(ss >> std::ws, in.path);
  return in;
}

std::string shown(const Input& in) { return in.role + (in.path.empty() ? "" : " " + in.path); }

}  // namespace

std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char b : bytes) {
    h ^= b;
    h *= 0x100000001b3ull;
  }
  return h;
}

std::string hex64(std::uint64_t h) {
  char b[20];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
  return b;
}

std::string build_isa(const SweepSpec& sp) {
#if defined(__x86_64__)
  std::string isa = "x86_64";
#elif defined(__aarch64__)
  std::string isa = "aarch64";
#else
  std::string isa = "other";
#endif
  isa += ",isa=" + sweep_isa(sp);
  return isa + (MARSIM_SWEEP_TSI_EXACT ? ",tsi_exact" : "");
}

std::string sweep_isa(const SweepSpec& sp) {
  // The cases' [integrator] isa as [set] and --isa leave it, resolved
  // (check_sweep checked it, and refuses an axis over it).
  const ScenarioText text = sp.scenario.with(sp.sets);
  const IniValue* v = text.value("integrator", "isa");
  return isa::name(isa::resolve(v ? v->text : "auto"));
}

std::vector<Input> record_inputs(const SweepSpec& sp, const std::string& marsim_version) {
  const std::string options =
      "thin=" + std::to_string(sp.thinned_to) + ",case_wall_limit_s=" + significant_text(sp.case_wall_limit_s, 17);
  std::vector<Input> inputs{{"marsim", marsim_version, ""}, {"isa", build_isa(sp), ""}, {"options", options, ""}};
  inputs.push_back({"sweep", hex64(sp.text_fnv1a), printable(sp.path)});
  // The bytes the sweep read its scenario from (once), not the file read again.
  inputs.push_back({"scenario", hex64(fnv1a64(sp.scenario.bytes())), printable(sp.scenario_path)});
  std::vector<std::string> namelists;
  for (const std::string& t : atmosphere_tables(sp)) {
    inputs.push_back({"atmosphere_table", file_hash(t, "atmosphere table"), printable(t)});
    for (const std::string& n : atmosphere::namelists_beside(t))
      if (std::find(namelists.begin(), namelists.end(), n) == namelists.end()) namelists.push_back(n);
  }
  for (const std::string& n : namelists)
    inputs.push_back({"atmosphere_namelist", file_hash(n, "atmosphere namelist"), printable(n)});
  return inputs;
}

std::vector<std::string> input_lines(const std::vector<Input>& inputs) {
  std::vector<std::string> lines{kTitle};
  for (const Input& in : inputs) lines.push_back(kInputPrefix + in.role + " " + in.value + (in.path.empty() ? "" : " " + in.path));
  return lines;
}

std::string changed_input(const std::vector<std::string>& file_lines, const std::vector<Input>& now) {
  std::vector<Input> was;
  for (const std::string& l : file_lines)
    if (l.rfind(kInputPrefix, 0) == 0) was.push_back(parse_input_line(l));
  if (was.empty())
    return "the file records no inputs (written before marsim-sweep recorded them, or not by it): its rows "
           "cannot be told to be this sweep's";
  for (std::size_t k = 0; k < now.size(); ++k) {
    if (k >= was.size() || was[k].role != now[k].role)
      return "the inputs differ: the file has " + (k < was.size() ? shown(was[k]) : std::string("no more")) +
             " where this sweep has " + shown(now[k]);
    if (was[k].value != now[k].value)
      return "the " + shown(now[k]) + " is not the one the rows were flown with (" + was[k].value + " then, " +
             now[k].value + " now)";
  }
  if (was.size() > now.size()) return "the inputs differ: the file also has " + shown(was[now.size()]);
  return "";
}

}  // namespace marsim::study
