// Density dispersions: the Gaussian process has the statistics it claims
// (mean 0, variance 1, the squared-exponential correlation), draws are
// reproducible by seed, and a dispersed Mars-GRAM table still fits.
#include "atmosphere/dispersion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "atmosphere/fit.h"

namespace marsim::atmosphere {
namespace {

const std::string kTable = std::string(MARSIM_SOURCE_DIR) + "/data/mars-gram/MarsGRAMNominal.txt";

std::vector<double> heights(double top_km, double step_km) {
  std::vector<double> h;
  for (double x = 0; x <= top_km + 1e-9; x += step_km) h.push_back(x);
  return h;
}

// Over 4000 draws: sample mean within 4 standard errors of 0, variance
// within 8 % of 1, and the correlation at lags 0.5 L, L, 2 L within 0.05
// of exp(-lag^2 / (2 L^2)).
TEST(Dispersion, GaussianProcessHasUnitVarianceAndSquaredExponentialCorrelation) {
  const double l_km = 10.0;
  const std::vector<double> h = heights(60, 1.0);
  const int n = 4000;
  const int i0 = 10;  // 10 km
  const int lags[] = {5, 10, 20};
  double sum = 0, sum2 = 0, cross[3] = {0, 0, 0};
  for (int k = 0; k < n; ++k) {
    const auto z = correlated_normal(h, l_km, 1000 + k);
    sum += z[i0];
    sum2 += z[i0] * z[i0];
    for (int j = 0; j < 3; ++j) cross[j] += z[i0] * z[i0 + lags[j]];
  }
  EXPECT_LT(std::abs(sum / n), 4 / std::sqrt(n));
  EXPECT_NEAR(sum2 / n, 1.0, 0.08);
  for (int j = 0; j < 3; ++j) {
    const double lag = lags[j] * 1.0;
    EXPECT_NEAR(cross[j] / n, std::exp(-0.5 * lag * lag / (l_km * l_km)), 0.05) << "lag " << lag << " km";
  }
}

TEST(Dispersion, TheSameSeedGivesTheSameDrawAndAnotherSeedAnother) {
  const std::vector<double> h = heights(20, 0.5);
  EXPECT_EQ(correlated_normal(h, 10, 7), correlated_normal(h, 10, 7));
  EXPECT_NE(correlated_normal(h, 10, 7), correlated_normal(h, 10, 8));
}

// Only the resolved eigenpairs are used: fewer than the rows for a smooth
// process on a fine grid, all of them for an uncorrelated one (L far below
// the spacing: C = I, every eigenvalue 1).
TEST(Dispersion, TheDrawUsesTheResolvedEigenpairs) {
  const std::vector<double> h = heights(200, 0.5);
  const int kept = correlation_terms(h, 10.0);
  std::printf("dispersion: %d of %zu eigenpairs kept (0.5 km rows to 200 km, L = 10 km)\n", kept, h.size());
  EXPECT_LT(kept, static_cast<int>(h.size()) / 2);
  EXPECT_GT(kept, 20);  // at least the ~ 200 km / 10 km independent wavelengths
  EXPECT_EQ(correlation_terms(heights(20, 1.0), 0.1), 21);
}

// The shipped table's density at scale 1: ln(rho'/rho) is sigD/100 times
// the draw, and 20 dispersed tables fit under the nominal criteria.
TEST(Dispersion, DispersedTablesKeepTheirShapeAndFit) {
  const Column nominal = read_table(kTable).front();
  ASSERT_EQ(nominal.density_sigma_pct.size(), nominal.height_km.size());
  EXPECT_DOUBLE_EQ(nominal.density_sigma_pct.front(), 2.0);  // the first row's sigD
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    SCOPED_TRACE(seed);
    Column c = nominal;
    disperse_density(c, {1.0, 10.0, seed});
    const auto z = correlated_normal(c.height_km, 10.0, seed);
    for (size_t i = 0; i < c.height_km.size(); i += 50)
      EXPECT_NEAR(std::log(c.density_kg_m3[i] / nominal.density_kg_m3[i]), nominal.density_sigma_pct[i] * 1e-2 * z[i],
                  1e-12);
    EXPECT_NO_THROW(fit_profile(c, FitOptions{}, 4.2828e13, 3396.0e3, 191.8, 1.3));
  }
}

TEST(Dispersion, ATableWithoutSigmaCannotBeDispersed) {
  Column c = read_table(kTable).front();
  c.density_sigma_pct.clear();
  EXPECT_THROW(disperse_density(c, {1.0, 10.0, 1}), TableError);
  EXPECT_NO_THROW(disperse_density(c, {0.0, 10.0, 1}));  // off: nothing to do
  c = read_table(kTable).front();
  EXPECT_THROW(disperse_density(c, {-1.0, 10.0, 1}), TableError);
  EXPECT_THROW(disperse_density(c, {1.0, 0.0, 1}), TableError);
}

}  // namespace
}  // namespace marsim::atmosphere
