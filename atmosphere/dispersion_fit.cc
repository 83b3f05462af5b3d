#include "atmosphere/dispersion_fit.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace marsim::atmosphere {
namespace {

// The change of one section's coefficients: op.k times the section's rows
// of delta and (pinned) the change of the value and slope per km imposed.
std::vector<double> project(const SectionOperator& op, const std::vector<double>& delta, double dy_a,
                            double d_slope_km) {
  std::vector<double> dc(op.degree + 1, 0.0);
  const int rows = op.i1 - op.i0 + 1;
  for (int k = 0; k <= op.degree; ++k) {
    const double* row = &op.k[static_cast<size_t>(k) * op.inputs];
    double sum = 0.0;
    for (int r = 0; r < rows; ++r) sum += row[r] * delta[op.i0 + r];
    if (op.pinned) sum += row[rows] * dy_a + row[rows + 1] * d_slope_km;
    dc[k] = sum;
  }
  return dc;
}

// The standard deviation and largest |p - y| over the section's rows.
void residuals(const ScaledPoly& p, const std::vector<double>& h_km, const std::vector<double>& y,
               FitSection& s, int i0, int i1) {
  double ss = 0, mx = 0;
  for (int r = i0; r <= i1; ++r) {
    const double d = p.eval(h_km[r] * kMetresPerKm) - y[r];
    ss += d * d;
    mx = std::max(mx, std::abs(d));
  }
  s.std_dev = std::sqrt(ss / (i1 - i0 + 1));
  s.max_deviation = mx;
}

}  // namespace

DispersibleColumn::DispersibleColumn(Column column, const GridOptions& options, bool dispersible, double headroom)
    : column_(std::move(column)), options_(options), dispersible_(dispersible) {
  if (!(headroom > 0 && headroom <= 1)) throw std::invalid_argument("DispersibleColumn: headroom must be in (0, 1]");
  nominal_ = fit_profile(column_, options_.fit, options_.mu_m3_s2, options_.radius_m, options_.gas_constant_J_kgK,
                         options_.gamma, &report_);
  if (!dispersible_) return;
  base_ = nominal_;
  base_report_ = report_;
  if (headroom < 1) {
    FitOptions tight = options_.fit;
    tight.ln_density.max_deviation *= headroom;
    tight.ln_density.max_std_dev *= headroom;
    try {
      base_ = fit_profile(column_, tight, options_.mu_m3_s2, options_.radius_m, options_.gas_constant_J_kgK,
                          options_.gamma, &base_report_);
    } catch (const TableError&) {
      // The nominal fit's sections: dispersions refit where they miss.
      headroom_met_ = false;
    }
  }
  ln_rho_.resize(column_.density_kg_m3.size());
  for (size_t i = 0; i < ln_rho_.size(); ++i) ln_rho_[i] = std::log(column_.density_kg_m3[i]);
  // The sections' rows: each section begins at a row (its lower bound is
  // that row's height) and the next begins where it ends.
  const auto& h = column_.height_km;
  for (size_t j = 0; j < base_report_.ln_density.size(); ++j) {
    const FitSection& s = base_report_.ln_density[j];
    const int i0 = static_cast<int>(std::lower_bound(h.begin(), h.end(), s.h_lo_km) - h.begin());
    const int i1 = i0 + s.points - 1;
    if (i1 >= static_cast<int>(h.size()) || h[i0] != s.h_lo_km || h[i1] != s.h_hi_km)
      throw std::logic_error("DispersibleColumn: a fitted section does not begin and end at rows");
    ops_.push_back(section_operator(h, i0, i1, s.degree, j > 0));
  }
  // Each profile section's ln rho is a copy of one fitted section's.
  for (const Section& sec : base_.sections) {
    int found = -1;
    for (size_t j = 0; j < base_report_.ln_density.size(); ++j) {
      const ScaledPoly& p = base_report_.ln_density[j].poly;
      if (p.mid_m == sec.ln_density.mid_m && p.half_m == sec.ln_density.half_m && p.c == sec.ln_density.c)
        found = static_cast<int>(j);
    }
    if (found < 0) throw std::logic_error("DispersibleColumn: a profile section's ln rho is no fitted section's");
    fit_of_section_.push_back(found);
  }
}

DispersedFit DispersibleColumn::disperse(const std::vector<double>& delta, bool refit) const {
  if (!dispersible_) throw std::logic_error("DispersibleColumn::disperse: not made dispersible");
  if (delta.size() != ln_rho_.size())
    throw std::invalid_argument("DispersibleColumn::disperse: " + std::to_string(delta.size()) +
                                " perturbations for " + std::to_string(ln_rho_.size()) + " rows");
  std::vector<double> y(ln_rho_.size());
  for (size_t i = 0; i < y.size(); ++i) y[i] = ln_rho_[i] + delta[i];
  DispersedFit out;
  out.report = base_report_;
  std::vector<std::vector<double>> dcoef(ops_.size());
  const FitCriteria& cr = options_.fit.ln_density;
  double dy_a = 0, d_slope_km = 0;  // the perturbation's fit at the top of the section below
  bool meets = true;
  for (size_t j = 0; j < ops_.size() && (meets || !refit); ++j) {
    const SectionOperator& op = ops_[j];
    dcoef[j] = project(op, delta, dy_a, d_slope_km);
    const ScaledPoly dp{op.mid_m, op.half_m, dcoef[j]};
    const double top_m = column_.height_km[op.i1] * kMetresPerKm;
    dy_a = dp.eval(top_m);
    d_slope_km = dp.derivative(top_m) * kMetresPerKm;
    FitSection& s = out.report.ln_density[j];
    for (size_t k = 0; k < dcoef[j].size(); ++k) s.poly.c[k] += dcoef[j][k];
    residuals(s.poly, column_.height_km, y, s, op.i0, op.i1);
    meets = meets && s.max_deviation <= cr.max_deviation && s.std_dev <= cr.max_std_dev;
  }
  std::vector<double> rho(y.size());
  for (size_t i = 0; i < y.size(); ++i) rho[i] = column_.density_kg_m3[i] * std::exp(delta[i]);
  if (!meets && refit) {
    // Another structure may meet them: the search of the nominal fit.
    Column c = column_;
    c.density_kg_m3 = rho;
    out.profile = fit_profile(c, options_.fit, options_.mu_m3_s2, options_.radius_m, options_.gas_constant_J_kgK,
                              options_.gamma, &out.report);
    out.refitted = true;
    return out;
  }
  out.profile = base_;
  for (size_t i = 0; i < out.profile.sections.size(); ++i)
    out.profile.sections[i].ln_density.c = out.report.ln_density[fit_of_section_[i]].poly.c;
  out.profile.finalize();
  measure_fit_errors(column_.height_km, column_.temperature_K, rho, out.profile, out.report);
  return out;
}

DispersibleGrid::DispersibleGrid(const std::vector<Column>& columns, const GridOptions& options,
                                 const std::string& source, bool dispersible)
    : nominal_columns_(columns), source_(source) {
  for (const Column& c : columns) columns_.emplace_back(c, options, dispersible);
  nominal_ = std::make_shared<Grid>(
      nominal_columns_,
      [this](size_t i) { return Grid::FittedColumn{columns_[i].nominal(), columns_[i].nominal_report()}; },
      source_);
}

std::shared_ptr<Grid> DispersibleGrid::dispersed(const DensityDispersion& d, int* refitted) const {
  if (d.scale == 0.0) return nominal_;
  std::vector<DispersedFit> fits;
  for (const DispersibleColumn& c : columns_) fits.push_back(c.disperse(density_perturbation(c.column(), d)));
  if (refitted)
    *refitted = static_cast<int>(std::count_if(fits.begin(), fits.end(), [](const auto& f) { return f.refitted; }));
  return std::make_shared<Grid>(
      nominal_columns_,
      [&fits](size_t i) { return Grid::FittedColumn{std::move(fits[i].profile), std::move(fits[i].report)}; },
      source_);
}

}  // namespace marsim::atmosphere
