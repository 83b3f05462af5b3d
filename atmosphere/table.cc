#include "atmosphere/table.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>

#include "atmosphere/parse_number.h"

namespace marsim::atmosphere {
namespace {

// Plausibility bounds of a Mars atmosphere table (see table.h): Mars's
// deepest point is about -8.2 km MOLA (Hellas); nothing flies through an
// atmosphere 10,000 km up; Venus's surface air, 65 kg/m^3, is denser than any
// Mars air by three orders; no Mars thermosphere is near 10,000 K.
constexpr double kMinHeight_km = -10.0, kMaxHeight_km = 10000.0;
constexpr double kMaxDensity_kg_m3 = 100.0, kMaxTemperature_K = 10000.0;
// A line longer than this is not a table row (the shipped rows are 170 bytes).
constexpr size_t kMaxLine = 1 << 20;

std::vector<std::string> split(const std::string& line, bool csv) {
  std::vector<std::string> out;
  if (csv) {
    // n commas make n + 1 fields, a trailing empty one included ("1,2," is
    // three fields; std::getline would give two).
    size_t at = 0;
    while (true) {
      const size_t comma = line.find(',', at);
      const std::string field = line.substr(at, comma == std::string::npos ? std::string::npos : comma - at);
      const auto b = field.find_first_not_of(" \t\r");
      const auto e = field.find_last_not_of(" \t\r");
      out.push_back(b == std::string::npos ? "" : field.substr(b, e - b + 1));
      if (comma == std::string::npos) break;
      at = comma + 1;
    }
  } else {
    std::stringstream ss(line);
    std::string field;
    while (ss >> field) out.push_back(field);
  }
  return out;
}

[[noreturn]] void fail(const std::string& path, int line, const std::string& what) {
  throw TableError(path + ":" + std::to_string(line) + ": " + what);
}

double number(const std::string& path, int line, const std::string& name,
              const std::string& text) {
  double v = 0;
  const NumberError e = parse_number(text, v);
  if (e != NumberError::kNone) fail(path, line, "column " + name + ": " + number_error_text(e, text));
  return v;
}

bool blank(const std::string& s) { return s.find_first_not_of(" \t\r") == std::string::npos; }

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string km(double h) {
  char b[40];
  std::snprintf(b, sizeof b, "%.2f km", h);
  return b;
}

// What a Mars-GRAM namelist implies about the table it wrote (table.h).
struct Expectation {
  std::string namelist;  // "path:line" of NPOS
  long rows = 0;         // NPOS x NMONTE
  bool heights = false;  // row i at fhgt + i delhgt
  double fhgt_km = 0, delhgt_km = 0;
};

// The $INPUT... $END group of a Mars-GRAM namelist: KEY = value per line.
struct Entry {
  std::string value;
  int line = 0;
};
std::map<std::string, Entry> read_namelist(const std::filesystem::path& p) {
  std::map<std::string, Entry> out;
  std::ifstream in(p);
  std::string line;
  int lineno = 0;
  bool inside = false;
  while (std::getline(in, line) && lineno < 10000) {
    ++lineno;
    const std::string t = trim(line);
    if (t.empty()) continue;
    if (t[0] == '$' || t[0] == '&') {
      const std::string u = upper(t);
      if (!inside && (u.rfind("$INPUT", 0) == 0 || u.rfind("&INPUT", 0) == 0)) { inside = true; continue; }
      if (inside && (u.rfind("$END", 0) == 0 || u == "/")) break;
      continue;
    }
    if (t == "/" && inside) break;
    if (!inside) continue;
    const auto eq = t.find('=');
    if (eq == std::string::npos) continue;
    std::string v = trim(t.substr(eq + 1));
    if (!v.empty() && v.back() == ',') v = trim(v.substr(0, v.size() - 1));
    if (v.size() >= 2 && (v.front() == '\'' || v.front() == '"') && v.back() == v.front())
      v = trim(v.substr(1, v.size() - 2));
    out[upper(trim(t.substr(0, eq)))] = Entry{v, lineno};
  }
  return out;
}

}  // namespace

std::vector<std::string> namelists_beside(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path table(path);
  const fs::path dir = table.has_parent_path() ? table.parent_path() : fs::path(".");
  std::vector<fs::path> candidates;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = lower(it->path().filename().string());
    if (name.find("namelist") == std::string::npos && name.rfind("input", 0) != 0) continue;
    std::error_code e2;
    if (!it->is_regular_file(e2) || it->file_size(e2) > (1u << 20) || e2) continue;
    candidates.push_back(it->path());
  }
  std::sort(candidates.begin(), candidates.end());
  std::vector<std::string> out;
  for (const auto& c : candidates) out.push_back(c.string());
  return out;
}

namespace {

// The namelists in the table's folder that name it as their OUTFL.
std::vector<Expectation> expectations(const std::string& path) {
  namespace fs = std::filesystem;
  std::vector<Expectation> out;
  const fs::path table(path);
  for (const fs::path c : namelists_beside(path)) {
    const auto nl = read_namelist(c);
    auto get = [&](const char* key) -> const Entry* {
      auto it = nl.find(key);
      return it == nl.end() ? nullptr : &it->second;
    };
    const Entry* outfl = get("OUTFL");
    if (!outfl || fs::path(outfl->value).filename() != table.filename()) continue;
    const std::string where = c.string();
    auto num = [&](const Entry* e, const char* key) {
      double v = 0;
      const NumberError err = parse_number(e->value, v);
      if (err != NumberError::kNone)
        throw TableError(where + ":" + std::to_string(e->line) + ": " + key + ": " +
                         number_error_text(err, e->value) + " (this namelist names " + path + " as its OUTFL)");
      return v;
    };
    auto whole = [&](const Entry* e, const char* key) {
      const double v = num(e, key);
      if (v != std::floor(v) || v < 0 || v > 1e7)
        throw TableError(where + ":" + std::to_string(e->line) + ": " + key + ": '" + printable(e->value) +
                         "' is not a count from 0 to 10000000");
      return static_cast<long>(v);
    };
    const Entry* traj = get("TRAJFL");
    if (traj && lower(traj->value) != "null" && !traj->value.empty()) continue;  // positions from a file
    const Entry* npos = get("NPOS");
    if (!npos) continue;
    Expectation x;
    x.namelist = where + ":" + std::to_string(npos->line);
    const long n = whole(npos, "NPOS");
    if (n == 0) continue;  // NPOS = 0: positions from the trajectory file
    const Entry* nmonte = get("NMONTE");
    const long runs = nmonte ? std::max(1L, whole(nmonte, "NMONTE")) : 1;
    x.rows = n * runs;
    const Entry *fhgt = get("FHGT"), *del = get("DELHGT"), *dlat = get("DELLAT"), *dlon = get("DELLON"),
                *mola = get("MOLAHGTS");
    if (runs == 1 && fhgt && del && dlat && dlon && mola && num(dlat, "DELLAT") == 0 &&
        num(dlon, "DELLON") == 0 && num(mola, "MOLAhgts") == 1) {
      x.heights = true;
      x.fhgt_km = num(fhgt, "FHGT");
      x.delhgt_km = num(del, "DELHGT");
    }
    out.push_back(x);
  }
  return out;
}

}  // namespace

std::string Column::where() const {
  char b[120];
  std::snprintf(b, sizeof b, "column at lat %.4f, lon %.4f", lat_deg, lon_deg);
  return (file.empty() ? std::string() : file + ", ") + b;
}

std::string Column::where_row(size_t i) const {
  if (!file.empty() && i < line.size()) return file + ":" + std::to_string(line[i]);
  return where();
}

namespace {

// Column names: Mars-GRAM's, or the CSV's; in the order height, latitude,
// longitude, density, temperature.
const char* const kGramColumns[] = {"HgtMOLA", "LatPC", "LonE", "Denkgm3", "Temp"};
const char* const kCsvColumns[] = {"height_km", "lat_deg", "lon_deg", "density_kg_m3", "temperature_K"};
enum ColumnId { kHeight = 0, kLat = 1, kLon = 2, kDensity = 3, kTemperature = 4, kColumns = 5 };

// Where a table's header puts each column.
struct Layout {
  bool csv = false;
  std::vector<std::string> names;  // every column of the header
  int header_line = 0;
  const char* const* want = nullptr;  // the five needed columns' names (kGramColumns or kCsvColumns)
  int idx[kColumns] = {};             // their positions
  const char* sigma_name = nullptr;   // the density's standard deviation, optional (Monte Carlo dispersions)
  int sigma_idx = -1;                 // its position, -1 when absent
};

// One data row, in the table's units.
struct Row {
  double v[kColumns];  // height km, latitude deg, longitude deg, density kg/m^3, temperature K
  double sigma_pct = 0;
};

void require_regular_file(const std::string& path) {
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (!ec && std::filesystem::exists(st) && !std::filesystem::is_regular_file(st))
    throw TableError(path + ": not a regular file");
}

// The first line that is not blank.
std::string read_header_line(std::istream& in, const std::string& path, int& lineno) {
  std::string line;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.size() > kMaxLine) fail(path, lineno, "line longer than 1 MB: not a table");
    if (!blank(line)) return line;
  }
  throw TableError(path + ": empty file (no header line)");
}

// The position of column `name` in the header, -1 when absent; twice is an error.
int column_index(const Layout& l, const char* name, const std::string& path) {
  int idx = -1;
  for (size_t j = 0; j < l.names.size(); ++j)
    if (l.names[j] == name) {
      if (idx >= 0) fail(path, l.header_line, std::string("column ") + name + " appears twice");
      idx = static_cast<int>(j);
    }
  return idx;
}

Layout read_layout(const std::string& header, int header_line, const std::string& path) {
  Layout l;
  l.csv = header.find(',') != std::string::npos;
  l.names = split(header, l.csv);
  l.header_line = header_line;
  l.want = l.csv ? kCsvColumns : kGramColumns;
  for (int k = 0; k < kColumns; ++k) {
    l.idx[k] = column_index(l, l.want[k], path);
    if (l.idx[k] < 0) fail(path, header_line, std::string("missing column ") + l.want[k]);
  }
  l.sigma_name = l.csv ? "density_sigma_pct" : "sigD";
  l.sigma_idx = column_index(l, l.sigma_name, path);
  return l;
}

std::string column_prefix(const Layout& l, ColumnId k) { return std::string("column ") + l.want[k] + ": "; }

// The five values of a row's fields f, within the plausibility bounds.
Row read_row_values(const std::vector<std::string>& f, const Layout& l, const std::string& path, int lineno) {
  Row r;
  double* v = r.v;
  for (int k = 0; k < kColumns; ++k) v[k] = number(path, lineno, l.want[k], f[l.idx[k]]);
  if (v[kHeight] < kMinHeight_km || v[kHeight] > kMaxHeight_km)
    fail(path, lineno, column_prefix(l, kHeight) + "height " + printable(f[l.idx[kHeight]]) +
                           " km is outside [-10, 10000] km");
  if (v[kDensity] <= 0.0) fail(path, lineno, column_prefix(l, kDensity) + "density must be > 0");
  if (v[kDensity] > kMaxDensity_kg_m3)
    fail(path, lineno, column_prefix(l, kDensity) + "density " + printable(f[l.idx[kDensity]]) +
                           " kg/m^3 is above 100 kg/m^3: not an atmosphere a rocket flies through");
  if (v[kTemperature] <= 0.0) fail(path, lineno, column_prefix(l, kTemperature) + "temperature must be > 0");
  if (v[kTemperature] > kMaxTemperature_K)
    fail(path, lineno, column_prefix(l, kTemperature) + "temperature " + printable(f[l.idx[kTemperature]]) +
                           " K is above 10000 K");
  if (v[kLat] < -90.0 || v[kLat] > 90.0) fail(path, lineno, column_prefix(l, kLat) + "latitude out of [-90, 90]");
  if (v[kLon] < -360.0 || v[kLon] > 360.0)
    fail(path, lineno, column_prefix(l, kLon) + "longitude out of [-360, 360]");
  return r;
}

// Row number `rows` (from 0) as the namelists that wrote the table expect
// it: within their NPOS rows, at their height.
void check_row_against_namelists(const std::vector<Expectation>& expect, long rows, double height_km,
                                 const std::string& height_text, const Layout& l, const std::string& path,
                                 int lineno) {
  for (const auto& x : expect) {
    if (rows >= x.rows)
      fail(path, lineno, "row " + std::to_string(rows + 1) + " is beyond the NPOS = " + std::to_string(x.rows) +
                             " rows of the namelist that wrote this table (" + x.namelist + ")");
    if (x.heights) {
      const double h_want = x.fhgt_km + static_cast<double>(rows) * x.delhgt_km;
      if (!(std::abs(height_km - h_want) <= 0.005 + 1e-9 * std::abs(h_want)))
        fail(path, lineno, column_prefix(l, kHeight) + "height " + printable(height_text) +
                               " km, but the namelist that wrote this table (" + x.namelist +
                               ": FHGT, DELHGT) puts row " + std::to_string(rows + 1) + " at " + km(h_want) +
                               ": a row deleted, repeated or out of place");
    }
  }
}

// The density's standard deviation in %, when the table has the column.
double read_sigma_pct(const std::vector<std::string>& f, const Layout& l, const std::string& path, int lineno) {
  const double sigma_pct = number(path, lineno, l.sigma_name, f[l.sigma_idx]);
  if (sigma_pct < 0.0 || sigma_pct > 100.0)
    fail(path, lineno, std::string("column ") + l.sigma_name + ": " + printable(f[l.sigma_idx]) +
                           " % is outside [0, 100] %");
  return sigma_pct;
}

// Appends the row to its site's column (a new one for a new site); heights
// increase within a column.
void append_row(const Row& r, const std::vector<std::string>& f, const Layout& l, const std::string& path,
                int lineno, std::vector<Column>& columns, std::map<std::pair<double, double>, size_t>& by_site) {
  const auto key = std::make_pair(r.v[kLat], r.v[kLon]);
  auto it = by_site.find(key);
  if (it == by_site.end()) {
    it = by_site.emplace(key, columns.size()).first;
    columns.push_back(Column{r.v[kLat], r.v[kLon], {}, {}, {}, path, {}});
  }
  Column& c = columns[it->second];
  if (!c.height_km.empty() && r.v[kHeight] <= c.height_km.back())
    fail(path, lineno, column_prefix(l, kHeight) + "altitude " + printable(f[l.idx[kHeight]]) +
                           " does not increase within the column at lat " + printable(f[l.idx[kLat]]) +
                           ", lon " + printable(f[l.idx[kLon]]));
  c.height_km.push_back(r.v[kHeight]);
  c.density_kg_m3.push_back(r.v[kDensity]);
  c.temperature_K.push_back(r.v[kTemperature]);
  c.line.push_back(lineno);
  if (l.sigma_idx >= 0) c.density_sigma_pct.push_back(r.sigma_pct);
}

// The whole table read: rows there, as many as the namelists say, and
// every column long enough to fit.
void check_complete(const std::vector<Column>& columns, long rows, const std::vector<Expectation>& expect,
                    const Layout& l, const std::string& path, int last_line) {
  if (rows == 0) fail(path, l.header_line, "no data rows after the header");
  for (const auto& x : expect)
    if (rows < x.rows)
      fail(path, last_line, "the table ends after " + std::to_string(rows) + " rows (at " +
                                km(columns.back().height_km.back()) + "), but the namelist that wrote it (" +
                                x.namelist + ") says NPOS = " + std::to_string(x.rows) +
                                " rows: the table is cut");
  for (const auto& c : columns)
    if (c.height_km.size() < 4)
      throw TableError(c.where() + ": " + std::to_string(c.height_km.size()) +
                       " rows; a column needs at least 4 altitudes");
}

}  // namespace

std::vector<Column> read_table(const std::string& path) {
  require_regular_file(path);
  std::ifstream in(path);
  if (!in) throw TableError(path + ": cannot open");
  int lineno = 0;
  const std::string header = read_header_line(in, path, lineno);
  const Layout layout = read_layout(header, lineno, path);
  const std::vector<Expectation> expect = expectations(path);

  std::vector<Column> columns;
  std::map<std::pair<double, double>, size_t> by_site;
  long rows = 0;
  int last_line = layout.header_line;
  std::string line;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.size() > kMaxLine) fail(path, lineno, "line longer than 1 MB: not a table row");
    if (blank(line)) continue;
    const auto f = split(line, layout.csv);
    if (f.size() != layout.names.size())
      fail(path, lineno, "expected " + std::to_string(layout.names.size()) + " fields, found " +
                             std::to_string(f.size()));
    Row r = read_row_values(f, layout, path, lineno);
    check_row_against_namelists(expect, rows, r.v[kHeight], f[layout.idx[kHeight]], layout, path, lineno);
    if (layout.sigma_idx >= 0) r.sigma_pct = read_sigma_pct(f, layout, path, lineno);
    append_row(r, f, layout, path, lineno, columns, by_site);
    ++rows;
    last_line = lineno;
  }
  if (in.bad()) throw TableError(path + ": read error after line " + std::to_string(lineno));
  check_complete(columns, rows, expect, layout, path, last_line);
  return columns;
}

}  // namespace marsim::atmosphere
