// Density dispersions without a refit (docs/model.md, Density dispersions).
// A dispersion adds dy = k sigD/100 z(h) to every row's ln rho. The ln rho
// fit is linear least squares once its sections and degrees are fixed, so
// the fit of ln rho + dy at the nominal fit's sections and degrees is the
// nominal fit plus the same fit of dy: per section a small matrix
// (fit.h, section_operator) maps the section's rows of dy, and the value and
// slope the section below ends with, to the change of its coefficients.
// The maps are made once per column; a dispersion then costs the draw of z
// and a few matrix-vector products. Every dispersed section is checked
// against the nominal fit's criteria; a column where one misses them is
// fitted afresh, as the nominal one was (fit_profile), so every profile
// given meets them.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "atmosphere/dispersion.h"
#include "atmosphere/fit.h"
#include "atmosphere/grid.h"
#include "atmosphere/profile.h"
#include "atmosphere/table.h"

namespace marsim::atmosphere {

struct DispersedFit {
  Profile profile;
  FitReport report;
  bool refitted = false;  // a section at the nominal structure missed the criteria: fitted afresh
};

class DispersibleColumn {
 public:
  // The nominal fit's sections end where the search's criteria are just met
  // (the longest extent): a perturbation then pushes most of them over. The
  // sections the dispersions start from are those of a fit under the ln rho
  // criteria times `headroom` (the same search): shorter, so that the
  // dispersed fit meets the full criteria with room to spare.
  static constexpr double kHeadroom = 0.5;

  // Fits the column (fit_profile; its errors) and, when `dispersible`,
  // again with the headroom (a table that cannot meet the tighter criteria:
  // the nominal fit's sections), and makes the maps of the latter's ln rho
  // sections.
  DispersibleColumn(Column column, const GridOptions& options, bool dispersible = true,
                    double headroom = kHeadroom);

  const Column& column() const { return column_; }
  const Profile& nominal() const { return nominal_; }
  const FitReport& nominal_report() const { return report_; }
  // The fit the dispersions start from (the criteria times the headroom).
  const Profile& base() const { return base_; }
  const FitReport& base_report() const { return base_report_; }
  // False when the table cannot meet the criteria times the headroom: the
  // dispersions then start from the nominal fit's sections, and most of
  // them miss the criteria and are refitted (about 8 ms a case).
  bool headroom_met() const { return headroom_met_; }

  // The column with ln rho + delta (one value a row). Throws
  // std::logic_error when not made dispersible, std::invalid_argument for a
  // delta of another length; a refit's errors
  // as fit_profile's. `refit` false: never refitted (the report then says
  // by how much a section misses the criteria; for measurements).
  DispersedFit disperse(const std::vector<double>& delta_ln_rho, bool refit = true) const;

 private:
  Column column_;
  GridOptions options_;
  bool dispersible_ = false;
  bool headroom_met_ = true;
  std::vector<double> ln_rho_;
  Profile nominal_, base_;
  FitReport report_, base_report_;
  std::vector<SectionOperator> ops_;  // one a ln rho section of base_report_
  std::vector<int> fit_of_section_;   // the profile's section i has ln rho from ln rho section fit_of_section_[i]
};

// The columns of a grid, each dispersible, and the grids they give.
class DispersibleGrid {
 public:
  // Errors as Grid's and fit_profile's; `dispersible` false: only the
  // nominal grid (dispersed() then throws std::logic_error).
  DispersibleGrid(const std::vector<Column>& columns, const GridOptions& options, const std::string& source,
                  bool dispersible = true);

  const std::shared_ptr<Grid>& nominal() const { return nominal_; }
  // The grid under dispersion d (one z(h) for every column; d.scale 0: the
  // nominal grid). `refitted`, when given, counts the columns fitted afresh.
  std::shared_ptr<Grid> dispersed(const DensityDispersion& d, int* refitted = nullptr) const;

 private:
  std::vector<DispersibleColumn> columns_;
  std::vector<Column> nominal_columns_;
  std::string source_;
  std::shared_ptr<Grid> nominal_;
};

}  // namespace marsim::atmosphere
