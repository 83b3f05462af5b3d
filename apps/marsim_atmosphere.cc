// marsim-atmosphere: fits of Mars-GRAM tables and point queries.
//   marsim-atmosphere fit TABLE [--json PATH]
//   marsim-atmosphere query --table TABLE --height-km H [--lat D --lon D]
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "apps/options/tool_options.h"
#include "exit_codes.h"
#include "marsim/version.h"
#include "atmosphere/fit.h"
#include "atmosphere/grid.h"
#include "atmosphere/parse_number.h"
#include "atmosphere/report.h"
#include "atmosphere/table.h"
#include "sim/constants/constants.h"

using namespace marsim::atmosphere;

bool strict_number(const std::string& program, const std::string& name, const std::string& text, double& out,
                   double lo, double hi, bool open_lo, const char* unit);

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
  return marsim::exit_code::kBadInput;
}

// The command line of fit and query.
struct Options {
  std::string table;                // the first table (its name heads the reports)
  std::vector<std::string> tables;  // fit: every table given, merged into one grid
  std::string json;                 // fit: --json PATH
  double height_km = NAN, lat_deg = NAN, lon_deg = NAN;  // query: the point (lat, lon: the grid's first when NAN)
  FitOptions fit;
};

// The arguments after the mode (argv[1]) through Boost.Program_options;
// false (said) on one it does not know or a bad number.
bool parse_options(int argc, char** argv, Options& o) {
  namespace po = boost::program_options;
  const std::string mode = argv[1];
  po::options_description opts;
  std::vector<std::string> rest;
  opts.add_options()("json", po::value(&o.json))("table", po::value(&o.table))("height-km", po::value<std::string>())(
      "lat", po::value<std::string>())("lon", po::value<std::string>())("t-tol", po::value<std::string>())(
      "rho-tol", po::value<std::string>())("args", po::value(&rest));
  po::positional_options_description pos;
  pos.add("args", -1);
  po::variables_map vm;
  if (marsim::tools::parse_tool_options(argc, argv, 2, "marsim-atmosphere", opts, pos, vm) >= 0) return false;
  if (mode != "fit" && !rest.empty()) {
    std::fprintf(stderr, "marsim-atmosphere: unknown argument %s\n", printable(rest.front()).c_str());
    return false;
  }
  if (o.table.empty() && !rest.empty()) o.table = rest.front();
  o.tables = rest;
  auto number = [&](const char* name, double& out, double lo, double hi, bool open_lo = false) {
    return !vm.count(name) || strict_number("marsim-atmosphere", name, vm[name].as<std::string>(), out, lo, hi, open_lo, "");
  };
  // --t-tol and --rho-tol: the scenario's ranges for [atmosphere] temperature_tol_K and density_tol.
  if (!number("height-km", o.height_km, -1e6, 1e6) || !number("lat", o.lat_deg, -90, 90) ||
      !number("lon", o.lon_deg, -360, 360) || !number("t-tol", o.fit.temperature.max_deviation, 0, 1e3, true) ||
      !number("rho-tol", o.fit.ln_density.max_deviation, 0, 10, true))
    return false;
  if (vm.count("t-tol")) o.fit.temperature.max_std_dev = o.fit.temperature.max_deviation / 10;
  if (vm.count("rho-tol")) o.fit.ln_density.max_std_dev = o.fit.ln_density.max_deviation / 10;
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
    if (!out) { std::fprintf(stderr, "marsim-atmosphere: cannot write %s\n", o.json.c_str()); return marsim::exit_code::kIo; }
    // The JSON reports the first column (the shipped tables have one).
    write_report_json(out, o.table, grid.report(0, 0), o.fit);
    out.close();
    if (!out) { std::fprintf(stderr, "marsim-atmosphere: cannot write all of %s\n", o.json.c_str()); return marsim::exit_code::kIo; }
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

// A number option's text into out, strictly (atmosphere/parse_number.h)
// within [lo, hi] (or (lo, hi]); false (said, as "PROGRAM: --NAME: ...",
// the range followed by `unit`) on anything else. ask uses it too.
bool strict_number(const std::string& program, const std::string& name, const std::string& text, double& out,
                   double lo, double hi, bool open_lo, const char* unit) {
  const NumberError e = parse_number(text, out);
  if (e != NumberError::kNone) {
    std::fprintf(stderr, "%s: --%s: %s\n", program.c_str(), name.c_str(), number_error_text(e, text).c_str());
    return false;
  }
  if (out < lo || out > hi || (open_lo && out == lo)) {
    std::fprintf(stderr, "%s: --%s: %s is outside %c%g, %g]%s\n", program.c_str(), name.c_str(),
                 printable(text).c_str(), open_lo ? '(' : '[', lo, hi, unit);
    return false;
  }
  return true;
}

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
  if (!parse_options(argc, argv, o)) return marsim::exit_code::kBadInput;
  if (o.table.empty()) return usage();
  try {
    if (o.tables.empty()) o.tables.push_back(o.table);
    const std::vector<Column> columns = read_tables(o.tables);
    if (mode == "fit") return run_fit(o, columns);
    if (mode == "query") return run_query(o, columns);
  } catch (const TableError& e) {
    std::fprintf(stderr, "marsim-atmosphere: %s\n", e.what());
    return marsim::exit_code::kBadInput;
  } catch (const std::exception& e) {
    // Not an input error the library knows: said, never an abort.
    std::fprintf(stderr, "marsim-atmosphere: internal error: %s\n", e.what());
    return marsim::exit_code::kFailure;
  }
  return usage();
}
