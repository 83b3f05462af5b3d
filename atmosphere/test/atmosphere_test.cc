// The atmosphere library: table readers and their rejections, the fits of
// the shipped Mars-GRAM table, the hydrostatic extension, grid blending.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "atmosphere/fit.h"
#include "atmosphere/grid.h"
#include "atmosphere/parse_number.h"
#include "atmosphere/standin.h"
#include "atmosphere/table.h"
#include "sim/constants/constants.h"
#include "testing/text_files.h"

namespace marsim::atmosphere {
namespace {

using marsim::test::join;
using marsim::test::lines_of;
using marsim::test::read_text;

const std::string kTable = std::string(MARSIM_SOURCE_DIR) + "/data/mars-gram/MarsGRAMNominal.txt";
constexpr double kMu = marsim::kMuMars_m3_s2, kR = marsim::kRadiusMola_m;
constexpr double kRStar = marsim::kGasConstantMars_J_kgK, kGamma = marsim::kGammaMarsAir;

std::string temp_file(const std::string& text, const char* ext = ".txt") {
  static int n = 0;
  const std::string path = ::testing::TempDir() + "marsim_table_" + std::to_string(::getpid()) +
                           "_" + std::to_string(n++) + ext;
  std::ofstream(path) << text;
  return path;
}

// The error of reading `path`, after the path; "(accepted)" when read.
std::string error_of_path(const std::string& path) {
  try {
    read_table(path);
  } catch (const TableError& e) {
    const std::string w = e.what();
    return w.rfind(path, 0) == 0 ? w.substr(path.size()) : "(no path) " + w;
  }
  return "(accepted)";
}

std::string km2(double h) {
  char b[40];
  std::snprintf(b, sizeof b, "%.2f", h);
  return b;
}

std::string error_of(const std::string& text, const char* ext = ".txt") {
  const std::string path = temp_file(text, ext);
  try {
    read_table(path);
  } catch (const TableError& e) {
    std::remove(path.c_str());
    return std::string(e.what()).substr(path.size());  // what follows the file name
  }
  std::remove(path.c_str());
  return "(accepted)";
}

const char* kHeader = "    Time  HgtMOLA LatPC   LonE    Denkgm3   Temp  EWind\n";
std::string row(double h, double rho, double t, double lat = 18.44) {
  char b[200];
  std::snprintf(b, sizeof b, "  0. %6.2f %6.2f  77.45 %10.3E %6.1f  1.0\n", h, lat, rho, t);
  return b;
}
std::string good_rows(int n) {
  std::string s;
  for (int i = 0; i < n; ++i) s += row(i * 0.5, 1e-2 * std::exp(-i * 0.05), 210 - i);
  return s;
}

TEST(Table, ReadsTheShippedMarsGramTable) {
  const auto cols = read_table(kTable);
  ASSERT_EQ(cols.size(), 1u);
  EXPECT_EQ(cols[0].height_km.size(), 401u);
  EXPECT_DOUBLE_EQ(cols[0].lat_deg, 18.44);
  EXPECT_DOUBLE_EQ(cols[0].lon_deg, 77.45);
  EXPECT_DOUBLE_EQ(cols[0].density_kg_m3[0], 1.466e-2);
  EXPECT_DOUBLE_EQ(cols[0].temperature_K.back(), 168.9);
}

TEST(Table, ReadsPlainCsv) {
  std::string csv = "height_km,lat_deg,lon_deg,density_kg_m3,temperature_K,pressure_Pa\n";
  for (int i = 0; i < 6; ++i) csv += std::to_string(i) + ",10,20,0.01,200,500\n";
  const std::string p = temp_file(csv, ".csv");
  const auto cols = read_table(p);
  std::remove(p.c_str());
  ASSERT_EQ(cols.size(), 1u);
  EXPECT_EQ(cols[0].height_km.size(), 6u);
  EXPECT_EQ(cols[0].lon_deg, 20);
}

TEST(Table, RejectsMalformedTablesNamingTheLine) {
  EXPECT_EQ(error_of(""), ": empty file (no header line)");
  EXPECT_EQ(error_of(kHeader), ":1: no data rows after the header");
  EXPECT_EQ(error_of("\n\n" + std::string(kHeader) + "\n"), ":3: no data rows after the header");
  // A trailing comma is one more (empty) field.
  EXPECT_EQ(error_of("height_km,lat_deg,lon_deg,density_kg_m3,temperature_K\n0,10,20,0.01,200,\n", ".csv"),
            ":2: expected 5 fields, found 6");
  EXPECT_EQ(error_of("    Time  HgtMOLA LatPC   LonE    Temp\n" + good_rows(5)),
            ":1: missing column Denkgm3");
  std::string bad = std::string(kHeader) + good_rows(5);
  bad += "  0.  2.50  18.44  77.45  abc  205.0  1.0\n";
  EXPECT_EQ(error_of(bad), ":7: column Denkgm3: 'abc' is not a number");
  EXPECT_EQ(error_of(std::string(kHeader) + good_rows(5) + row(2.5, -1e-3, 200)),
            ":7: column Denkgm3: density must be > 0");
  EXPECT_EQ(error_of(std::string(kHeader) + good_rows(5) + row(2.5, 0.0, 200)),
            ":7: column Denkgm3: density must be > 0");
  EXPECT_EQ(error_of(std::string(kHeader) + good_rows(5) + row(2.5, 1e-3, 0.0)),
            ":7: column Temp: temperature must be > 0");
  EXPECT_EQ(error_of(std::string(kHeader) + good_rows(5) + "  0.  2.50  18.44  77.45  nan  205.0  1.0\n"),
            ":7: column Denkgm3: 'nan' is not finite");
  EXPECT_EQ(error_of(std::string(kHeader) + good_rows(5) + row(1.0, 1e-3, 200)),
            ":7: column HgtMOLA: altitude 1.00 does not increase within the column at lat 18.44, lon 77.45");
  EXPECT_EQ(error_of(std::string(kHeader) + good_rows(5) + "  0.  2.50  18.44\n"),
            ":7: expected 7 fields, found 3");
}

TEST(Grid, RejectsAGridWithAHole) {
  std::string t = kHeader;
  for (double lat : {10.0, 20.0})
    for (int i = 0; i < 30; ++i) t += row(i, 1e-2 * std::exp(-0.1 * i), 200, lat);
  // lon 80 only at lat 10: (20, 80) is missing.
  for (int i = 0; i < 30; ++i) {
    char b[200];
    std::snprintf(b, sizeof b, "  0. %6.2f  10.00  80.00 %10.3E  200.0  1.0\n", 1.0 * i, 1e-2 * std::exp(-0.1 * i));
    t += b;
  }
  const std::string p = temp_file(t);
  auto cols = read_table(p);
  try {
    Grid g(cols, GridOptions{}, p);
    FAIL() << "accepted a grid with a hole";
  } catch (const TableError& e) {
    EXPECT_NE(std::string(e.what()).find("the grid has a hole: no column at lat 20"), std::string::npos) << e.what();
  }
  std::remove(p.c_str());
}

class ShippedFit : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    column_ = new Column(read_table(kTable)[0]);
    report_ = new FitReport;
    profile_ = new Profile(fit_profile(*column_, FitOptions{}, kMu, kR, kRStar, kGamma, report_));
  }
  static void TearDownTestSuite() { delete column_; delete report_; delete profile_; }
  static Column* column_;
  static FitReport* report_;
  static Profile* profile_;
};
Column* ShippedFit::column_ = nullptr;
FitReport* ShippedFit::report_ = nullptr;
Profile* ShippedFit::profile_ = nullptr;

TEST_F(ShippedFit, MeetsItsCriteriaAndReportsHonestly) {
  const FitOptions opt;
  for (const auto& s : report_->temperature) {
    EXPECT_LE(s.degree, 8);
    EXPECT_LE(s.max_deviation, opt.temperature.max_deviation);
    EXPECT_LE(s.std_dev, opt.temperature.max_std_dev);
  }
  for (const auto& s : report_->ln_density) {
    EXPECT_LE(s.degree, 10);
    EXPECT_LE(s.max_deviation, opt.ln_density.max_deviation);
    EXPECT_LE(s.std_dev, opt.ln_density.max_std_dev);
  }
  // Recomputed here against every row, independently of the report.
  double max_t = 0, max_rho = 0;
  for (size_t i = 0; i < column_->height_km.size(); ++i) {
    double t, rho;
    profile_->eval(column_->height_km[i] * 1e3, t, rho);
    max_t = std::max(max_t, std::abs(t - column_->temperature_K[i]));
    max_rho = std::max(max_rho, std::abs(rho / column_->density_kg_m3[i] - 1));
  }
  EXPECT_LE(max_t, opt.temperature.max_deviation);
  EXPECT_LE(max_rho, std::exp(opt.ln_density.max_deviation) - 1);
  EXPECT_DOUBLE_EQ(max_t, report_->max_temperature_error_K);
  EXPECT_DOUBLE_EQ(max_rho, report_->max_rel_density_error);
  // Far fewer sections than rows.
  EXPECT_LT(profile_->num_sections(), 30);
}

TEST_F(ShippedFit, ContinuousInValueAndSlopeAtEveryBound) {
  for (int i = 0; i + 1 < profile_->num_sections(); ++i) {
    const auto& a = profile_->sections[i];
    const auto& b = profile_->sections[i + 1];
    const double h = a.h_hi_m;
    ASSERT_EQ(h, b.h_lo_m);
    for (auto [pa, pb] : {std::make_pair(&a.temperature_K, &b.temperature_K),
                          std::make_pair(&a.ln_density, &b.ln_density)}) {
      const double va = pa->eval(h), vb = pb->eval(h);
      EXPECT_LE(std::abs(va - vb), 1e-10 * std::abs(vb)) << "value at " << h;
      const double da = pa->derivative(h), db = pb->derivative(h);
      EXPECT_LE(std::abs(da - db), 1e-10 * std::max(std::abs(db), 1e-6)) << "slope at " << h;
    }
  }
}

TEST_F(ShippedFit, SameTableSameCoefficientsBitForBit) {
  const Profile again = fit_profile(*column_, FitOptions{}, kMu, kR, kRStar, kGamma);
  ASSERT_EQ(again.num_sections(), profile_->num_sections());
  for (int i = 0; i < again.num_sections(); ++i) {
    EXPECT_EQ(again.sections[i].temperature_K.c, profile_->sections[i].temperature_K.c);
    EXPECT_EQ(again.sections[i].ln_density.c, profile_->sections[i].ln_density.c);
  }
}

TEST_F(ShippedFit, HydrostaticExtensionAboveTheTop) {
  double t_top, rho_top;
  const double top = profile_->top_m();
  profile_->eval(top - 1e-6, t_top, rho_top);
  for (double dh : {0.0, 1e3, 50e3, 300e3, 2000e3}) {
    double t, rho;
    profile_->eval(top + dh, t, rho);
    const double r_top = kR + top, r = kR + top + dh;
    const double want = rho_top * std::exp(-kMu / (kRStar * t_top) * (1 / r_top - 1 / r));
    EXPECT_NEAR(t, t_top, 1e-9);
    EXPECT_NEAR(rho / want, 1.0, 1e-9) << dh;
  }
  // Below the bottom, the bottom values held.
  double t_b, rho_b, t, rho;
  profile_->eval(profile_->bottom_m(), t_b, rho_b);
  profile_->eval(profile_->bottom_m() - 800, t, rho);
  EXPECT_EQ(t, t_b);
  EXPECT_NEAR(rho, rho_b, 1e-15);
}

// A synthetic column: T and ln rho linear in h (exactly representable).
Column linear_column(double lat, double lon, double t0, double dt_per_km, double lnr0, double dl_per_km) {
  Column c;
  c.lat_deg = lat;
  c.lon_deg = lon;
  for (int i = 0; i <= 100; ++i) {
    c.height_km.push_back(i);
    c.temperature_K.push_back(t0 + dt_per_km * i);
    c.density_kg_m3.push_back(std::exp(lnr0 + dl_per_km * i));
  }
  return c;
}

TEST(Grid, BilinearBlendOfKnownCorners) {
  std::vector<Column> cols{linear_column(0, 0, 200, -1.0, -4, -0.10), linear_column(0, 10, 220, -0.5, -4.5, -0.11),
                           linear_column(20, 0, 180, -0.8, -3.8, -0.09), linear_column(20, 10, 210, -0.2, -4.2, -0.12)};
  Grid g(cols, GridOptions{}, "synthetic");
  const double lat = 5, lon = 7.5;
  const auto b = g.at(lat, lon);
  EXPECT_FALSE(b.clamped);
  const double fi = 0.25, fj = 0.75;
  const double w[4] = {(1 - fi) * (1 - fj), (1 - fi) * fj, fi * (1 - fj), fi * fj};
  for (double h_km : {0.0, 13.0, 47.5, 99.0}) {
    double want_t = 0, want_l = 0;
    for (int c = 0; c < 4; ++c) {
      want_t += w[c] * (cols[c].temperature_K[0] + (cols[c].temperature_K[1] - cols[c].temperature_K[0]) * h_km);
      want_l += w[c] * (std::log(cols[c].density_kg_m3[0]) + (std::log(cols[c].density_kg_m3[1]) - std::log(cols[c].density_kg_m3[0])) * h_km);
    }
    double t, rho;
    b.profile->eval(h_km * 1e3, t, rho);
    EXPECT_NEAR(t, want_t, 1e-9) << h_km;
    EXPECT_NEAR(std::log(rho), want_l, 1e-9) << h_km;
  }
  // At a corner the blend is that column.
  const auto corner = g.at(20, 10);
  double t, rho;
  corner.profile->eval(50e3, t, rho);
  EXPECT_NEAR(t, 210 - 0.2 * 50, 1e-9);
  // Outside: clamped to the edge, and said so.
  const auto out = g.at(30, -5);
  EXPECT_TRUE(out.clamped);
  EXPECT_EQ(out.lat_used_deg, 20);
  EXPECT_EQ(out.lon_used_deg, 0);
  out.profile->eval(50e3, t, rho);
  EXPECT_NEAR(t, 180 - 0.8 * 50, 1e-9);
}

// --- Issue 8, section 2: every bad table is a TableError naming file and line.

// The shipped table's lines (header first).
std::vector<std::string> shipped_lines() { return lines_of(read_text(kTable)); }

// Reads and fits (as marsim-atmosphere fit does); the error text, or "(accepted)".
std::string fit_error_of(const std::string& path, const FitOptions& opt = FitOptions{}) {
  try {
    GridOptions go;
    go.fit = opt;
    Grid g(read_table(path), go, path);
  } catch (const TableError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(ParseNumber, AcceptsDecimalNumbersOnly) {
  double v = -1;
  for (auto [text, want] : std::vector<std::pair<std::string, double>>{
           {"-12", -12}, {"0.5", 0.5}, {"1.466E-02", 0.01466}, {"+3", 3}, {".5", 0.5}, {"5.", 5}, {"0", 0}, {"-0", 0}}) {
    EXPECT_EQ(parse_number(text, v), NumberError::kNone) << text;
    EXPECT_EQ(v, want) << text;
  }
  for (const std::string& text : std::vector<std::string>{"", "abc", "5 ", " 5", "0x10", "0x1p3", "1e", "e5", "1,5", "--1", "+-1", ".", "1.2.3",
                                 std::string("1.5\0" "7", 5), "5km"})
    EXPECT_EQ(parse_number(text, v), NumberError::kNotANumber) << text;
  for (const char* text : {"inf", "-inf", "Infinity", "nan", "NaN", "-nan"})
    EXPECT_EQ(parse_number(text, v), NumberError::kNonFinite) << text;
  for (const char* text : {"1e400", "-1e309", "1e-400", "1e-310"})
    EXPECT_EQ(parse_number(text, v), NumberError::kOutOfRange) << text;
  // A hostile value is cut and made printable in messages.
  EXPECT_EQ(number_error_text(NumberError::kNotANumber, std::string(100, 'x')), "'" + std::string(40, 'x') + "...' is not a number");
  EXPECT_EQ(number_error_text(NumberError::kNotANumber, std::string("a\0\x1b", 3)), "'a?" "?' is not a number");
}

TEST(Table, RejectsHostileNumbersNamingTheLine) {
  const std::string head = std::string(kHeader) + good_rows(5);
  auto with = [&](const std::string& h, const std::string& lat, const std::string& lon, const std::string& rho,
                  const std::string& t) { return head + "  0. " + h + " " + lat + " " + lon + " " + rho + " " + t + " 1.0\n"; };
  EXPECT_EQ(error_of(with("2.50", "18.44", "77.45", "0x1p-3", "200")), ":7: column Denkgm3: '0x1p-3' is not a number");
  EXPECT_EQ(error_of(with("2.50", "18.44", "77.45", "1e-400", "200")), ":7: column Denkgm3: '1e-400' is out of range");
  EXPECT_EQ(error_of(with("1e400", "18.44", "77.45", "1e-3", "200")), ":7: column HgtMOLA: '1e400' is out of range");
  EXPECT_EQ(error_of(with("2.50", "18.44", "77.45", "1e-3", "inf")), ":7: column Temp: 'inf' is not finite");
  // A NUL byte inside a value does not end it (strtod stopped there).
  EXPECT_EQ(error_of(with("2.50", "18.44", "77.45", std::string("1e-3\0" "99", 7), "200")),
            ":7: column Denkgm3: '1e-3?99' is not a number");
  EXPECT_EQ(error_of(with("1e300", "18.44", "77.45", "1e-3", "200")),
            ":7: column HgtMOLA: height 1e300 km is outside [-10, 10000] km");
  EXPECT_EQ(error_of(with("-11", "18.44", "77.45", "1e-3", "200")),
            ":7: column HgtMOLA: height -11 km is outside [-10, 10000] km");
  EXPECT_EQ(error_of(with("2.50", "18.44", "77.45", "1e300", "200")),
            ":7: column Denkgm3: density 1e300 kg/m^3 is above 100 kg/m^3: not an atmosphere a rocket flies through");
  EXPECT_EQ(error_of(with("2.50", "18.44", "77.45", "1e-3", "20000")), ":7: column Temp: temperature 20000 K is above 10000 K");
  EXPECT_EQ(error_of(with("2.50", "18.44", "1e300", "1e-3", "200")), ":7: column LonE: longitude out of [-360, 360]");
  // A 2 MB value is not echoed whole.
  const std::string err = error_of(with(std::string(2 << 20, '7'), "18.44", "77.45", "1e-3", "200"));
  EXPECT_EQ(err, ":7: line longer than 1 MB: not a table row");
  EXPECT_EQ(error_of(with("2.50", "18.44", "77.45", std::string(300, '9') + "x", "200")),
            ":7: column Denkgm3: '" + std::string(40, '9') + "...' is not a number");
  EXPECT_EQ(error_of("    Time  HgtMOLA LatPC   LonE    Denkgm3   Temp  Temp\n" + good_rows(5)), ":1: column Temp appears twice");
}

TEST(Fit, TablesTooShortToFitAreTableErrors) {
  // 4 to 11 rows: read, but no section of 12 rows (FitCriteria::min_points) fits.
  for (int n = 4; n <= 11; ++n) {
    const std::string p = temp_file(std::string(kHeader) + good_rows(n));
    const std::string err = fit_error_of(p);
    EXPECT_EQ(err, p + ", column at lat 18.4400, lon 77.4500: " + std::to_string(n) +
                       " rows; the temperature fit needs at least 12 (the fewest rows of a section)");
    std::remove(p.c_str());
  }
  // 12 rows of smooth data fit.
  const std::string p = temp_file(std::string(kHeader) + good_rows(12));
  EXPECT_EQ(fit_error_of(p), "(accepted)");
  std::remove(p.c_str());
}

TEST(Fit, AnOutlierRowIsAnErrorNamingItsLine) {
  auto lines = shipped_lines();
  // Outliers at several heights, in density and temperature: the message
  // names the row's own line and the curve.
  for (int line : {3, 4, 23, 150, 402}) {
    for (const char* what : {"density", "temperature"}) {
      auto l = lines;
      std::string& row = l[line - 1];
      const bool density = std::string(what) == "density";
      // Fields 5 and 6 of the row (Denkgm3, Temp) replaced in place.
      std::stringstream ss(row);
      std::vector<std::string> f;
      std::string x;
      while (ss >> x) f.push_back(x);
      if (density) f[4] = "1.000E-300"; else f[5] = std::to_string(std::stod(f[5]) + 60.0);
      row.clear();
      for (const auto& y : f) row += " " + y;
      row += "\n";
      const std::string p = temp_file(join(l));
      const std::string err = fit_error_of(p);
      const std::string want = p + ":" + std::to_string(line) + ": the " + (density ? "ln rho" : "temperature") +
                               " fit misses its criteria in section ";
      EXPECT_EQ(err.substr(0, want.size()), want) << err;
      EXPECT_NE(err.find("(this line): an outlier there"), std::string::npos) << err;
      std::remove(p.c_str());
    }
  }
}

TEST(Fit, TheShippedTableAtEverySecondRowMeetsTheCriteria) {
  // 1 km steps (Mars-GRAM DELHGT = 1), 201 rows: the greedy section search
  // alone ends in a section no extent of which meets the criteria; the
  // backtracking search finds a fit. Checked here at every row.
  const auto lines = shipped_lines();
  std::vector<std::string> every2{lines[0]};
  for (size_t i = 1; i < lines.size(); i += 2) every2.push_back(lines[i]);
  const std::string p = temp_file(join(every2));
  const Column c = read_table(p)[0];
  std::remove(p.c_str());
  ASSERT_EQ(c.height_km.size(), 201u);
  const FitOptions opt;
  const Profile prof = fit_profile(c, opt, kMu, kR, kRStar, kGamma);
  for (size_t i = 0; i < c.height_km.size(); ++i) {
    double t, rho;
    prof.eval(c.height_km[i] * 1e3, t, rho);
    EXPECT_LE(std::abs(t - c.temperature_K[i]), opt.temperature.max_deviation) << c.height_km[i];
    EXPECT_LE(std::abs(std::log(rho / c.density_kg_m3[i])), opt.ln_density.max_deviation) << c.height_km[i];
  }
}

TEST(Fit, CriteriaTighterThanTheTableAreAnError) {
  FitOptions tight;
  tight.temperature.max_deviation = 0.01;
  tight.temperature.max_std_dev = 0.001;
  const std::string err = fit_error_of(kTable, tight);
  EXPECT_EQ(err.rfind(kTable + ":", 0), 0u) << err;
  EXPECT_NE(err.find("the temperature fit misses its criteria in section 1 (0.00 - "), std::string::npos) << err;
  EXPECT_NE(err.find("(allowed 0.01)"), std::string::npos) << err;
}

// A folder with the shipped table and the namelist that wrote it.
struct GramFolder {
  std::string dir;
  GramFolder() {
    static int n = 0;
    dir = ::testing::TempDir() + "marsim_gram_" + std::to_string(::getpid()) + "_" + std::to_string(n++);
    std::filesystem::create_directories(dir);
    std::ofstream(dir + "/MarsGRAM_namelist.txt")
        << read_text(std::string(MARSIM_SOURCE_DIR) + "/data/mars-gram/MarsGRAM_namelist.txt");
  }
  ~GramFolder() { std::filesystem::remove_all(dir); }
  std::string table(const std::string& text) const {
    const std::string p = dir + "/MarsGRAMNominal.txt";
    std::ofstream(p) << text;
    return p;
  }
};

TEST(Table, ACutTableIsAnErrorWhenItsNamelistIsBeside) {
  const auto lines = shipped_lines();
  ASSERT_EQ(lines.size(), 402u);  // header + NPOS = 401 rows
  GramFolder g;
  // Whole: accepted.
  EXPECT_EQ(read_table(g.table(join(lines)))[0].height_km.size(), 401u);
  // Cut at line boundaries.
  for (size_t keep : {2u, 50u, 300u, 401u}) {
    const std::vector<std::string> cut(lines.begin(), lines.begin() + keep);
    const std::string p = g.table(join(cut));
    EXPECT_EQ(error_of_path(p), ":" + std::to_string(keep) + ": the table ends after " + std::to_string(keep - 1) +
                                    " rows (at " + km2(0.5 * (keep - 2)) + " km), but the namelist that wrote it (" +
                                    g.dir + "/MarsGRAM_namelist.txt:14) says NPOS = 401 rows: the table is cut");
  }
  // A row deleted in the middle: the next row is not at its height.
  {
    auto l = lines;
    l.erase(l.begin() + 99);  // line 100, 49.00 km
    EXPECT_EQ(error_of_path(g.table(join(l))),
              ":100: column HgtMOLA: height 49.50 km, but the namelist that wrote this table (" + g.dir +
                  "/MarsGRAM_namelist.txt:14: FHGT, DELHGT) puts row 99 at 49.00 km: a row deleted, repeated or out of place");
  }
  // A row more than NPOS (a copy of the last, moved up 0.5 km).
  {
    auto l = lines;
    std::string extra = l.back();
    ASSERT_NE(extra.find(" 200.00 "), std::string::npos);
    extra.replace(extra.find(" 200.00 "), 8, " 200.50 ");
    l.push_back(extra);
    EXPECT_EQ(error_of_path(g.table(join(l))), ":403: row 402 is beyond the NPOS = 401 rows of the namelist that wrote this table (" +
                                                   g.dir + "/MarsGRAM_namelist.txt:14)");
  }
  // A namelist that names another table says nothing about this one.
  {
    std::ofstream(g.dir + "/MarsGRAM_namelist.txt")
        << "$INPUT_M10\n  OUTFL = 'other.txt'\n  NPOS = 401\n $END\n";
    const std::vector<std::string> cut(lines.begin(), lines.begin() + 300);
    EXPECT_EQ(read_table(g.table(join(cut)))[0].height_km.size(), 299u);
  }
  // A namelist of this table with a count that is not one.
  {
    std::ofstream(g.dir + "/MarsGRAM_namelist.txt")
        << "$INPUT_M10\n  OUTFL = 'MarsGRAMNominal.txt'\n  NPOS = 4x1\n $END\n";
    try {
      read_table(g.table(join(lines)));
      FAIL() << "accepted";
    } catch (const TableError& e) {
      EXPECT_EQ(std::string(e.what()), g.dir + "/MarsGRAM_namelist.txt:3: NPOS: '4x1' is not a number (this namelist names " +
                                           g.dir + "/MarsGRAMNominal.txt as its OUTFL)");
    }
  }
}

TEST(Grid, ColumnsOfAGridCoverTheSameHeights) {
  // Two columns in one file, the second cut at a line boundary.
  std::string t = kHeader;
  for (int i = 0; i < 30; ++i) t += row(i, 1e-2 * std::exp(-0.1 * i), 200, 10.0);
  for (int i = 0; i < 20; ++i) t += row(i, 1e-2 * std::exp(-0.1 * i), 200, 20.0);
  const std::string p = temp_file(t);
  EXPECT_EQ(fit_error_of(p), p + ", column at lat 20.0000, lon 77.4500: heights 0.00 - 19.00 km, but the " + p +
                                 ", column at lat 10.0000, lon 77.4500 covers 0.00 - 29.00 km; every column of a grid covers "
                                 "the same heights (a table cut short?)");
  std::remove(p.c_str());
}

TEST(Spline, TooFewKnotsIsATableError) {
  const std::string p = temp_file(std::string(kHeader) + good_rows(5));
  const Column c = read_table(p)[0];
  // Stride 10 on 5 rows: knots at the first and the last row only.
  EXPECT_THROW(spline_profile(c, 10, kMu, kR, kRStar, kGamma), TableError);
  EXPECT_NO_THROW(spline_profile(c, 1, kMu, kR, kRStar, kGamma));
  std::remove(p.c_str());
}

}  // namespace
}  // namespace marsim::atmosphere
