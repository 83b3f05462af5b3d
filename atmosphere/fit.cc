#include "atmosphere/fit.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace marsim::atmosphere {
namespace {

// Units: the table and the fit's section search are in kilometres (h_km,
// slopes per km); the polynomials the profile holds are in metres (mid_m,
// half_m, evaluated at h_m). These two are the only conversions.
constexpr double kMetresPerKm = 1e3;
double m_of_km(double h_km) { return h_km * kMetresPerKm; }
double per_km_of_per_m(double slope_per_m) { return slope_per_m * kMetresPerKm; }

// Legendre polynomials P_0..P_n at s.
void legendre(double s, int n, double* p) {
  p[0] = 1.0;
  if (n >= 1) p[1] = s;
  for (int k = 1; k < n; ++k) p[k + 1] = ((2 * k + 1) * s * p[k] - k * p[k - 1]) / (k + 1);
}

// Monomial coefficients (in s) of P_0..P_n: m[k][j] is the s^j coefficient of P_k.
std::vector<std::vector<double>> legendre_monomials(int n) {
  std::vector<std::vector<double>> m(n + 1, std::vector<double>(n + 1, 0.0));
  m[0][0] = 1.0;
  if (n >= 1) m[1][1] = 1.0;
  for (int k = 1; k < n; ++k)
    for (int j = 0; j <= n; ++j) {
      double v = -k * m[k - 1][j];
      if (j > 0) v += (2 * k + 1) * m[k][j - 1];
      m[k + 1][j] = v / (k + 1);
    }
  return m;
}

struct Candidate {
  ScaledPoly poly;
  double std_dev = HUGE_VAL;
  double max_dev = HUGE_VAL;
};

// Least-squares fit of degree n on rows [i0, i1] (inclusive). With `pinned`,
// value y_a and slope dy_dkm_a (per km) at h_km[i0] are imposed: p(s) = y_a +
// d_a (s + 1) + (s + 1)^2 q(s), q in Legendre polynomials, so the fit is
// C1-continuous with the section below by construction. The scaled altitude
// s is the same in km and m; the polynomial returned is in metres.
Candidate fit_section(const std::vector<double>& h_km, const std::vector<double>& y, int i0, int i1,
                      int n, bool pinned, double y_a, double dy_dkm_a) {
  const double lo_km = h_km[i0], hi_km = h_km[i1];
  const double mid_km = 0.5 * (lo_km + hi_km), half_km = 0.5 * (hi_km - lo_km);
  const int rows = i1 - i0 + 1;
  const int cols = pinned ? n - 1 : n + 1;  // q has degree n - 2
  Candidate c;
  if (cols < 1 || rows <= cols) return c;
  Eigen::MatrixXd a(rows, cols);
  Eigen::VectorXd b(rows);
  std::vector<double> p(n + 1);
  const double d_a = dy_dkm_a * half_km;  // slope per unit s
  for (int r = 0; r < rows; ++r) {
    const double s = (h_km[i0 + r] - mid_km) / half_km;
    legendre(s, n, p.data());
    const double w = pinned ? (s + 1) * (s + 1) : 1.0;
    for (int j = 0; j < cols; ++j) a(r, j) = w * p[j];
    b(r) = pinned ? y[i0 + r] - y_a - d_a * (s + 1) : y[i0 + r];
  }
  const Eigen::VectorXd x = a.householderQr().solve(b);
  // Monomial coefficients in s.
  const auto m = legendre_monomials(n);
  std::vector<double> coef(n + 1, 0.0);
  if (pinned) {
    std::vector<double> q(n + 1, 0.0);  // q(s) monomials, degree n-2
    for (int j = 0; j < cols; ++j)
      for (int k = 0; k <= j; ++k) q[k] += x(j) * m[j][k];
    // (s + 1)^2 q(s) = (s^2 + 2 s + 1) q(s)
    for (int k = 0; k + 2 <= n; ++k) {
      coef[k] += q[k];
      coef[k + 1] += 2 * q[k];
      coef[k + 2] += q[k];
    }
    coef[0] += y_a + d_a;
    coef[1] += d_a;
  } else {
    for (int j = 0; j < cols; ++j)
      for (int k = 0; k <= j; ++k) coef[k] += x(j) * m[j][k];
  }
  c.poly.mid_m = m_of_km(mid_km);
  c.poly.half_m = m_of_km(half_km);
  c.poly.c = coef;
  double ss = 0, mx = 0;
  for (int r = 0; r < rows; ++r) {
    const double d = c.poly.eval(m_of_km(h_km[i0 + r])) - y[i0 + r];
    ss += d * d;
    mx = std::max(mx, std::abs(d));
  }
  c.std_dev = std::sqrt(ss / rows);
  c.max_dev = mx;
  return c;
}

bool meets(const Candidate& c, const FitCriteria& cr) {
  return c.max_dev <= cr.max_deviation && c.std_dev <= cr.max_std_dev;
}

}  // namespace

std::vector<FitSection> fit_curve(const std::vector<double>& h_km, const std::vector<double>& y,
                                  const FitCriteria& cr) {
  const int n = static_cast<int>(h_km.size());
  if (n < cr.min_points) throw std::invalid_argument("fit: fewer rows than a section needs");
  std::vector<FitSection> out;
  int i0 = 0;
  bool pinned = false;
  double y_a = 0, dy_dkm_a = 0;  // value and slope per km imposed at h_km[i0]
  while (i0 < n - 1) {
    // Extend the section row by row while the highest degree meets the criteria.
    int best_end = -1;
    Candidate best;
    for (int i1 = std::min(n - 1, i0 + cr.min_points - 1); i1 < n; ++i1) {
      Candidate c = fit_section(h_km, y, i0, i1, cr.max_degree, pinned, y_a, dy_dkm_a);
      if (!meets(c, cr)) break;
      best_end = i1;
      best = c;
    }
    if (best_end < 0) {
      // Not even the shortest section meets the criteria: take it anyway,
      // at the highest degree, and let the report show its deviation.
      best_end = std::min(n - 1, i0 + cr.min_points - 1);
      best = fit_section(h_km, y, i0, best_end, cr.max_degree, pinned, y_a, dy_dkm_a);
      if (best.poly.c.empty())
        throw std::invalid_argument("fit: section too short for degree " + std::to_string(cr.max_degree));
    }
    // A short tail is merged into this section rather than left too short.
    if (best_end < n - 1 && n - 1 - best_end < cr.min_points) {
      Candidate c = fit_section(h_km, y, i0, n - 1, cr.max_degree, pinned, y_a, dy_dkm_a);
      if (!c.poly.c.empty()) { best = c; best_end = n - 1; }
    }
    // The lowest degree that still meets the criteria on this extent.
    int degree = cr.max_degree;
    for (int d = (pinned ? 2 : 1); d < cr.max_degree; ++d) {
      Candidate c = fit_section(h_km, y, i0, best_end, d, pinned, y_a, dy_dkm_a);
      if (!c.poly.c.empty() && meets(c, cr)) { best = c; degree = d; break; }
    }
    FitSection fs{h_km[i0], h_km[best_end], degree, best_end - i0 + 1, best.std_dev, best.max_dev, best.poly};
    out.push_back(fs);
    pinned = true;
    y_a = best.poly.eval(m_of_km(h_km[best_end]));
    dy_dkm_a = per_km_of_per_m(best.poly.derivative(m_of_km(h_km[best_end])));
    i0 = best_end;
  }
  return out;
}

Profile fit_profile(const Column& col, const FitOptions& opt, double mu_m3_s2, double radius_m,
                    double gas_constant_J_kgK, double gamma, FitReport* report) {
  std::vector<double> ln_rho(col.density_kg_m3.size());
  for (size_t i = 0; i < ln_rho.size(); ++i) ln_rho[i] = std::log(col.density_kg_m3[i]);
  const auto t_fit = fit_curve(col.height_km, col.temperature_K, opt.temperature);
  const auto l_fit = fit_curve(col.height_km, ln_rho, opt.ln_density);

  // Merge the two sets of bounds into the profile's sections.
  std::vector<double> bounds_km;
  for (const auto& s : t_fit) bounds_km.push_back(s.h_lo_km);
  for (const auto& s : l_fit) bounds_km.push_back(s.h_lo_km);
  bounds_km.push_back(col.height_km.back());
  std::sort(bounds_km.begin(), bounds_km.end());
  bounds_km.erase(std::unique(bounds_km.begin(), bounds_km.end()), bounds_km.end());
  auto containing = [](const std::vector<FitSection>& f, double lo_km) -> const FitSection& {
    for (const auto& s : f)
      if (s.h_lo_km <= lo_km && lo_km < s.h_hi_km) return s;
    return f.back();
  };
  Profile p;
  p.mu_m3_s2 = mu_m3_s2;
  p.radius_m = radius_m;
  p.gas_constant_J_kgK = gas_constant_J_kgK;
  p.gamma = gamma;
  for (size_t i = 0; i + 1 < bounds_km.size(); ++i) {
    Section s;
    s.h_lo_m = m_of_km(bounds_km[i]);
    s.h_hi_m = m_of_km(bounds_km[i + 1]);
    s.temperature_K = containing(t_fit, bounds_km[i]).poly;
    s.ln_density = containing(l_fit, bounds_km[i]).poly;
    p.sections.push_back(s);
  }
  p.finalize();
  if (report) {
    report->temperature = t_fit;
    report->ln_density = l_fit;
    report->max_rel_density_error = 0;
    report->max_temperature_error_K = 0;
    for (size_t i = 0; i < col.height_km.size(); ++i) {
      double t, rho;
      // At a bound, the section above (the table row belongs to both).
      p.eval(m_of_km(col.height_km[i]), t, rho);
      report->max_rel_density_error =
          std::max(report->max_rel_density_error, std::abs(rho / col.density_kg_m3[i] - 1));
      report->max_temperature_error_K =
          std::max(report->max_temperature_error_K, std::abs(t - col.temperature_K[i]));
    }
  }
  return p;
}

}  // namespace marsim::atmosphere
