// Fuzzing the table reader and the fit (issue 8, section 2) with a bounded,
// seeded corpus made here from the shipped Mars-GRAM table: byte flips, files
// cut anywhere and at line boundaries, duplicated, deleted and swapped lines,
// hostile numbers (huge, tiny, non-finite, hexadecimal, malformed), NUL
// bytes, outliers, a 2 MB line, random bytes appended.
//
// The rule for every case: a TableError whose message names the file and the
// line (or the file and the column), or a result that is right: the rows a
// strict reading written here (independently of the library) finds in the
// text, and a fit that meets its criteria at every one of them. Never another
// exception, never a crash or a hang (ctest's timeout), and never success on
// a case that is nonsense by construction (a cut or repeated row beside the
// namelist that wrote the table, an impossible number, an outlier).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <random>
#include <regex>

#include "atmosphere/grid.h"
#include "atmosphere/table.h"
#include "testing/text_files.h"

namespace marsim::atmosphere {
namespace {

using marsim::test::join;
using marsim::test::lines_of;
using marsim::test::read_text;
using marsim::test::write_text;

const std::string kSource = MARSIM_SOURCE_DIR;
const std::string kTable = kSource + "/data/mars-gram/MarsGRAMNominal.txt";

// ---- The independent strict reading: what a correct reader must find.

struct Row {
  double h, lat, lon, rho, t;
};

// Whitespace as the Mars-GRAM format has it (the bytes isspace knows in the
// C locale), or commas for a CSV.
std::vector<std::string> fields_of(const std::string& line, bool csv) {
  std::vector<std::string> out;
  if (csv) {
    std::string f;
    for (char c : line + ",") {
      if (c == ',') {
        const auto b = f.find_first_not_of(" \t\r"), e = f.find_last_not_of(" \t\r");
        out.push_back(b == std::string::npos ? "" : f.substr(b, e - b + 1));
        f.clear();
      } else if (c != '\n') {
        f += c;
      }
    }
    return out;
  }
  std::string f;
  for (char c : line + " ") {
    if (c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r') {
      if (!f.empty()) out.push_back(f);
      f.clear();
    } else {
      f += c;
    }
  }
  return out;
}

// Rows of a well-formed table, or false: a header with the five columns,
// then rows of the header's field count whose five fields are decimal
// numbers. Plausibility (ranges, increasing heights) is checked apart.
bool strict_rows(const std::string& text, bool csv, std::vector<Row>& rows) {
  static const std::regex decimal(R"([+-]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][+-]?[0-9]+)?)");
  const auto lines = lines_of(text);
  auto blank = [](const std::string& l) { return l.find_first_not_of(" \t\r\n") == std::string::npos; };
  size_t i = 0;
  while (i < lines.size() && blank(lines[i])) ++i;
  if (i == lines.size()) return false;
  const auto names = fields_of(lines[i], csv);
  const char* const gram[] = {"HgtMOLA", "LatPC", "LonE", "Denkgm3", "Temp"};
  const char* const plain[] = {"height_km", "lat_deg", "lon_deg", "density_kg_m3", "temperature_K"};
  int idx[5];
  for (int k = 0; k < 5; ++k) {
    idx[k] = -1;
    for (size_t j = 0; j < names.size(); ++j)
      if (names[j] == (csv ? plain : gram)[k]) {
        if (idx[k] >= 0) return false;
        idx[k] = static_cast<int>(j);
      }
    if (idx[k] < 0) return false;
  }
  for (++i; i < lines.size(); ++i) {
    if (blank(lines[i])) continue;
    const auto f = fields_of(lines[i], csv);
    if (f.size() != names.size()) return false;
    double v[5];
    for (int k = 0; k < 5; ++k) {
      if (!std::regex_match(f[idx[k]], decimal)) return false;
      v[k] = std::strtod(f[idx[k]].c_str(), nullptr);
      if (!std::isfinite(v[k])) return false;
    }
    rows.push_back(Row{v[0], v[1], v[2], v[3], v[4]});
  }
  return !rows.empty();
}

// ---- The cases.

enum class Kind { kFlip, kCutAnywhere, kCutAtLine, kDupLine, kDelLine, kSwapLines, kHostile, kNul, kOutlier, kHugeLine, kAppendBytes };
const char* name(Kind k) {
  switch (k) {
    case Kind::kFlip: return "byte flip";
    case Kind::kCutAnywhere: return "cut anywhere";
    case Kind::kCutAtLine: return "cut at a line boundary";
    case Kind::kDupLine: return "duplicated line";
    case Kind::kDelLine: return "deleted line";
    case Kind::kSwapLines: return "swapped lines";
    case Kind::kHostile: return "hostile number";
    case Kind::kNul: return "NUL byte";
    case Kind::kOutlier: return "outlier";
    case Kind::kHugeLine: return "2 MB line";
    case Kind::kAppendBytes: return "random bytes appended";
  }
  return "?";
}

struct Base {
  std::string label;
  std::string dir, path;  // where each case's table is written
  std::string text;
  bool csv = false;
  // A namelist beside the table: rows fhgt + i delhgt, i < npos.
  bool namelist = false;
  int npos = 0;
  double fhgt_km = 0, delhgt_km = 0;
};

struct Case {
  Kind kind;
  std::string text;
  bool nonsense;  // must be rejected
  std::string what;
};

struct Rng {
  std::mt19937_64 g;
  explicit Rng(std::uint64_t seed) : g(seed) {}
  size_t below(size_t n) { return n == 0 ? 0 : static_cast<size_t>(g() % n); }
};

// The field [begin, end) of a used column in data line `li` of `lines`.
bool field_span(const std::vector<std::string>& lines, size_t li, bool csv, int field, size_t& begin, size_t& end) {
  const std::string& l = lines[li];
  int k = -1;
  size_t i = 0;
  while (i < l.size()) {
    if (csv) {
      const size_t comma = l.find(',', i);
      const size_t e = comma == std::string::npos ? l.find_last_not_of("\r\n") + 1 : comma;
      if (++k == field) { begin = i; end = e; return true; }
      if (comma == std::string::npos) return false;
      i = comma + 1;
    } else {
      while (i < l.size() && std::isspace(static_cast<unsigned char>(l[i]))) ++i;
      if (i >= l.size()) return false;
      size_t e = i;
      while (e < l.size() && !std::isspace(static_cast<unsigned char>(l[e]))) ++e;
      if (++k == field) { begin = i; end = e; return true; }
      i = e;
    }
  }
  return false;
}

// The field number (from 0) of used column k (height, latitude, longitude,
// density, temperature): Mars-GRAM HgtMOLA 1, LatPC 2, LonE 3, Denkgm3 4,
// Temp 5; CSV 0..4.
int used_field(const Base& b, int k) { return b.csv ? k : k + 1; }

// Byte-level mutations of c.text (the base's text): a flip, a cut, a NUL,
// random bytes appended.
void mutate_bytes(const Base& b, const std::vector<std::string>& lines, Rng& rng, Case& c) {
  std::string& t = c.text;
  static const std::string pool = std::string("0123456789.-+eE \t\n,xZ") + '\0';
  switch (c.kind) {
    case Kind::kFlip: {
      const size_t at = rng.below(t.size());
      const char to = rng.below(3) == 0 ? static_cast<char>(rng.below(256)) : pool[rng.below(pool.size())];
      c.what = "byte " + std::to_string(at) + " -> " + std::to_string(static_cast<unsigned char>(to));
      t[at] = to;
      break;
    }
    case Kind::kCutAnywhere: {
      const size_t at = rng.below(t.size());
      c.what = "cut at byte " + std::to_string(at);
      t.resize(at);
      // Beside its namelist, a table missing its last row (cut at or
      // before the start of the last line) is nonsense; a cut inside the
      // last line's ignored fields may leave every row whole.
      c.nonsense = b.namelist && at <= b.text.size() - lines.back().size();
      break;
    }
    case Kind::kNul: {
      const size_t at = rng.below(t.size());
      c.what = "NUL at byte " + std::to_string(at);
      t.insert(at, 1, '\0');
      break;
    }
    case Kind::kAppendBytes: {
      const size_t k = 1 + rng.below(64);
      for (size_t i = 0; i < k; ++i) t += static_cast<char>(rng.below(256));
      c.what = std::to_string(k) + " random bytes appended";
      break;
    }
    default: break;
  }
}

// Line-level mutations around data line `row`: the table cut at a line,
// a line repeated, deleted or swapped, a 2 MB line.
void mutate_lines(const Base& b, const std::vector<std::string>& lines, size_t row, Rng& rng, Case& c) {
  const size_t n = lines.size();  // header + rows
  auto l = lines;
  switch (c.kind) {
    case Kind::kCutAtLine: {
      const size_t keep = 1 + rng.below(n - 1);  // 1 .. n-1 lines kept
      c.what = "kept " + std::to_string(keep) + " lines";
      l.resize(keep);
      c.nonsense = b.namelist || keep < 13;  // fewer than 12 rows never fit
      break;
    }
    case Kind::kDupLine:
      l.insert(l.begin() + row, lines[row]);
      c.what = "line " + std::to_string(row + 1) + " twice";
      c.nonsense = true;  // a repeated height does not increase
      break;
    case Kind::kDelLine: {
      const size_t del = rng.below(n);  // the header too
      l.erase(l.begin() + del);
      c.what = "line " + std::to_string(del + 1) + " deleted";
      c.nonsense = b.namelist || del == 0;
      break;
    }
    case Kind::kSwapLines: {
      size_t other = 1 + rng.below(n - 1);
      if (other == row) other = row + 1 < n ? row + 1 : row - 1;
      std::swap(l[row], l[other]);
      c.what = "lines " + std::to_string(row + 1) + " and " + std::to_string(other + 1) + " swapped";
      c.nonsense = true;  // heights out of order
      break;
    }
    case Kind::kHugeLine:
      l[row] = std::string(2 << 20, '7') + "\n";
      c.what = "line " + std::to_string(row + 1) + " of 2 MB";
      c.nonsense = true;
      break;
    default: return;
  }
  c.text = join(l);
}

// A hostile number in a used field of data line `row`; false when the line
// has no such field.
bool put_hostile_number(const Base& b, const std::vector<std::string>& lines, size_t row, Rng& rng, Case& c) {
  static const char* const hostile[] = {"1e308", "-1e308", "1e-300", "1e-320", "inf", "-inf", "nan", "NaN", "1e400",
                                        "-1e400", "0", "-0", "0x1p3", "1.0e", "..", "+-1", "99999999999999999999999",
                                        "1,5", "abc", "1e-3junk", "-", "+", "e3", "1e+", "\x7f"};
  auto l = lines;
  const int field = used_field(b, static_cast<int>(rng.below(5)));
  const char* v = hostile[rng.below(sizeof hostile / sizeof hostile[0])];
  size_t fb, fe;
  if (!field_span(l, row, b.csv, field, fb, fe)) return false;
  c.what = "line " + std::to_string(row + 1) + " field " + std::to_string(field) + " = " + v;
  const double was = std::strtod(l[row].substr(fb, fe - fb).c_str(), nullptr);
  l[row].replace(fb, fe - fb, v);
  c.text = join(l);
  // Nonsense unless it is the same number ("0" for a height of 0.00).
  static const std::regex decimal(R"([+-]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][+-]?[0-9]+)?)");
  c.nonsense = !(std::regex_match(std::string(v), decimal) && std::strtod(v, nullptr) == was);
  return true;
}

// The density or temperature of data line `row` far off its neighbours;
// false when the line has no such field.
bool put_outlier(const Base& b, const std::vector<std::string>& lines, size_t row, Rng& rng, Case& c) {
  auto l = lines;
  const bool rho = rng.below(2) == 0;
  size_t fb, fe;
  if (!field_span(l, row, b.csv, used_field(b, rho ? 3 : 4), fb, fe)) return false;
  const double v = std::strtod(l[row].substr(fb, fe - fb).c_str(), nullptr);
  static const double factors[] = {1e-300, 1e-30, 1e-5, 1e3, 1e30};
  static const double kelvin[] = {-150, -60, 60, 200, 900};
  char s[64];
  const double nv = rho ? v * factors[rng.below(5)] : v + kelvin[rng.below(5)];
  std::snprintf(s, sizeof s, rho ? "%.3E" : "%.1f", nv);
  c.what = "line " + std::to_string(row + 1) + (rho ? " density " : " temperature ") + s;
  l[row].replace(fb, fe - fb, s);
  c.text = join(l);
  c.nonsense = true;  // one row far off its neighbours
  return true;
}

// `count` cases from the base, the first a 2 MB line, the others of kinds
// drawn at random (byte flips the likeliest).
std::vector<Case> make_cases(const Base& b, Rng& rng, int count) {
  const auto lines = lines_of(b.text);
  const Kind kinds[] = {Kind::kFlip, Kind::kFlip, Kind::kFlip, Kind::kFlip, Kind::kCutAnywhere, Kind::kCutAtLine,
                        Kind::kDupLine, Kind::kDelLine, Kind::kSwapLines, Kind::kHostile, Kind::kHostile,
                        Kind::kNul, Kind::kOutlier, Kind::kAppendBytes};
  std::vector<Case> out;
  for (int i = 0; i < count; ++i) {
    Case c{i == 0 ? Kind::kHugeLine : kinds[rng.below(sizeof kinds / sizeof kinds[0])], b.text, false, ""};
    const size_t row = 1 + rng.below(lines.size() - 1);  // a data line
    bool made = true;
    switch (c.kind) {
      case Kind::kFlip:
      case Kind::kCutAnywhere:
      case Kind::kNul:
      case Kind::kAppendBytes: mutate_bytes(b, lines, rng, c); break;
      case Kind::kHostile: made = put_hostile_number(b, lines, row, rng, c); break;
      case Kind::kOutlier: made = put_outlier(b, lines, row, rng, c); break;
      default: mutate_lines(b, lines, row, rng, c); break;
    }
    if (made) out.push_back(c);
  }
  return out;
}

// A message names the file and a line ("PATH:12: ...") or the file and a
// column ("PATH, column at lat ..."), and is short and printable.
bool names_file_and_place(const std::string& msg, const std::vector<std::string>& files) {
  if (msg.size() > 2000) return false;
  for (unsigned char c : msg)
    if (c < 0x20 || c >= 0x7f) return false;
  static const std::regex line_re(R"(^:[0-9]+: .+)");
  for (const auto& f : files) {
    if (msg.rfind(f, 0) != 0) continue;
    const std::string rest = msg.substr(f.size());
    if (std::regex_match(rest, line_re) || rest.rfind(", column at lat ", 0) == 0) return true;
    if (rest == ": empty file (no header line)") return true;  // no line to name
  }
  return false;
}

struct Tally {
  int cases = 0, rejected = 0, accepted = 0;
  std::map<std::string, int> by_kind;
};

void check_case(const Base& b, const Case& c, Tally& tally) {
  write_text(b.path, c.text);
  const std::string label = b.label + ", " + name(c.kind) + " (" + c.what + ")";
  ++tally.cases;
  ++tally.by_kind[name(c.kind)];
  std::vector<Column> cols;
  std::unique_ptr<Grid> grid;
  try {
    cols = read_table(b.path);
    grid = std::make_unique<Grid>(cols, GridOptions{}, b.path);
  } catch (const TableError& e) {
    ++tally.rejected;
    EXPECT_TRUE(names_file_and_place(e.what(), {b.path, b.dir + "/namelist.txt"}))
        << label << ": the message names no file and line: " << e.what();
    return;
  } catch (const std::exception& e) {
    ADD_FAILURE() << label << ": not a TableError: " << e.what();
    return;
  }
  ++tally.accepted;
  EXPECT_FALSE(c.nonsense) << label << ": accepted a table that is nonsense by construction";
  // The rows are those a strict reading finds.
  std::vector<Row> rows;
  ASSERT_TRUE(strict_rows(c.text, b.csv, rows)) << label << ": accepted, but the text is not a well-formed table";
  std::map<std::pair<double, double>, std::vector<Row>> by_site;
  std::vector<std::pair<double, double>> order;
  for (const Row& r : rows) {
    auto key = std::make_pair(r.lat, r.lon);
    if (!by_site.count(key)) order.push_back(key);
    by_site[key].push_back(r);
  }
  ASSERT_EQ(cols.size(), order.size()) << label;
  for (size_t i = 0; i < cols.size(); ++i) {
    const auto& want = by_site[order[i]];
    ASSERT_EQ(cols[i].lat_deg, order[i].first) << label;
    ASSERT_EQ(cols[i].lon_deg, order[i].second) << label;
    ASSERT_EQ(cols[i].height_km.size(), want.size()) << label;
    for (size_t k = 0; k < want.size(); ++k) {
      ASSERT_EQ(cols[i].height_km[k], want[k].h) << label << " row " << k;
      ASSERT_EQ(cols[i].density_kg_m3[k], want[k].rho) << label << " row " << k;
      ASSERT_EQ(cols[i].temperature_K[k], want[k].t) << label << " row " << k;
      // Plausible, as table.h promises.
      ASSERT_TRUE(want[k].rho > 0 && want[k].rho <= 100 && want[k].t > 0 && want[k].t <= 1e4) << label;
      ASSERT_TRUE(want[k].h >= -10 && want[k].h <= 1e4 && std::abs(want[k].lat) <= 90) << label;
      if (k > 0) {
        ASSERT_GT(want[k].h, want[k - 1].h) << label;
      }
      if (b.namelist) {
        ASSERT_NEAR(want[k].h, b.fhgt_km + k * b.delhgt_km, 0.005 + 1e-9) << label << ": not at the namelist's height";
      }
    }
    if (b.namelist) {
      ASSERT_EQ(static_cast<int>(want.size()), b.npos) << label << ": not the namelist's NPOS rows";
    }
  }
  // The fit meets its criteria (FitOptions defaults: 2 K, 0.02 in ln rho) at every row.
  const FitOptions opt;
  for (size_t i = 0; i < grid->latitudes().size(); ++i)
    for (size_t j = 0; j < grid->longitudes().size(); ++j) {
      const auto& want = by_site[{grid->latitudes()[i], grid->longitudes()[j]}];
      for (const Row& r : want) {
        double t, rho;
        grid->column(static_cast<int>(i), static_cast<int>(j)).eval(r.h * 1e3, t, rho);
        ASSERT_LE(std::abs(t - r.t), opt.temperature.max_deviation * (1 + 1e-9)) << label << " at " << r.h << " km";
        ASSERT_LE(std::abs(std::log(rho) - std::log(r.rho)), opt.ln_density.max_deviation * (1 + 1e-9))
            << label << " at " << r.h << " km";
      }
    }
}

class TableFuzz : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = ::testing::TempDir() + "marsim_fuzz_" + std::to_string(::getpid());
    std::filesystem::create_directories(root_);
  }
  void TearDown() override { std::filesystem::remove_all(root_); }

  // A folder with a table name and (optionally) the namelist that wrote it,
  // made from the shipped namelist with NPOS, DELHGT and OUTFL replaced.
  Base base(const std::string& label, const std::string& text, bool csv, bool namelist, int npos, double delhgt) {
    Base b;
    b.label = label;
    b.dir = root_ + "/" + label;
    std::filesystem::create_directories(b.dir);
    b.path = b.dir + (csv ? "/table.csv" : "/table.txt");
    b.text = text;
    b.csv = csv;
    b.namelist = namelist;
    b.npos = npos;
    b.delhgt_km = delhgt;
    if (namelist) {
      std::string nl = read_text(kSource + "/data/mars-gram/MarsGRAM_namelist.txt");
      auto set = [&](const std::string& key, const std::string& value) {
        const std::regex re("\n  " + key + " *=[^\n]*");
        ASSERT_TRUE(std::regex_search(nl, re)) << key;
        nl = std::regex_replace(nl, re, "\n  " + key + " = " + value, std::regex_constants::format_first_only);
      };
      set("OUTFL", "'table.txt'");
      set("NPOS", std::to_string(npos));
      char d[32];
      std::snprintf(d, sizeof d, "%g", delhgt);
      set("DELHGT", d);
      write_text(b.dir + "/namelist.txt", nl);
    }
    return b;
  }
  std::string root_;
};

TEST_F(TableFuzz, EveryCaseIsACleanErrorOrARightResult) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string shipped = read_text(kTable);
  const auto lines = lines_of(shipped);
  ASSERT_EQ(lines.size(), 402u);
  // The lowest 119 rows, 0 to 59 km (a fit of it is cheaper), written by a
  // namelist of NPOS = 119, and the same rows as a CSV (no namelist).
  const std::vector<std::string> low(lines.begin(), lines.begin() + 120);
  std::string csv = "height_km,lat_deg,lon_deg,density_kg_m3,temperature_K,sigD\n";
  for (size_t i = 1; i < low.size(); ++i) {
    const auto f = fields_of(low[i], false);
    csv += f[1] + "," + f[2] + "," + f[3] + "," + f[4] + "," + f[5] + "," + f[8] + "\n";
  }
  const std::vector<std::pair<Base, int>> bases{
      {base("shipped", shipped, false, true, 401, 0.5), 30},
      {base("low", join(low), false, true, 119, 0.5), 500},
      {base("low_csv", csv, true, false, 119, 0.5), 300},
  };
  // Fixed seed; MARSIM_FUZZ_SEED explores others (a failure prints its case).
  const char* seed_env = std::getenv("MARSIM_FUZZ_SEED");
  Rng rng(seed_env ? std::strtoull(seed_env, nullptr, 10) : 20261213);
  Tally tally;
  for (const auto& [b, count] : bases) {
    // The unmutated base is accepted (else the corpus would prove nothing).
    Tally t;
    check_case(b, Case{Kind::kFlip, b.text, false, "unchanged"}, t);
    ASSERT_EQ(t.accepted, 1) << b.label << " as shipped is rejected";
    for (const Case& c : make_cases(b, rng, count)) {
      check_case(b, c, tally);
      if (HasFatalFailure()) return;
    }
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("table fuzz: %d cases (%d rejected cleanly, %d accepted and checked) in %.2f s\n", tally.cases,
              tally.rejected, tally.accepted, s);
  for (const auto& [k, n] : tally.by_kind) std::printf("  %-24s %d\n", k.c_str(), n);
  EXPECT_GT(tally.rejected, tally.cases / 3);  // the corpus does reach the checks
  EXPECT_GT(tally.accepted, 10);               // and the right results
}

// marsim-atmosphere fit as a process: exit 2 with FILE:LINE on stderr, or
// exit 0; never a signal.
int run_fit(const std::string& table, const std::string& err_path) {
  const std::string cmd = std::string(MARSIM_ATMOSPHERE_TOOL) + " fit '" + table + "' > /dev/null 2> '" + err_path + "'";
  return std::system(cmd.c_str());
}

TEST_F(TableFuzz, TheFitToolExitsTwoNamingTheLineNeverASignal) {
  const std::string shipped = read_text(kTable);
  const auto lines = lines_of(shipped);
  Base b = base("tool", shipped, false, true, 401, 0.5);
  auto replace_field = [&](size_t li, int field, const std::string& v) {
    auto l = lines;
    size_t fb = 0, fe = 0;
    EXPECT_TRUE(field_span(l, li, false, field, fb, fe));
    l[li].replace(fb, fe - fb, v);
    return join(l);
  };
  struct ToolCase {
    std::string what, text;
    int line;  // the line the message must name; 0: exit 0
  };
  std::vector<ToolCase> cases{
      {"as shipped", shipped, 0},
      {"9 rows", join(std::vector<std::string>(lines.begin(), lines.begin() + 10)), 10},
      {"cut at line 300", join(std::vector<std::string>(lines.begin(), lines.begin() + 300)), 300},
      {"density 1e-300 at line 40", replace_field(39, 4, "1.000E-300"), 40},
      {"temperature nan at line 80", replace_field(79, 5, "nan"), 80},
      {"NUL in a height at line 7", replace_field(6, 1, std::string("3.0\0" "0", 5)), 7},
      {"line 120 repeated", [&] { auto l = lines; l.insert(l.begin() + 119, lines[119]); return join(l); }(), 121},
      {"cut mid-line 200", shipped.substr(0, shipped.find(lines[199]) + 40), 200},
  };
  for (const auto& c : cases) {
    write_text(b.path, c.text);
    const std::string err = b.dir + "/err.txt";
    const int st = run_fit(b.path, err);
    ASSERT_TRUE(WIFEXITED(st)) << c.what << ": ended by signal " << (WIFSIGNALED(st) ? WTERMSIG(st) : -1);
    const std::string msg = read_text(err);
    if (c.line == 0) {
      EXPECT_EQ(WEXITSTATUS(st), 0) << c.what << ": " << msg;
      continue;
    }
    EXPECT_EQ(WEXITSTATUS(st), 2) << c.what << ": " << msg;
    const std::string want = "marsim-atmosphere: " + b.path + ":" + std::to_string(c.line) + ": ";
    EXPECT_EQ(msg.substr(0, want.size()), want) << c.what << ": " << msg;
  }
}

}  // namespace
}  // namespace marsim::atmosphere
