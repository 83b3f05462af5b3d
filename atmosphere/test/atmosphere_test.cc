// The atmosphere library: table readers and their rejections, the fits of
// the shipped Mars-GRAM table, the hydrostatic extension, grid blending.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <unistd.h>

#include "atmosphere/fit.h"
#include "atmosphere/grid.h"
#include "atmosphere/table.h"

namespace marsim::atmosphere {
namespace {

const std::string kTable = std::string(MARSIM_SOURCE_DIR) + "/data/mars-gram/MarsGRAMNominal.txt";
constexpr double kMu = 4.282837e13, kR = 3396.0e3, kRStar = 8.3144598 / 0.04334, kGamma = 1.35;

std::string temp_file(const std::string& text, const char* ext = ".txt") {
  static int n = 0;
  const std::string path = ::testing::TempDir() + "marsim_table_" + std::to_string(::getpid()) +
                           "_" + std::to_string(n++) + ext;
  std::ofstream(path) << text;
  return path;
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
  EXPECT_EQ(error_of(kHeader), ": no data rows after the header");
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

}  // namespace
}  // namespace marsim::atmosphere
