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
#include "sim/model/constants.h"

using namespace marsim::atmosphere;

namespace {

// Mars (the flight model's defaults, sim/model/constants.h).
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
  std::string table, json;
  std::vector<std::string> tables;
  double height_km = NAN, lat = NAN, lon = NAN;
  FitOptions opt;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    // Every number strictly (atmosphere/parse_number.h), within [lo, hi].
    auto value = [&](double& out, double lo = -HUGE_VAL, double hi = HUGE_VAL, bool open_lo = false) {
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
    };
    if (a == "--json" && i + 1 < argc) json = argv[++i];
    else if (a == "--table" && i + 1 < argc) table = argv[++i];
    else if (a == "--height-km") value(height_km, -1e6, 1e6);
    else if (a == "--lat") value(lat, -90, 90);
    else if (a == "--lon") value(lon, -360, 360);
    // The scenario's ranges for [atmosphere] temperature_tol_K and density_tol.
    else if (a == "--t-tol") { value(opt.temperature.max_deviation, 0, 1e3, true); opt.temperature.max_std_dev = opt.temperature.max_deviation / 10; }
    else if (a == "--rho-tol") { value(opt.ln_density.max_deviation, 0, 10, true); opt.ln_density.max_std_dev = opt.ln_density.max_deviation / 10; }
    else if (mode == "fit" && a[0] != '-') { if (table.empty()) table = a; tables.push_back(a); }
    else { std::fprintf(stderr, "marsim-atmosphere: unknown argument %s\n", printable(a).c_str()); return usage(); }
  }
  if (table.empty()) return usage();
  try {
    if (tables.empty()) tables.push_back(table);
    std::vector<Column> columns;
    for (const auto& t : tables) {
      auto c = read_table(t);
      columns.insert(columns.end(), c.begin(), c.end());
    }
    if (mode == "fit") {
      // Checks the grid (no holes), then reports every column's fit.
      GridOptions go;
      go.fit = opt;
      const Grid grid(columns, go, table);
      for (size_t i = 0; i < grid.latitudes().size(); ++i)
        for (size_t j = 0; j < grid.longitudes().size(); ++j) {
          char name[160];
          std::snprintf(name, sizeof name, "%s, column at lat %.4f, lon %.4f", table.c_str(),
                        grid.latitudes()[i], grid.longitudes()[j]);
          print_report(std::cout, name, grid.report(i, j));
        }
      if (!json.empty()) {
        std::ofstream out(json);
        if (!out) { std::fprintf(stderr, "marsim-atmosphere: cannot write %s\n", json.c_str()); return 1; }
        // The JSON reports the first column (the shipped tables have one).
        write_report_json(out, table, grid.report(0, 0), opt);
      }
      return 0;
    }
    if (mode == "query") {
      if (std::isnan(height_km)) return usage();
      GridOptions go;
      go.fit = opt;
      const Grid grid(columns, go, table);
      const auto blend = grid.at(std::isnan(lat) ? grid.latitudes().front() : lat,
                                 std::isnan(lon) ? grid.longitudes().front() : lon);
      double t, rho;
      blend.profile->eval(height_km * 1e3, t, rho);
      std::printf("height %.6g km MOLA: density %.6e kg/m^3, temperature %.4f K, pressure %.6e Pa, "
                  "speed of sound %.4f m/s%s\n",
                  height_km, rho, t, rho * kRStar * t, std::sqrt(kGamma * kRStar * t),
                  blend.clamped ? " (outside the grid: clamped to its edge)" : "");
      return 0;
    }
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
