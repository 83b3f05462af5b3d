// Piecewise-polynomial fits of a Mars-GRAM column (thesis 3.4.1): T(h) and
// ln rho(h), each continuous in value and first derivative at its section
// bounds, with as few sections as the accuracy criteria allow.
#pragma once

#include <string>
#include <vector>

#include "atmosphere/profile.h"
#include "atmosphere/table.h"

namespace marsim::atmosphere {

// The fits' heights are in km, their polynomials' variable in m.
inline constexpr double kMetresPerKm = 1e3;

struct FitCriteria {
  int max_degree = 8;            // thesis: 8 for temperature, 10 for ln rho
  double max_deviation = 1.0;    // largest |fit - table| allowed
  double max_std_dev = 0.1;      // standard deviation allowed (an order below)
  int min_points = 12;           // fewest table rows in a section
};

struct FitOptions {
  // Mars-GRAM gives its own density uncertainty (sigD) as about 2%: the
  // fit may deviate by 2% at most, 0.2% in standard deviation.
  FitCriteria temperature{8, 2.0, 0.2, 12};    // [K]
  FitCriteria ln_density{10, 0.02, 0.002, 12};  // [ln(kg/m^3)]
};

struct FitSection {
  double h_lo_km, h_hi_km;
  int degree;
  int points;
  double std_dev;
  double max_deviation;
  ScaledPoly poly;  // in metres
};

struct FitReport {
  std::vector<FitSection> temperature;
  std::vector<FitSection> ln_density;
  double max_rel_density_error = 0;   // max |rho_fit/rho_table - 1| over the rows
  double max_temperature_error_K = 0; // max |T_fit - T_table|
};

// Fits one curve y(h) (h in km, ascending) with C1 continuity between sections.
// Throws TableError for fewer rows than a section needs (criteria.min_points),
// non-finite values or heights not strictly increasing, and for a section
// whose fit misses the criteria (naming the section, its heights and the
// worst row): every section returned meets them. Throws
// std::invalid_argument for criteria that cannot be met by construction.
std::vector<FitSection> fit_curve(const std::vector<double>& h_km, const std::vector<double>& y,
                                  const FitCriteria& criteria);

// The linear map of one section's least-squares fit, fit_curve's at fixed
// rows [i0, i1] and degree: the monomial coefficients in s of the section's
// polynomial (ScaledPoly::c, on mid_m, half_m as fit_curve's) are k times
// [y_i0 .. y_i1, y_a, dy_dkm_a]; the last two, the value and the slope per
// km imposed at h_km[i0], only when pinned (every section above the first).
// Linear in y: the fit of y + dy is the fit of y plus k dy (pins included).
// Throws std::invalid_argument for rows out of range or too few for degree.
struct SectionOperator {
  int i0 = 0, i1 = 0, degree = 0;
  bool pinned = false;
  double mid_m = 0, half_m = 0;
  int inputs = 0;         // the rows, and 2 more when pinned
  std::vector<double> k;  // (degree + 1) x inputs, row-major
};
SectionOperator section_operator(const std::vector<double>& h_km, int i0, int i1, int degree, bool pinned);

// Fits a column and builds the profile integrators use. Errors as fit_curve,
// naming the column's file and the line of the worst row.
Profile fit_profile(const Column& column, const FitOptions& options, double mu_m3_s2,
                    double radius_m, double gas_constant_J_kgK, double gamma,
                    FitReport* report = nullptr);

// The report's two largest errors over the rows: |rho_fit / rho - 1| and
// |T_fit - T|, at a bound the section above.
void measure_fit_errors(const std::vector<double>& h_km, const std::vector<double>& temperature_K,
                        const std::vector<double>& density_kg_m3, const Profile& p, FitReport& report);

}  // namespace marsim::atmosphere
