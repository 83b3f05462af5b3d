#include "atmosphere/table.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>

namespace marsim::atmosphere {
namespace {

std::vector<std::string> split(const std::string& line, bool csv) {
  std::vector<std::string> out;
  if (csv) {
    std::string field;
    std::stringstream ss(line);
    while (std::getline(ss, field, ',')) {
      const auto b = field.find_first_not_of(" \t\r");
      const auto e = field.find_last_not_of(" \t\r");
      out.push_back(b == std::string::npos ? "" : field.substr(b, e - b + 1));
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
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (end == begin || *end != '\0' || errno == ERANGE)
    fail(path, line, "column " + name + ": '" + text + "' is not a number");
  if (!std::isfinite(v)) fail(path, line, "column " + name + ": value is " + text);
  return v;
}

bool blank(const std::string& s) { return s.find_first_not_of(" \t\r") == std::string::npos; }

}  // namespace

std::vector<Column> read_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw TableError(path + ": cannot open");
  std::string line;
  int lineno = 0;
  std::string header;
  while (std::getline(in, line)) {
    ++lineno;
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
      if (names[j] == want[k]) idx[k] = static_cast<int>(j);
    if (idx[k] < 0) fail(path, header_line, std::string("missing column ") + want[k]);
  }

  std::vector<Column> columns;
  std::map<std::pair<double, double>, size_t> by_site;
  int rows = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (blank(line)) continue;
    const auto f = split(line, csv);
    if (f.size() != names.size())
      fail(path, lineno, "expected " + std::to_string(names.size()) + " fields, found " +
                             std::to_string(f.size()));
    double v[5];
    for (int k = 0; k < 5; ++k) v[k] = number(path, lineno, want[k], f[idx[k]]);
    if (v[3] <= 0.0) fail(path, lineno, std::string("column ") + want[3] + ": density must be > 0");
    if (v[4] <= 0.0) fail(path, lineno, std::string("column ") + want[4] + ": temperature must be > 0");
    if (v[1] < -90.0 || v[1] > 90.0) fail(path, lineno, std::string("column ") + want[1] + ": latitude out of [-90, 90]");
    const auto key = std::make_pair(v[1], v[2]);
    auto it = by_site.find(key);
    if (it == by_site.end()) {
      it = by_site.emplace(key, columns.size()).first;
      columns.push_back(Column{v[1], v[2], {}, {}, {}});
    }
    Column& c = columns[it->second];
    if (!c.height_km.empty() && v[0] <= c.height_km.back())
      fail(path, lineno, std::string("column ") + want[0] + ": altitude " + f[idx[0]] +
                             " does not increase within the column at lat " + f[idx[1]] +
                             ", lon " + f[idx[2]]);
    c.height_km.push_back(v[0]);
    c.density_kg_m3.push_back(v[3]);
    c.temperature_K.push_back(v[4]);
    ++rows;
  }
  if (rows == 0) throw TableError(path + ": no data rows after the header");
  for (const auto& c : columns)
    if (c.height_km.size() < 4)
      throw TableError(path + ": the column at lat " + std::to_string(c.lat_deg) + ", lon " +
                       std::to_string(c.lon_deg) + " has fewer than 4 altitudes");
  return columns;
}

}  // namespace marsim::atmosphere
