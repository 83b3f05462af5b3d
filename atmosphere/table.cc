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

// The namelists in the table's folder that name it as their OUTFL.
std::vector<Expectation> expectations(const std::string& path) {
  namespace fs = std::filesystem;
  std::vector<Expectation> out;
  std::error_code ec;
  const fs::path table(path);
  const fs::path dir = table.has_parent_path() ? table.parent_path() : fs::path(".");
  std::vector<fs::path> candidates;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = lower(it->path().filename().string());
    if (name.find("namelist") == std::string::npos && name.rfind("input", 0) != 0) continue;
    std::error_code e2;
    if (!it->is_regular_file(e2) || it->file_size(e2) > (1u << 20) || e2) continue;
    candidates.push_back(it->path());
  }
  std::sort(candidates.begin(), candidates.end());
  for (const auto& c : candidates) {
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

std::vector<Column> read_table(const std::string& path) {
  {
    std::error_code ec;
    const auto st = std::filesystem::status(path, ec);
    if (!ec && std::filesystem::exists(st) && !std::filesystem::is_regular_file(st))
      throw TableError(path + ": not a regular file");
  }
  std::ifstream in(path);
  if (!in) throw TableError(path + ": cannot open");
  std::string line;
  int lineno = 0;
  std::string header;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.size() > kMaxLine) fail(path, lineno, "line longer than 1 MB: not a table");
    if (!blank(line)) { header = line; break; }
  }
  if (header.empty()) throw TableError(path + ": empty file (no header line)");
  const bool csv = header.find(',') != std::string::npos;
  const auto names = split(header, csv);
  const int header_line = lineno;

  // Column names: Mars-GRAM's, or the CSV's.
  const char* const gram[] = {"HgtMOLA", "LatPC", "LonE", "Denkgm3", "Temp"};
  const char* const plain[] = {"height_km", "lat_deg", "lon_deg", "density_kg_m3", "temperature_K"};
  const char* const* want = csv ? plain : gram;
  int idx[5];
  for (int k = 0; k < 5; ++k) {
    idx[k] = -1;
    for (size_t j = 0; j < names.size(); ++j)
      if (names[j] == want[k]) {
        if (idx[k] >= 0) fail(path, header_line, std::string("column ") + want[k] + " appears twice");
        idx[k] = static_cast<int>(j);
      }
    if (idx[k] < 0) fail(path, header_line, std::string("missing column ") + want[k]);
  }
  // The density's standard deviation, optional (Monte Carlo dispersions).
  const char* const sigma_name = csv ? "density_sigma_pct" : "sigD";
  int sigma_idx = -1;
  for (size_t j = 0; j < names.size(); ++j)
    if (names[j] == sigma_name) {
      if (sigma_idx >= 0) fail(path, header_line, std::string("column ") + sigma_name + " appears twice");
      sigma_idx = static_cast<int>(j);
    }

  const std::vector<Expectation> expect = expectations(path);

  std::vector<Column> columns;
  std::map<std::pair<double, double>, size_t> by_site;
  long rows = 0;
  int last_line = header_line;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.size() > kMaxLine) fail(path, lineno, "line longer than 1 MB: not a table row");
    if (blank(line)) continue;
    const auto f = split(line, csv);
    if (f.size() != names.size())
      fail(path, lineno, "expected " + std::to_string(names.size()) + " fields, found " +
                             std::to_string(f.size()));
    double v[5];
    for (int k = 0; k < 5; ++k) v[k] = number(path, lineno, want[k], f[idx[k]]);
    const std::string col_h = std::string("column ") + want[0] + ": ";
    if (v[0] < kMinHeight_km || v[0] > kMaxHeight_km)
      fail(path, lineno, col_h + "height " + printable(f[idx[0]]) + " km is outside [-10, 10000] km");
    if (v[3] <= 0.0) fail(path, lineno, std::string("column ") + want[3] + ": density must be > 0");
    if (v[3] > kMaxDensity_kg_m3)
      fail(path, lineno, std::string("column ") + want[3] + ": density " + printable(f[idx[3]]) +
                             " kg/m^3 is above 100 kg/m^3: not an atmosphere a rocket flies through");
    if (v[4] <= 0.0) fail(path, lineno, std::string("column ") + want[4] + ": temperature must be > 0");
    if (v[4] > kMaxTemperature_K)
      fail(path, lineno, std::string("column ") + want[4] + ": temperature " + printable(f[idx[4]]) +
                             " K is above 10000 K");
    if (v[1] < -90.0 || v[1] > 90.0) fail(path, lineno, std::string("column ") + want[1] + ": latitude out of [-90, 90]");
    if (v[2] < -360.0 || v[2] > 360.0) fail(path, lineno, std::string("column ") + want[2] + ": longitude out of [-360, 360]");
    for (const auto& x : expect) {
      if (rows >= x.rows)
        fail(path, lineno, "row " + std::to_string(rows + 1) + " is beyond the NPOS = " + std::to_string(x.rows) +
                               " rows of the namelist that wrote this table (" + x.namelist + ")");
      if (x.heights) {
        const double h_want = x.fhgt_km + static_cast<double>(rows) * x.delhgt_km;
        if (!(std::abs(v[0] - h_want) <= 0.005 + 1e-9 * std::abs(h_want)))
          fail(path, lineno, col_h + "height " + printable(f[idx[0]]) + " km, but the namelist that wrote this table (" +
                                 x.namelist + ": FHGT, DELHGT) puts row " + std::to_string(rows + 1) + " at " +
                                 km(h_want) + ": a row deleted, repeated or out of place");
      }
    }
    double sigma_pct = 0;
    if (sigma_idx >= 0) {
      sigma_pct = number(path, lineno, sigma_name, f[sigma_idx]);
      if (sigma_pct < 0.0 || sigma_pct > 100.0)
        fail(path, lineno, std::string("column ") + sigma_name + ": " + printable(f[sigma_idx]) +
                               " % is outside [0, 100] %");
    }
    const auto key = std::make_pair(v[1], v[2]);
    auto it = by_site.find(key);
    if (it == by_site.end()) {
      it = by_site.emplace(key, columns.size()).first;
      columns.push_back(Column{v[1], v[2], {}, {}, {}, path, {}});
    }
    Column& c = columns[it->second];
    if (!c.height_km.empty() && v[0] <= c.height_km.back())
      fail(path, lineno, col_h + "altitude " + printable(f[idx[0]]) +
                             " does not increase within the column at lat " + printable(f[idx[1]]) +
                             ", lon " + printable(f[idx[2]]));
    c.height_km.push_back(v[0]);
    c.density_kg_m3.push_back(v[3]);
    c.temperature_K.push_back(v[4]);
    c.line.push_back(lineno);
    if (sigma_idx >= 0) c.density_sigma_pct.push_back(sigma_pct);
    ++rows;
    last_line = lineno;
  }
  if (in.bad()) throw TableError(path + ": read error after line " + std::to_string(lineno));
  if (rows == 0) fail(path, header_line, "no data rows after the header");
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
  return columns;
}

}  // namespace marsim::atmosphere
