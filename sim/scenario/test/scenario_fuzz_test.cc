// Fuzzing the scenario reader through marsim-solo (issue 8, section 2): a
// bounded, seeded corpus made here from every shipped scenario: byte flips,
// files cut anywhere and at line boundaries, duplicated, deleted and swapped
// lines, swapped sections, hostile numbers (huge, tiny, non-finite,
// malformed), unknown keys and sections, a 2 MB line.
//
// The rule for every case, run as `marsim-solo FILE --check` under an
// external timeout: exit code 2 with a short message naming the file and
// the line (the scenario's or its table's), or exit 0; never a signal, never
// a hang, never another code, and never 0 on a case that is nonsense by
// construction (a control byte, a repeated key, an unknown key, a number
// that is not finite or far beyond any range). A case that only reorders
// the sections must be accepted. A bounded subset of the accepted cases is
// also flown: exit 0 with a finite summary, or 3 (the flight ended
// otherwise than planned); sections swapped fly to the same summary.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <random>
#include <regex>

#include "testing/text_files.h"

namespace {

using marsim::test::join;
using marsim::test::lines_of;
using marsim::test::read_text;

const std::string kSource = MARSIM_SOURCE_DIR;
const std::string kScenarios[] = {"mars_woolley.ini", "mars_benito.ini", "mars_guided.ini",
                                  "lunar_ascent.ini", "staging_one.ini", "staging_two.ini",
                                  "coast_only.ini", "decay.ini", "shm.ini"};
constexpr int kCasesPerScenario = 110;

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n"), e = s.find_last_not_of(" \t\r\n");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

// A line without its comment, trimmed.
std::string content(const std::string& line) { return trim(line.substr(0, line.find_first_of("#;"))); }
bool is_key_line(const std::string& line) {
  const std::string c = content(line);
  return !c.empty() && c[0] != '[' && c.find('=') != std::string::npos;
}
bool is_decimal(const std::string& s) {
  static const std::regex re(R"([+-]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][+-]?[0-9]+)?)");
  return std::regex_match(s, re);
}

// ---- Running marsim-solo under timeout(1).

struct Outcome {
  int code = -1;    // exit code, or -1 when killed by a signal
  int signal = 0;
  std::string err;  // stderr
};

Outcome run_solo(const std::vector<std::string>& args, int timeout_s, const std::string& err_path) {
  std::vector<std::string> argv = {"timeout", "-s", "KILL", std::to_string(timeout_s), MARSIM_SOLO};
  argv.insert(argv.end(), args.begin(), args.end());
  std::fflush(stdout);  // else the child's freopen writes the parent's buffer again
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid == 0) {
    std::FILE* e = std::freopen(err_path.c_str(), "w", stderr);
    std::FILE* o = std::freopen("/dev/null", "w", stdout);
    (void)e, (void)o;
    std::vector<char*> cargv;
    for (auto& a : argv) cargv.push_back(a.data());
    cargv.push_back(nullptr);
    execvp("timeout", cargv.data());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  Outcome o;
  if (WIFEXITED(status)) o.code = WEXITSTATUS(status);  // timeout -s KILL: 137 on a hang
  if (WIFSIGNALED(status)) o.signal = WTERMSIG(status);
  o.err = read_text(err_path);
  return o;
}

// ---- The cases.

enum class Kind { kFlip, kCutAnywhere, kCutAtLine, kDupLine, kDelLine, kSwapLines, kSwapSections, kHostile,
                  kUnknownKey, kHugeLine };
const char* name(Kind k) {
  switch (k) {
    case Kind::kFlip: return "byte flip";
    case Kind::kCutAnywhere: return "cut anywhere";
    case Kind::kCutAtLine: return "cut at a line boundary";
    case Kind::kDupLine: return "duplicated line";
    case Kind::kDelLine: return "deleted line";
    case Kind::kSwapLines: return "swapped lines";
    case Kind::kSwapSections: return "swapped sections";
    case Kind::kHostile: return "hostile number";
    case Kind::kUnknownKey: return "unknown key";
    case Kind::kHugeLine: return "2 MB line";
  }
  return "?";
}

struct Case {
  Kind kind;
  std::string text, what;
  bool nonsense = false;     // must be refused
  bool must_accept = false;  // the same scenario in another order
};

struct Rng {
  std::mt19937_64 g;
  explicit Rng(std::uint64_t seed) : g(seed) {}
  size_t below(size_t n) { return n == 0 ? 0 : static_cast<size_t>(g() % n); }
};

// The sections of `lines`: [begin, end) line ranges, each from its header.
std::vector<std::pair<size_t, size_t>> sections_of(const std::vector<std::string>& lines) {
  std::vector<std::pair<size_t, size_t>> out;
  for (size_t i = 0; i < lines.size(); ++i)
    if (content(lines[i]).rfind('[', 0) == 0) {
      if (!out.empty()) out.back().second = i;
      out.push_back({i, lines.size()});
    }
  return out;
}

// What the cases are made of: a shipped scenario's text, its lines, and the
// lines of its keys whose value is a decimal number.
struct Source {
  std::string base;
  std::vector<std::string> lines;
  std::vector<size_t> numeric_lines;
};

Source source_of(const std::string& base) {
  Source src{base, lines_of(base), {}};
  for (size_t i = 0; i < src.lines.size(); ++i) {
    if (!is_key_line(src.lines[i])) continue;
    const std::string c = content(src.lines[i]);
    if (is_decimal(trim(c.substr(c.find('=') + 1)))) src.numeric_lines.push_back(i);
  }
  return src;
}

// Byte-level mutations of k.text (the base): a flip (nonsense when it
// makes a control byte), a cut anywhere.
void mutate_bytes(const Source& src, Rng& rng, Case& k) {
  const std::string& base = src.base;
  static const std::string pool = std::string("0123456789.-+eE =[]#;\n\t,xZ") + '\0' + '\r' + '\x7f';
  if (k.kind == Kind::kFlip) {
    const size_t at = rng.below(base.size());
    const unsigned char to = rng.below(3) == 0 ? static_cast<unsigned char>(rng.below(256))
                                               : static_cast<unsigned char>(pool[rng.below(pool.size())]);
    k.what = "byte " + std::to_string(at) + " -> " + std::to_string(to);
    k.text[at] = static_cast<char>(to);
    // A control byte, or a byte >= 0x80 alone in ASCII text (never UTF-8).
    const bool final_cr = to == '\r' && at + 1 < base.size() && base[at + 1] == '\n';
    k.nonsense = (to < 0x20 && to != '\t' && to != '\n' && !final_cr) || to >= 0x7f;
  } else {
    const size_t at = rng.below(base.size());
    k.what = "cut at byte " + std::to_string(at);
    k.text.resize(at);
  }
}

// Line-level mutations: the file cut at a line, a line repeated (nonsense
// for a key), deleted, two lines swapped.
void mutate_lines(const Source& src, Rng& rng, Case& k) {
  const auto& lines = src.lines;
  const size_t n = lines.size();
  auto l = lines;
  switch (k.kind) {
    case Kind::kCutAtLine: {
      const size_t keep = rng.below(n);
      k.what = "kept " + std::to_string(keep) + " lines";
      l.resize(keep);
      break;
    }
    case Kind::kDupLine: {
      const size_t row = rng.below(n);
      l.insert(l.begin() + row, lines[row]);
      k.what = "line " + std::to_string(row + 1) + " twice";
      k.nonsense = is_key_line(lines[row]);  // a duplicate key
      break;
    }
    case Kind::kDelLine: {
      const size_t row = rng.below(n);
      l.erase(l.begin() + row);
      k.what = "line " + std::to_string(row + 1) + " deleted";
      break;
    }
    case Kind::kSwapLines: {
      const size_t a = rng.below(n), b = rng.below(n);
      std::swap(l[a], l[b]);
      k.what = "lines " + std::to_string(a + 1) + " and " + std::to_string(b + 1) + " swapped";
      break;
    }
    default: return;
  }
  k.text = join(l);
}

// Two sections swapped: the same scenario, which must be accepted; false
// when there are not two.
bool swap_sections(const Source& src, Rng& rng, Case& k) {
  const auto& lines = src.lines;
  const auto secs = sections_of(lines);
  if (secs.size() < 2) return false;
  const size_t a = rng.below(secs.size()), b = (a + 1 + rng.below(secs.size() - 1)) % secs.size();
  std::vector<std::vector<std::string>> blocks;
  std::vector<std::string> head(lines.begin(), lines.begin() + secs.front().first);
  for (const auto& s : secs) blocks.emplace_back(lines.begin() + s.first, lines.begin() + s.second);
  for (auto& bl : blocks)  // each block ends with a newline, so that any order joins well
    if (!bl.empty() && bl.back().back() != '\n') bl.back() += '\n';
  std::swap(blocks[a], blocks[b]);
  k.text = join(head);
  for (const auto& bl : blocks) k.text += join(bl);
  k.what = "sections " + std::to_string(a + 1) + " and " + std::to_string(b + 1) + " swapped";
  k.must_accept = true;
  return true;
}

// A hostile value for a numeric key; false when the scenario has none.
bool put_hostile_number(const Source& src, Rng& rng, Case& k) {
  static const char* const hostile[] = {"inf", "-inf", "nan", "NaN", "1e400", "-1e400", "1e300", "-1e300",
                                        "1e308", "99999999999999999999999", "1e-300", "1e-320", "0", "-0",
                                        "0x1p3", "1e", "--1", "1.2.3", "", "1e5junk", "+", ".", "1,5"};
  // Far beyond any key's range: every flight key refuses it.
  auto beyond_range = [](const std::string& v) {
    return v == "1e300" || v == "-1e300" || v == "1e308" || v == "99999999999999999999999";
  };
  const auto& lines = src.lines;
  if (src.numeric_lines.empty()) return false;
  auto l = lines;
  const size_t row = src.numeric_lines[rng.below(src.numeric_lines.size())];
  const std::string v = hostile[rng.below(sizeof hostile / sizeof hostile[0])];
  const std::string c = content(lines[row]);
  const std::string key = trim(c.substr(0, c.find('=')));
  l[row] = key + " = " + v + "\n";
  k.what = "line " + std::to_string(row + 1) + " " + key + " = " + v;
  k.text = join(l);
  // [reported] figures are any finite numbers.
  bool reported = false;
  for (const auto& s : sections_of(lines))
    if (row > s.first && row < s.second) reported = content(lines[s.first]) == "[reported]";
  const bool finite_decimal = is_decimal(v) && v != "1e400" && v != "-1e400" && v != "1e-320";
  k.nonsense = !finite_decimal || (beyond_range(v) && !reported);
  return true;
}

// An unknown key (or section) at the top of a section; false when the
// scenario has no section.
bool add_unknown_key(const Source& src, Rng& rng, Case& k) {
  const auto& lines = src.lines;
  const auto secs = sections_of(lines);
  if (secs.empty()) return false;
  auto l = lines;
  const auto& s = secs[rng.below(secs.size())];
  static const char* const extra[] = {"colour = red", "thrust_n = 3560", "mass = 1", "[vehical]\nx = 1",
                                      "until_km = 5", "tolerance_s = 1"};
  const std::string e = extra[rng.below(sizeof extra / sizeof extra[0])];
  l.insert(l.begin() + s.first + 1, e + "\n");
  k.what = "'" + e + "' in " + content(lines[s.first]);
  k.text = join(l);
  k.nonsense = true;
  return true;
}

// A number of 2 MB digits (a name or a source may be long).
void put_huge_line(const Source& src, Rng& rng, Case& k) {
  auto l = src.lines;
  const size_t row = src.numeric_lines[rng.below(src.numeric_lines.size())];
  const std::string c = content(src.lines[row]);
  l[row] = trim(c.substr(0, c.find('='))) + " = " + std::string(2 << 20, '7') + "\n";
  k.what = "line " + std::to_string(row + 1) + " of 2 MB";
  k.text = join(l);
  k.nonsense = true;
}

// `count` cases from the base, the first a 2 MB line, the others of kinds
// drawn at random.
std::vector<Case> make_cases(const std::string& base, Rng& rng, int count) {
  const Source src = source_of(base);
  const Kind kinds[] = {Kind::kFlip, Kind::kFlip, Kind::kFlip, Kind::kCutAnywhere, Kind::kCutAtLine,
                        Kind::kDupLine, Kind::kDelLine, Kind::kDelLine, Kind::kSwapLines, Kind::kSwapSections,
                        Kind::kHostile, Kind::kHostile, Kind::kHostile, Kind::kUnknownKey};
  std::vector<Case> out;
  for (int c = 0; c < count; ++c) {
    Case k;
    k.kind = c == 0 ? Kind::kHugeLine : kinds[rng.below(sizeof kinds / sizeof kinds[0])];
    k.text = base;
    bool made = true;
    switch (k.kind) {
      case Kind::kFlip:
      case Kind::kCutAnywhere: mutate_bytes(src, rng, k); break;
      case Kind::kCutAtLine:
      case Kind::kDupLine:
      case Kind::kDelLine:
      case Kind::kSwapLines: mutate_lines(src, rng, k); break;
      case Kind::kSwapSections: made = swap_sections(src, rng, k); break;
      case Kind::kHostile: made = put_hostile_number(src, rng, k); break;
      case Kind::kUnknownKey: made = add_unknown_key(src, rng, k); break;
      case Kind::kHugeLine: put_huge_line(src, rng, k); break;
    }
    if (made) out.push_back(k);
  }
  return out;
}

// "marsim-solo: FILE:LINE: ..." for the scenario or the table, short and
// printable; or, with no line to name, a missing section (or a key of one).
bool names_file_and_line(const std::string& err, const std::string& path, const std::string& table) {
  if (err.size() > 600) return false;
  for (unsigned char c : err)
    if ((c < 0x20 && c != '\n') || c == 0x7f) return false;
  static const std::regex line_re(R"(^:[0-9]+: [^\n]+\n$)");
  for (const std::string& prefix : {"marsim-solo: " + path, "marsim-solo: atmosphere table: " + table}) {
    if (err.rfind(prefix, 0) != 0) continue;
    const std::string rest = err.substr(prefix.size());
    if (std::regex_match(rest, line_re)) return true;
    if (rest.rfind(": missing required section [", 0) == 0) return true;
    // A key of a section the file does not have.
    static const std::regex absent_re(R"(^: \[[a-z]+\] [A-Za-z0-9_]+: missing required key[^\n]*\n$)");
    if (std::regex_match(rest, absent_re)) return true;
  }
  return false;
}

std::string tmp_dir() {
  const std::string d = ::testing::TempDir() + "marsim_scenario_fuzz_" + std::to_string(::getpid());
  std::system(("mkdir -p " + d).c_str());
  return d;
}

// The shipped scenario with its table path absolute (the cases live elsewhere).
std::string base_text(const std::string& scenario) {
  std::string t = read_text(kSource + "/scenarios/" + scenario);
  for (size_t at; (at = t.find("../data/")) != std::string::npos;) t.replace(at, 8, kSource + "/data/");
  return t;
}

struct Accepted {
  std::string path, scenario, label;
  bool reordered;
};

class ScenarioFuzz : public ::testing::TestWithParam<std::string> {};

// A finite summary: JSON numbers or null, no nan or inf written out.
bool finite_summary(const std::string& j) {
  static const std::regex bad(R"((^|[^a-z_])(nan|inf|-nan|-inf)([^a-z_]|$))", std::regex::icase);
  return j.size() > 20 && j.front() == '{' && j.find("\"schema\"") != std::string::npos && !std::regex_search(j, bad);
}

// Flies `path` under timeout(1): exit 0 with a finite summary, or 3 (the
// flight ended otherwise than planned, docs/exit-codes.md). The summary's
// text, or "" for a 3.
std::string fly(const std::string& path, const std::string& label) {
  const std::string json = path + ".json";
  const Outcome o = run_solo({path, "--no-wall-time", "--summary-json", json}, 20, path + ".err");
  const std::string summary = read_text(json);
  std::remove(json.c_str());
  std::remove((path + ".err").c_str());
  EXPECT_EQ(o.signal, 0) << label << ": the flight was killed by signal " << o.signal;
  EXPECT_NE(o.code, 137) << label << ": the flight did not end in 20 s";
  EXPECT_TRUE(o.code == 0 || o.code == 3) << label << ": the flight exited " << o.code << ": " << o.err.substr(0, 300);
  if (o.code == 0) {
    EXPECT_TRUE(finite_summary(summary)) << label << ": " << summary.substr(0, 300);
  }
  return o.code == 0 ? summary : "";
}

// The --check corpus of one scenario; the accepted cases it keeps for
// flying go to *accepted.
void check_corpus(const std::string& scenario, int seed, std::vector<Accepted>* accepted, int* n_rejected) {
  const std::string dir = tmp_dir();
  const std::string table = kSource + "/data/mars-gram/MarsGRAMNominal.txt";
  Rng rng(0x5ce0 + seed);
  const auto cases = make_cases(base_text(scenario), rng, kCasesPerScenario);
  std::map<std::string, std::pair<int, int>> by_kind;  // rejected, accepted
  for (size_t i = 0; i < cases.size(); ++i) {
    const Case& c = cases[i];
    const std::string path = dir + "/" + scenario.substr(0, scenario.size() - 4) + "_" + std::to_string(i) + ".ini";
    std::ofstream(path, std::ios::binary) << c.text;
    const std::string label = scenario + " case " + std::to_string(i) + ", " + name(c.kind) + " (" + c.what + ")";
    const Outcome o = run_solo({path, "--check"}, 20, path + ".err");
    EXPECT_EQ(o.signal, 0) << label << ": killed by signal " << o.signal;
    EXPECT_NE(o.code, 137) << label << ": --check did not end in 20 s";
    if (o.code == 2) {
      ++by_kind[name(c.kind)].first;
      ++*n_rejected;
      EXPECT_TRUE(names_file_and_line(o.err, path, table)) << label << ": the message names no file and line: "
                                                           << o.err.substr(0, 300);
      EXPECT_FALSE(c.must_accept) << label << ": refused the scenario in another order: " << o.err;
    } else {
      ++by_kind[name(c.kind)].second;
      EXPECT_EQ(o.code, 0) << label << ": exit code " << o.code << ": " << o.err.substr(0, 300);
      EXPECT_FALSE(c.nonsense) << label << ": accepted a scenario that is nonsense by construction";
      if (o.code == 0) accepted->push_back({path, scenario, label, c.must_accept});
    }
    if (o.code != 0) std::remove(path.c_str());  // the accepted ones are flown, then removed
    std::remove((path + ".err").c_str());
  }
  for (const auto& [k, ra] : by_kind)
    std::printf("%s: %-24s rejected %3d accepted %3d\n", scenario.c_str(), k.c_str(), ra.first, ra.second);
}

TEST_P(ScenarioFuzz, CheckRefusesWithFileAndLineOrAccepts) {
  std::vector<Accepted> accepted;
  int rejected = 0;
  const std::string& scenario = GetParam();
  int seed = 0;
  for (size_t i = 0; i < sizeof kScenarios / sizeof kScenarios[0]; ++i)
    if (kScenarios[i] == scenario) seed = static_cast<int>(i);
  check_corpus(scenario, seed, &accepted, &rejected);
  std::printf("%s: %d cases, %d rejected, %zu accepted\n", scenario.c_str(), rejected + static_cast<int>(accepted.size()),
              rejected, accepted.size());
  // Fly the first kFlown accepted cases, and each reordered one up to
  // kFlown more: those to the summary of the scenario as shipped.
  constexpr int kFlown = 4;
  const std::string dir = tmp_dir(), base = dir + "/base_" + scenario;
  std::ofstream(base, std::ios::binary) << base_text(scenario);
  const std::string want = fly(base, scenario + " as shipped");
  int flown = 0, reordered = 0;
  for (const auto& a : accepted) {
    if (a.reordered && reordered < kFlown) {
      ++reordered;
      EXPECT_EQ(fly(a.path, a.label), want) << a.label << ": flew otherwise than the scenario as shipped";
    } else if (!a.reordered && flown < kFlown) {
      ++flown;
      fly(a.path, a.label);
    }
  }
  std::remove(base.c_str());
  for (const auto& a : accepted) std::remove(a.path.c_str());
  ::rmdir(dir.c_str());  // empty now: each case's files are removed
  std::printf("%s: flew %d accepted cases and %d reordered ones\n", scenario.c_str(), flown, reordered);
}

INSTANTIATE_TEST_SUITE_P(Shipped, ScenarioFuzz, ::testing::ValuesIn(kScenarios),
                         [](const ::testing::TestParamInfo<std::string>& i) {
                           return i.param.substr(0, i.param.size() - 4);
                         });

}  // namespace
