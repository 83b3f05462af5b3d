// marsim-atmosphere: fits of Mars-GRAM tables and point queries.
//   marsim-atmosphere fit TABLE [--json PATH]
//   marsim-atmosphere query --table TABLE --height-km H [--lat D --lon D]
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>

#include "marsim/version.h"
#include "atmosphere/fit.h"
#include "atmosphere/grid.h"
#include "atmosphere/parse_number.h"
#include "atmosphere/report.h"
#include "atmosphere/table.h"
#include "sim/constants/constants.h"

using namespace marsim::atmosphere;

namespace {

// Mars (the flight model's defaults, sim/constants/constants.h).
constexpr double kMu = marsim::kMuMars_m3_s2, kRadius = marsim::kRadiusMola_m;
constexpr double kRStar = marsim::kGasConstantMars_J_kgK, kGamma = marsim::kGammaMarsAir;

constexpr const char* kUsage =
    "usage: marsim-atmosphere fit TABLE [--json PATH] [--t-tol K] [--rho-tol X]\n"
    "       marsim-atmosphere query --table TABLE --height-km H [--lat D --lon D]\n"
    "       marsim-atmosphere serve SCENARIO [--run-id N] [--lcm-url URL] [--timeout S] [--key FILE]\n"
    "       marsim-atmosphere ask --height-km H [--lat D --lon D] [--wait S] [--lcm-url URL] [--key FILE]\n"
    "  fit     fits a Mars-GRAM table's columns (piecewise polynomials), prints the sections\n"
    "  query   density, temperature, pressure, speed of sound of a table at one point\n"
    "  serve   the atmosphere server of a distributed run (serve --help: its options)\n"
    "  ask     one point query to a running server over LCM\n"
    "  --help, --version\n";

int usage() {
  std::fputs(kUsage, stderr);
  return 2;
}

// The command line of fit and query.
struct Options {
  std::string table;                // the first table (its name heads the reports)
  std::vector<std::string> tables;  // fit: every table given, merged into one grid
  std::string json;                 // fit: --json PATH
  double height_km = NAN, lat_deg = NAN, lon_deg = NAN;  // query: the point (lat, lon: the grid's first when NAN)
  FitOptions fit;
};

// The number after option argv[i] into out, strictly (atmosphere/parse_number.h)
// within [lo, hi] (or (lo, hi]); exits with code 2 on anything else.
void number_value(int argc, char** argv, int& i, double& out, double lo = -HUGE_VAL, double hi = HUGE_VAL,
                  bool open_lo = false) {
  const std::string a = argv[i];
  if (i + 1 >= argc) {
    std::fprintf(stderr, "marsim-atmosphere: %s needs a number\n", a.c_str());
    std::exit(2);
  }
  const NumberError e = parse_number(argv[i + 1], out);
  if (e != NumberError::kNone) {
    std::fprintf(stderr, "marsim-atmosphere: %s: %s\n", a.c_str(), number_error_text(e, argv[i + 1]).c_str());
    std::exit(2);
  }
  if (out < lo || out > hi || (open_lo && out == lo)) {
    std::fprintf(stderr, "marsim-atmosphere: %s: %s is outside %c%g, %g]\n", a.c_str(),
                 printable(argv[i + 1]).c_str(), open_lo ? '(' : '[', lo, hi);
    std::exit(2);
  }
  ++i;
}

// The arguments after the mode (argv[1]); false on one it does not know.
bool parse_options(int argc, char** argv, Options& o) {
  const std::string mode = argv[1];
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--json" && i + 1 < argc) o.json = argv[++i];
    else if (a == "--table" && i + 1 < argc) o.table = argv[++i];
    else if (a == "--height-km") number_value(argc, argv, i, o.height_km, -1e6, 1e6);
    else if (a == "--lat") number_value(argc, argv, i, o.lat_deg, -90, 90);
    else if (a == "--lon") number_value(argc, argv, i, o.lon_deg, -360, 360);
    // The scenario's ranges for [atmosphere] temperature_tol_K and density_tol.
    else if (a == "--t-tol") {
      number_value(argc, argv, i, o.fit.temperature.max_deviation, 0, 1e3, true);
      o.fit.temperature.max_std_dev = o.fit.temperature.max_deviation / 10;
    } else if (a == "--rho-tol") {
      number_value(argc, argv, i, o.fit.ln_density.max_deviation, 0, 10, true);
      o.fit.ln_density.max_std_dev = o.fit.ln_density.max_deviation / 10;
    } else if (mode == "fit" && a[0] != '-') {
      if (o.table.empty()) o.table = a;
      o.tables.push_back(a);
    } else {
      std::fprintf(stderr, "marsim-atmosphere: unknown argument %s\n", printable(a).c_str());
      return false;
    }
  }
  return true;
}

// Every table's columns, in order.
std::vector<Column> read_tables(const std::vector<std::string>& tables) {
  std::vector<Column> columns;
  for (const auto& t : tables) {
    auto c = read_table(t);
    columns.insert(columns.end(), c.begin(), c.end());
  }
  return columns;
}

// fit: checks the grid (no holes), then reports every column's fit (and
// the first column's as JSON with --json).
int run_fit(const Options& o, const std::vector<Column>& columns) {
  GridOptions go;
  go.fit = o.fit;
  const Grid grid(columns, go, o.table);
  for (size_t i = 0; i < grid.latitudes().size(); ++i)
    for (size_t j = 0; j < grid.longitudes().size(); ++j) {
      char name[160];
      std::snprintf(name, sizeof name, "%s, column at lat %.4f, lon %.4f", o.table.c_str(),
                    grid.latitudes()[i], grid.longitudes()[j]);
      print_report(std::cout, name, grid.report(i, j));
    }
  if (!o.json.empty()) {
    std::ofstream out(o.json);
    if (!out) { std::fprintf(stderr, "marsim-atmosphere: cannot write %s\n", o.json.c_str()); return 1; }
    // The JSON reports the first column (the shipped tables have one).
    write_report_json(out, o.table, grid.report(0, 0), o.fit);
  }
  return 0;
}

// query: the atmosphere at one point of the grid's blend.
int run_query(const Options& o, const std::vector<Column>& columns) {
  if (std::isnan(o.height_km)) return usage();
  GridOptions go;
  go.fit = o.fit;
  const Grid grid(columns, go, o.table);
  const auto blend = grid.at(std::isnan(o.lat_deg) ? grid.latitudes().front() : o.lat_deg,
                             std::isnan(o.lon_deg) ? grid.longitudes().front() : o.lon_deg);
  double t, rho;
  blend.profile->eval(o.height_km * 1e3, t, rho);
  std::printf("height %.6g km MOLA: density %.6e kg/m^3, temperature %.4f K, pressure %.6e Pa, "
              "speed of sound %.4f m/s%s\n",
              o.height_km, rho, t, rho * kRStar * t, std::sqrt(kGamma * kRStar * t),
              blend.clamped ? " (outside the grid: clamped to its edge)" : "");
  return 0;
}

}  // namespace

int serve(int argc, char** argv);
int ask(int argc, char** argv);

int main(int argc, char** argv) {
  if (marsim::answer_version(argc, argv, "marsim-atmosphere")) return 0;
  if (marsim::answer_help(argc, argv, kUsage)) return 0;
  if (argc < 2) return usage();
  const std::string mode = argv[1];
  if (mode == "serve") return serve(argc - 1, argv + 1);
  if (mode == "ask") return ask(argc - 1, argv + 1);
  Options o;
  if (!parse_options(argc, argv, o)) return usage();
  if (o.table.empty()) return usage();
  try {
    if (o.tables.empty()) o.tables.push_back(o.table);
    const std::vector<Column> columns = read_tables(o.tables);
    if (mode == "fit") return run_fit(o, columns);
    if (mode == "query") return run_query(o, columns);
  } catch (const TableError& e) {
    std::fprintf(stderr, "marsim-atmosphere: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    // Not an input error the library knows: said, never an abort.
    std::fprintf(stderr, "marsim-atmosphere: internal error: %s\n", e.what());
    return 1;
  }
  return usage();
}
