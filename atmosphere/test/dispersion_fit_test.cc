// Density dispersions without a refit (atmosphere/dispersion_fit.h): the
// section maps against an independent least-squares solve, a perturbation
// in the fit's own polynomial space returned exactly, dispersed profiles
// within the fit's criteria at the rows, and draws reproducible by seed.
#include "atmosphere/dispersion_fit.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "atmosphere/dispersion.h"
#include "atmosphere/fit.h"

namespace marsim::atmosphere {
namespace {

const std::string kTable = std::string(MARSIM_SOURCE_DIR) + "/data/mars-gram/MarsGRAMNominal.txt";

const DispersibleColumn& shipped() {
  static const DispersibleColumn c(read_table(kTable).front(), GridOptions{});
  return c;
}

// The map of a section against a solve written here in monomials of
// t = (h - h0) / (h1 - h0) in [0, 1], the pin by elimination (p = y_a +
// slope (h - h0) + (h - h0)^2 q), solved by SVD: a different basis, a
// different variable and a different solver. Compared as values at the rows.
TEST(DispersionFit, SectionMapsAgreeWithAnIndependentLeastSquaresSolve) {
  std::vector<double> h;
  for (int i = 0; i <= 40; ++i) h.push_back(10.0 + 0.5 * i);
  std::vector<double> y(h.size());
  for (size_t i = 0; i < h.size(); ++i) y[i] = std::sin(0.3 * h[i]) + 0.01 * h[i] * h[i] / 20;
  const int i0 = 5, i1 = 36, degree = 6;
  const double y_a = 0.4, slope_km = -0.2;
  for (bool pinned : {false, true}) {
    SCOPED_TRACE(pinned);
    const SectionOperator op = section_operator(h, i0, i1, degree, pinned);
    std::vector<double> in(y.begin() + i0, y.begin() + i1 + 1);
    if (pinned) in.insert(in.end(), {y_a, slope_km});
    ScaledPoly p{op.mid_m, op.half_m, std::vector<double>(degree + 1, 0.0)};
    for (int k = 0; k <= degree; ++k)
      for (int c = 0; c < op.inputs; ++c) p.c[k] += op.k[static_cast<size_t>(k) * op.inputs + c] * in[c];
    const int rows = i1 - i0 + 1, free = pinned ? degree - 1 : degree + 1;
    const double width = h[i1] - h[i0];
    Eigen::MatrixXd a(rows, free);
    Eigen::VectorXd b(rows);
    for (int r = 0; r < rows; ++r) {
      const double t = (h[i0 + r] - h[i0]) / width, dh = h[i0 + r] - h[i0];
      for (int j = 0; j < free; ++j) a(r, j) = pinned ? dh * dh * std::pow(t, j) : std::pow(t, j);
      b(r) = pinned ? y[i0 + r] - y_a - slope_km * dh : y[i0 + r];
    }
    const Eigen::VectorXd x = a.jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(b);
    for (int r = 0; r < rows; ++r) {
      const double t = (h[i0 + r] - h[i0]) / width, dh = h[i0 + r] - h[i0];
      double q = 0;
      for (int j = free - 1; j >= 0; --j) q = q * t + x(j);
      const double ref = pinned ? y_a + slope_km * dh + dh * dh * q : q;
      EXPECT_NEAR(p.eval(h[i0 + r] * 1e3), ref, 1e-10) << "row " << i0 + r;
    }
    if (pinned) {
      EXPECT_NEAR(p.eval(h[i0] * 1e3), y_a, 1e-12);
      EXPECT_NEAR(p.derivative(h[i0] * 1e3) * 1e3, slope_km, 1e-10);
    }
  }
}

// A perturbation that each section's polynomial space holds, continuous in
// value and slope (one cubic over the whole column), comes back exactly: the
// dispersed coefficients fit ln rho + delta as the nominal fit fits ln rho.
TEST(DispersionFit, APerturbationInTheFitsSpaceComesBackExactly) {
  const DispersibleColumn& c = shipped();
  const auto& h = c.column().height_km;
  std::vector<double> delta(h.size());
  for (size_t i = 0; i < h.size(); ++i) {
    const double x = h[i] / 100;
    delta[i] = 0.05 - 0.1 * x + 0.07 * x * x - 0.02 * x * x * x;
  }
  const DispersedFit d = c.disperse(delta);
  ASSERT_FALSE(d.refitted);
  for (size_t j = 0; j < d.report.ln_density.size(); ++j) {
    ASSERT_GE(c.base_report().ln_density[j].degree, 3);
    const ScaledPoly& nom = c.base_report().ln_density[j].poly;
    const ScaledPoly& dis = d.report.ln_density[j].poly;
    for (size_t i = 0; i < h.size(); ++i) {
      if (h[i] < c.base_report().ln_density[j].h_lo_km || h[i] > c.base_report().ln_density[j].h_hi_km)
        continue;
      EXPECT_NEAR(dis.eval(h[i] * 1e3) - nom.eval(h[i] * 1e3), delta[i], 1e-11) << "section " << j << ", " << h[i];
    }
  }
}

// 200 draws at k = 1 and 20 at k = 3 of the shipped table: every profile
// given meets the ln rho criteria at every row (|fit - (ln rho + delta)|
// <= 0.02, and the standard deviation per section <= 0.002 in the report),
// and the density error of the report is that of the profile.
TEST(DispersionFit, DispersedProfilesMeetTheFitCriteriaAtTheRows) {
  const DispersibleColumn& c = shipped();
  const auto& col = c.column();
  const FitCriteria cr = FitOptions{}.ln_density;
  int refits[2] = {0, 0};
  for (double k : {1.0, 3.0})
    for (std::uint64_t seed = 1; seed <= (k == 1.0 ? 200u : 20u); ++seed) {
      SCOPED_TRACE(seed);
      const std::vector<double> delta = density_perturbation(col, {k, 10.0, seed});
      const DispersedFit d = c.disperse(delta);
      refits[k == 3.0] += d.refitted;
      double worst_ln = 0;
      for (size_t i = 0; i < col.height_km.size(); ++i) {
        double t, rho;
        d.profile.eval(col.height_km[i] * 1e3, t, rho);
        worst_ln = std::max(worst_ln, std::abs(std::log(rho) - (std::log(col.density_kg_m3[i]) + delta[i])));
      }
      EXPECT_LE(worst_ln, cr.max_deviation * (1 + 1e-9));
      for (const FitSection& s : d.report.ln_density) EXPECT_LE(s.std_dev, cr.max_std_dev);
      double worst_rel = 0;
      for (size_t i = 0; i < col.height_km.size(); ++i) {
        double t, rho;
        d.profile.eval(col.height_km[i] * 1e3, t, rho);
        worst_rel = std::max(worst_rel, std::abs(rho / (col.density_kg_m3[i] * std::exp(delta[i])) - 1));
      }
      EXPECT_DOUBLE_EQ(d.report.max_rel_density_error, worst_rel);
    }
  std::printf("dispersion_fit: refitted %d of 200 columns at k = 1, %d of 20 at k = 3\n", refits[0], refits[1]);
  // The refit path is among what the criteria above were checked on.
  EXPECT_GT(refits[1], 0) << "no k = 3 draw was refitted: the refit path went unchecked";
}

// A headroom the table cannot meet: the dispersions start from the nominal
// fit's sections (said by headroom_met), and a draw that misses the
// criteria there is refitted, within them at every row.
TEST(DispersionFit, AHeadroomTheTableCannotMeetFallsBackToTheNominalSections) {
  const DispersibleColumn c(read_table(kTable).front(), GridOptions{}, true, 1e-6);
  EXPECT_TRUE(shipped().headroom_met());
  ASSERT_FALSE(c.headroom_met());
  ASSERT_EQ(c.base_report().ln_density.size(), c.nominal_report().ln_density.size());
  for (size_t j = 0; j < c.base_report().ln_density.size(); ++j)
    EXPECT_EQ(c.base_report().ln_density[j].poly.c, c.nominal_report().ln_density[j].poly.c) << "section " << j;
  const auto& col = c.column();
  int refits = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const std::vector<double> delta = density_perturbation(col, {1.0, 10.0, seed});
    const DispersedFit d = c.disperse(delta);
    refits += d.refitted;
    for (size_t i = 0; i < col.height_km.size(); ++i) {
      double t, rho;
      d.profile.eval(col.height_km[i] * 1e3, t, rho);
      EXPECT_LE(std::abs(std::log(rho) - (std::log(col.density_kg_m3[i]) + delta[i])),
                FitOptions{}.ln_density.max_deviation * (1 + 1e-9)) << "seed " << seed << ", row " << i;
    }
  }
  std::printf("dispersion_fit: from the nominal sections, %d of 10 draws at k = 1 refitted\n", refits);
  EXPECT_GT(refits, 0);
}

// Against today's refit (the dispersed table fitted afresh by the nominal
// search, fit_profile): over 100 draws at k = 1, both fits of the dispersed
// rows meet the criteria, and they differ from each other at the rows by no
// more than the two allowances. Prints the figures docs/model.md quotes.
TEST(DispersionFit, AgainstARefitBothMeetTheCriteria) {
  const DispersibleColumn& c = shipped();
  const Column& col = c.column();
  const FitCriteria cr = FitOptions{}.ln_density;
  double new_worst = 0, old_worst = 0, apart = 0, new_sd = 0, old_sd = 0;
  size_t old_sections_min = 1000, old_sections_max = 0;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    const std::vector<double> delta = density_perturbation(col, {1.0, 10.0, seed});
    const DispersedFit d = c.disperse(delta);
    Column dispersed = col;
    disperse_density(dispersed, {1.0, 10.0, seed});
    FitReport old_report;
    const Profile old = fit_profile(dispersed, FitOptions{}, 4.2828e13, 3396.0e3, 191.8, 1.3, &old_report);
    old_sections_min = std::min(old_sections_min, old_report.ln_density.size());
    old_sections_max = std::max(old_sections_max, old_report.ln_density.size());
    for (const FitSection& s : d.report.ln_density) new_sd = std::max(new_sd, s.std_dev);
    for (const FitSection& s : old_report.ln_density) old_sd = std::max(old_sd, s.std_dev);
    for (size_t i = 0; i < col.height_km.size(); ++i) {
      const double y = std::log(col.density_kg_m3[i]) + delta[i], h_m = col.height_km[i] * 1e3;
      double t, rho_new, rho_old;
      d.profile.eval(h_m, t, rho_new);
      old.eval(h_m, t, rho_old);
      new_worst = std::max(new_worst, std::abs(std::log(rho_new) - y));
      old_worst = std::max(old_worst, std::abs(std::log(rho_old) - y));
      apart = std::max(apart, std::abs(std::log(rho_new) - std::log(rho_old)));
    }
  }
  EXPECT_LE(new_worst, cr.max_deviation);
  EXPECT_LE(old_worst, cr.max_deviation);
  EXPECT_LE(new_sd, cr.max_std_dev);
  EXPECT_LE(apart, 2 * cr.max_deviation);
  std::printf("dispersion_fit vs refit, 100 draws at k = 1: max |ln rho error| at the rows %.4g (maps, %zu sections) "
              "against %.4g (refit, %zu-%zu sections); worst section sd %.4g against %.4g; max |difference| %.4g\n",
              new_worst, c.base_report().ln_density.size(), old_worst, old_sections_min, old_sections_max, new_sd,
              old_sd, apart);
}

// The same seed gives the same grid to the bit; another seed another.
TEST(DispersionFit, TheSameSeedGivesTheSameAtmosphereAndAnotherSeedAnother) {
  const std::vector<Column> cols = read_table(kTable);
  const DispersibleGrid g(cols, GridOptions{}, kTable);
  const auto a = g.dispersed({1.0, 10.0, 42}), b = g.dispersed({1.0, 10.0, 42}), c = g.dispersed({1.0, 10.0, 43});
  ASSERT_NE(a, b);
  const Profile& pa = a->column(0, 0);
  const Profile& pb = b->column(0, 0);
  const Profile& pc = c->column(0, 0);
  ASSERT_EQ(pa.sections.size(), pb.sections.size());
  bool differs = false;
  for (size_t i = 0; i < pa.sections.size(); ++i) {
    EXPECT_EQ(pa.sections[i].ln_density.c, pb.sections[i].ln_density.c);
    EXPECT_EQ(pa.sections[i].temperature_K.c, pb.sections[i].temperature_K.c);
    differs = differs || i >= pc.sections.size() || pa.sections[i].ln_density.c != pc.sections[i].ln_density.c;
  }
  EXPECT_TRUE(differs);
  EXPECT_EQ(g.dispersed({0.0, 10.0, 42}), g.nominal());  // k = 0: the nominal grid itself
}

TEST(DispersionFit, APerturbationOfAnotherLengthIsAnError) {
  EXPECT_THROW(shipped().disperse(std::vector<double>(3, 0.0)), std::invalid_argument);
}

}  // namespace
}  // namespace marsim::atmosphere
