#include "atmosphere/fit.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace marsim::atmosphere {
namespace {

// Units: the table and the fit's section search are in kilometres (h_km,
// slopes per km); the polynomials the profile holds are in metres (mid_m,
// half_m, evaluated at h_m). These two are the only conversions.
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

// The least-squares system of a section of degree n on rows [i0, i1]
// (inclusive). With `pinned`, value y_a and slope dy_dkm_a (per km) at
// h_km[i0] are imposed: p(s) = y_a + d_a (s + 1) + (s + 1)^2 q(s), q in
// Legendre polynomials, so the fit is C1-continuous with the section below
// by construction. The scaled altitude s is the same in km and m.
struct SectionSystem {
  double mid_km = 0, half_km = 0;
  int rows = 0, cols = 0;
  Eigen::MatrixXd a;        // rows x cols: the basis at the rows
  Eigen::VectorXd s_plus1;  // s + 1 at the rows
  bool valid() const { return cols >= 1 && rows > cols; }
};

SectionSystem section_system(const std::vector<double>& h_km, int i0, int i1, int n, bool pinned) {
  SectionSystem q;
  q.mid_km = 0.5 * (h_km[i0] + h_km[i1]);
  q.half_km = 0.5 * (h_km[i1] - h_km[i0]);
  q.rows = i1 - i0 + 1;
  q.cols = pinned ? n - 1 : n + 1;  // q has degree n - 2
  if (!q.valid()) return q;
  q.a.resize(q.rows, q.cols);
  q.s_plus1.resize(q.rows);
  std::vector<double> p(n + 1);
  for (int r = 0; r < q.rows; ++r) {
    const double s = (h_km[i0 + r] - q.mid_km) / q.half_km;
    legendre(s, n, p.data());
    const double w = pinned ? (s + 1) * (s + 1) : 1.0;
    for (int j = 0; j < q.cols; ++j) q.a(r, j) = w * p[j];
    q.s_plus1(r) = s + 1;
  }
  return q;
}

// Monomial coefficients in s of the solution x of a section's system (with
// `pinned`, the value y_a and the slope d_a per unit s imposed).
std::vector<double> monomials_of(const Eigen::VectorXd& x, int n, bool pinned, double y_a, double d_a) {
  const auto m = legendre_monomials(n);
  const int cols = static_cast<int>(x.size());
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
  return coef;
}

// The standard deviation and largest |p - y| over rows [i0, i1].
void residuals(const std::vector<double>& h_km, const std::vector<double>& y, int i0, int i1, Candidate& c) {
  double ss = 0, mx = 0;
  for (int r = i0; r <= i1; ++r) {
    const double d = c.poly.eval(m_of_km(h_km[r])) - y[r];
    ss += d * d;
    mx = std::max(mx, std::abs(d));
  }
  c.std_dev = std::sqrt(ss / (i1 - i0 + 1));
  c.max_dev = mx;
}

// Least-squares fit of degree n on rows [i0, i1] (section_system); the
// polynomial returned is in metres.
Candidate fit_section(const std::vector<double>& h_km, const std::vector<double>& y, int i0, int i1,
                      int n, bool pinned, double y_a, double dy_dkm_a) {
  const SectionSystem q = section_system(h_km, i0, i1, n, pinned);
  Candidate c;
  if (!q.valid()) return c;
  const double d_a = dy_dkm_a * q.half_km;  // slope per unit s
  Eigen::VectorXd b(q.rows);
  for (int r = 0; r < q.rows; ++r) b(r) = pinned ? y[i0 + r] - y_a - d_a * q.s_plus1(r) : y[i0 + r];
  const Eigen::VectorXd x = q.a.householderQr().solve(b);
  c.poly.mid_m = m_of_km(q.mid_km);
  c.poly.half_m = m_of_km(q.half_km);
  c.poly.c = monomials_of(x, n, pinned, y_a, d_a);
  residuals(h_km, y, i0, i1, c);
  return c;
}

bool meets(const Candidate& c, const FitCriteria& cr) {
  return c.max_dev <= cr.max_deviation && c.std_dev <= cr.max_std_dev;
}

// What a failure names: the column (for its file and the rows' lines), and
// the curve ("temperature", "ln rho").
struct Context {
  const Column* column = nullptr;
  const char* curve = "curve";
};

std::string where(const Context& ctx) {
  return ctx.column ? ctx.column->where() : std::string("fit");
}

std::string fmt(const char* f, double x) {
  char b[64];
  std::snprintf(b, sizeof b, f, x);
  return b;
}

// A section that misses the criteria is an error: the table has an outlier
// row, or the criteria are tighter than the table can meet. The message says
// which curve, which section (its heights and rows) and the row where the
// fit is worst, as FILE:LINE when the column knows its lines.
[[noreturn]] void fail_section(const Context& ctx, const std::vector<double>& h_km,
                               const std::vector<double>& y, const FitCriteria& cr, int index, int i0,
                               int i1, int degree, const Candidate& c) {
  int worst = i0;
  double worst_dev = -1;
  for (int r = i0; r <= i1; ++r) {
    const double d = c.poly.c.empty() ? HUGE_VAL : std::abs(c.poly.eval(m_of_km(h_km[r])) - y[r]);
    if (!(d <= worst_dev)) { worst_dev = d; worst = r; }  // NaN counts as the worst
  }
  // A least-squares fit bends towards an outlier, so the worst residual is
  // often beside it. The message points at the row least like its
  // neighbours: each row is predicted by the straight line through every
  // pair of other rows within 4 of it; its score is the smallest miss, so a
  // row beside an outlier, which some pair predicts without the outlier,
  // scores low, and the outlier itself, which no pair contains, scores high.
  const int n = static_cast<int>(h_km.size());
  int odd = i0;
  double odd_dev = -1;
  for (int r = i0; r <= i1; ++r) {
    double miss = HUGE_VAL;
    for (int a = std::max(0, r - 4); a <= std::min(n - 1, r + 4); ++a)
      for (int b = a + 1; b <= std::min(n - 1, r + 4); ++b) {
        if (a == r || b == r) continue;
        const double line = y[a] + (y[b] - y[a]) * (h_km[r] - h_km[a]) / (h_km[b] - h_km[a]);
        miss = std::min(miss, std::abs(y[r] - line));
      }
    if (miss != HUGE_VAL && !(miss <= odd_dev)) { odd_dev = miss; odd = r; }
  }
  const bool lines = ctx.column && !ctx.column->file.empty() && static_cast<size_t>(i1) < ctx.column->line.size();
  const std::string at = lines ? ctx.column->where_row(odd) : where(ctx);
  std::string rows = std::to_string(i1 - i0 + 1) + " rows";
  if (lines) rows += ", lines " + std::to_string(ctx.column->line[i0]) + "-" + std::to_string(ctx.column->line[i1]);
  throw TableError(at + ": the " + ctx.curve + " fit misses its criteria in section " + std::to_string(index + 1) +
                   " (" + fmt("%.2f", h_km[i0]) + " - " + fmt("%.2f", h_km[i1]) + " km, " + rows + ", degree " +
                   std::to_string(degree) + "): |fit - table| reaches " + fmt("%.4g", worst_dev) + " at " +
                   fmt("%.2f", h_km[worst]) + " km (allowed " + fmt("%.4g", cr.max_deviation) +
                   "), standard deviation " + fmt("%.4g", c.std_dev) + " (allowed " + fmt("%.4g", cr.max_std_dev) +
                   "); the row least like its neighbours is at " + fmt("%.2f", h_km[odd]) +
                   " km" + (lines ? " (this line)" : std::string()) +
                   ": an outlier there, or criteria tighter than the table can meet" +
                   (lines ? " (" + ctx.column->where() + ")" : std::string()));
}

// The criteria are usable, the heights and values finite and the heights
// strictly increasing, with rows enough for one section.
void check_fit_input(const std::vector<double>& h_km, const std::vector<double>& y, const FitCriteria& cr,
                     const Context& ctx) {
  if (cr.max_degree < 1 || cr.max_degree > kMaxDegree || cr.min_points < cr.max_degree + 2 ||
      !(cr.max_deviation > 0) || !(cr.max_std_dev > 0) || !std::isfinite(cr.max_deviation) ||
      !std::isfinite(cr.max_std_dev))
    throw std::invalid_argument("fit: criteria need a degree 1.." + std::to_string(kMaxDegree) +
                                ", at least degree + 2 rows a section and positive finite limits");
  if (h_km.size() != y.size()) throw std::invalid_argument("fit: heights and values differ in number");
  const int n = static_cast<int>(h_km.size());
  if (n < cr.min_points)
    throw TableError(where(ctx) + ": " + std::to_string(n) + " rows; the " + ctx.curve + " fit needs at least " +
                     std::to_string(cr.min_points) + " (the fewest rows of a section)");
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(h_km[i]) || !std::isfinite(y[i]) || (i > 0 && !(h_km[i] > h_km[i - 1])))
      throw TableError((ctx.column ? ctx.column->where_row(i) : where(ctx)) + ": the " + ctx.curve +
                       " fit needs finite values at strictly increasing heights (row " + std::to_string(i + 1) + ")");
}

// Where a section begins: its first row, and (pinned) the value and slope
// per km imposed there, where the section below ended.
struct SectionStart {
  int i0 = 0;
  bool pinned = false;
  double y_a = 0, dy_dkm_a = 0;
};

// A section tried from its start: its fit, last row and degree; whether
// the highest degree met the criteria on some extent, whether a short tail
// was merged into it; why it failed (empty: it did not).
struct SectionTry {
  int shortest = 0;  // the last row of the shortest section allowed
  int end = -1;
  int degree = 0;
  Candidate fit;
  bool extent_met = false;
  bool merged = false;
  std::string error;
};

// From s.i0, the longest extent up to row `cap` whose fit at the highest
// degree meets the criteria (a short tail above it merged in), then the
// lowest degree that still does. Section number index + 1 in messages.
SectionTry try_section(const std::vector<double>& h_km, const std::vector<double>& y, const FitCriteria& cr,
                       const Context& ctx, const SectionStart& s, int cap, int index) {
  const int n = static_cast<int>(h_km.size());
  SectionTry t;
  t.shortest = std::min(n - 1, s.i0 + cr.min_points - 1);
  // Extend the section row by row while the highest degree meets the criteria.
  for (int i1 = t.shortest; i1 <= cap; ++i1) {
    Candidate c = fit_section(h_km, y, s.i0, i1, cr.max_degree, s.pinned, s.y_a, s.dy_dkm_a);
    if (!meets(c, cr)) break;
    t.end = i1;
    t.fit = c;
  }
  t.extent_met = t.end >= 0;
  t.degree = cr.max_degree;
  if (!t.extent_met) {
    // Not even the shortest section meets the criteria (reported below
    // at the highest degree, if nothing else is found).
    t.end = t.shortest;
    t.fit = fit_section(h_km, y, s.i0, t.end, cr.max_degree, s.pinned, s.y_a, s.dy_dkm_a);
    if (t.fit.poly.c.empty()) {
      t.error = where(ctx) + ": the " + ctx.curve + " fit: section " + std::to_string(index + 1) + " (" +
                fmt("%.2f", h_km[s.i0]) + " km up) has too few rows for degree " + std::to_string(cr.max_degree);
      return t;
    }
  }
  // A short tail is merged into this section rather than left too short.
  if (t.end < n - 1 && n - 1 - t.end < cr.min_points) {
    Candidate c = fit_section(h_km, y, s.i0, n - 1, cr.max_degree, s.pinned, s.y_a, s.dy_dkm_a);
    if (!c.poly.c.empty()) { t.fit = c; t.end = n - 1; t.merged = true; }
  }
  // The lowest degree that still meets the criteria on this extent.
  for (int d = (s.pinned ? 2 : 1); d < cr.max_degree; ++d) {
    Candidate c = fit_section(h_km, y, s.i0, t.end, d, s.pinned, s.y_a, s.dy_dkm_a);
    if (!c.poly.c.empty() && meets(c, cr)) { t.fit = c; t.degree = d; break; }
  }
  if (!meets(t.fit, cr)) {
    try {
      fail_section(ctx, h_km, y, cr, index, s.i0, t.end, t.degree, t.fit);
    } catch (const TableError& e) {
      t.error = e.what();
    }
  }
  return t;
}

// How a section of the fit began and where it ended.
struct FittedStep {
  SectionStart start;
  int end;
};

// Backtracking: drops the fitted sections from the top down to the first
// that can be cut one row shorter, and sets the search to refit it so
// (start, cap); false when none can.
bool resume_below(std::vector<FittedStep>& steps, std::vector<FitSection>& out, const FitCriteria& cr, int n,
                  SectionStart& start, int& cap) {
  while (!steps.empty()) {
    const FittedStep p = steps.back();
    steps.pop_back();
    out.pop_back();
    if (p.end - 1 >= std::min(n - 1, p.start.i0 + cr.min_points - 1)) {
      start = p.start;
      cap = p.end - 1;
      return true;
    }
  }
  return false;
}

std::vector<FitSection> fit_curve_in(const std::vector<double>& h_km, const std::vector<double>& y,
                                     const FitCriteria& cr, const Context& ctx) {
  check_fit_input(h_km, y, cr, ctx);
  const int n = static_cast<int>(h_km.size());
  // From each section's start, the longest extent whose fit at the highest
  // degree meets the criteria (then the lowest degree that still does).
  // Pinned to the value and slope where the section below ended, a section
  // can find no extent that meets them: the end slope of a long polynomial
  // is poor. Then the search backtracks: the section below is cut one row
  // shorter (or, when merging a short tail failed, this one is cut to leave
  // the tail a section of its own), at most kMaxBacktracks times. A table
  // the greedy search fits is fitted exactly as without backtracking; the
  // error, when no fit is found, is the greedy search's first failure.
  constexpr int kMaxBacktracks = 40;
  std::vector<FitSection> out;
  std::vector<FittedStep> steps;  // how each section of `out` began
  SectionStart start;
  int cap = n - 1;  // the farthest end this section may take
  int backtracks = 0;
  std::string first_error;
  while (start.i0 < n - 1) {
    const SectionTry t = try_section(h_km, y, cr, ctx, start, cap, static_cast<int>(out.size()));
    if (t.error.empty()) {
      const int i0 = start.i0;
      out.push_back(FitSection{h_km[i0], h_km[t.end], t.degree, t.end - i0 + 1, t.fit.std_dev, t.fit.max_dev,
                               t.fit.poly});
      steps.push_back(FittedStep{start, t.end});
      start.pinned = true;
      start.y_a = t.fit.poly.eval(m_of_km(h_km[t.end]));
      start.dy_dkm_a = per_km_of_per_m(t.fit.poly.derivative(m_of_km(h_km[t.end])));
      start.i0 = t.end;
      cap = n - 1;
      continue;
    }
    // No section from here: backtrack.
    if (first_error.empty()) first_error = t.error;
    if (++backtracks > kMaxBacktracks) throw TableError(first_error);
    const int leave_tail = n - 1 - cr.min_points;  // an end that leaves the tail a section
    if (t.extent_met && t.merged && leave_tail >= t.shortest && leave_tail < cap) {
      cap = leave_tail;
      continue;
    }
    if (!resume_below(steps, out, cr, n, start, cap)) throw TableError(first_error);
  }
  return out;
}

}  // namespace

std::vector<FitSection> fit_curve(const std::vector<double>& h_km, const std::vector<double>& y,
                                  const FitCriteria& cr) {
  return fit_curve_in(h_km, y, cr, Context{});
}

SectionOperator section_operator(const std::vector<double>& h_km, int i0, int i1, int degree, bool pinned) {
  if (i0 < 0 || i1 >= static_cast<int>(h_km.size()) || i0 >= i1)
    throw std::invalid_argument("section_operator: rows out of range");
  const SectionSystem q = section_system(h_km, i0, i1, degree, pinned);
  if (!q.valid()) throw std::invalid_argument("section_operator: too few rows for the degree");
  SectionOperator op;
  op.i0 = i0;
  op.i1 = i1;
  op.degree = degree;
  op.pinned = pinned;
  op.mid_m = m_of_km(q.mid_km);
  op.half_m = m_of_km(q.half_km);
  op.inputs = q.rows + (pinned ? 2 : 0);
  // The right-hand sides of unit inputs: each row, then (pinned) the value
  // and the slope per km imposed (b = y - y_a - d_a (s + 1), d_a = dy half).
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(q.rows, op.inputs);
  b.leftCols(q.rows).setIdentity();
  if (pinned) {
    b.col(q.rows).setConstant(-1.0);
    b.col(q.rows + 1) = -q.half_km * q.s_plus1;
  }
  const Eigen::MatrixXd x = q.a.householderQr().solve(b);
  op.k.assign(static_cast<size_t>(degree + 1) * op.inputs, 0.0);
  for (int c = 0; c < op.inputs; ++c) {
    const double y_a = c == q.rows ? 1.0 : 0.0, d_a = c == q.rows + 1 ? q.half_km : 0.0;
    const std::vector<double> coef = monomials_of(x.col(c), degree, pinned, y_a, d_a);
    for (int k = 0; k <= degree; ++k) op.k[static_cast<size_t>(k) * op.inputs + c] = coef[k];
  }
  return op;
}

Profile fit_profile(const Column& col, const FitOptions& opt, double mu_m3_s2, double radius_m,
                    double gas_constant_J_kgK, double gamma, FitReport* report) {
  std::vector<double> ln_rho(col.density_kg_m3.size());
  for (size_t i = 0; i < ln_rho.size(); ++i) ln_rho[i] = std::log(col.density_kg_m3[i]);
  if (col.density_kg_m3.size() != col.height_km.size() || col.temperature_K.size() != col.height_km.size())
    throw std::invalid_argument("fit_profile: the column's heights, densities and temperatures differ in number");
  for (size_t i = 0; i < ln_rho.size(); ++i)
    if (!(col.density_kg_m3[i] > 0) || !std::isfinite(ln_rho[i]))
      throw TableError(col.where_row(i) + ": density must be positive and finite");
  const auto t_fit = fit_curve_in(col.height_km, col.temperature_K, opt.temperature, Context{&col, "temperature"});
  const auto l_fit = fit_curve_in(col.height_km, ln_rho, opt.ln_density, Context{&col, "ln rho"});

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
    measure_fit_errors(col.height_km, col.temperature_K, col.density_kg_m3, p, *report);
  }
  return p;
}

void measure_fit_errors(const std::vector<double>& h_km, const std::vector<double>& temperature_K,
                        const std::vector<double>& density_kg_m3, const Profile& p, FitReport& report) {
  report.max_rel_density_error = 0;
  report.max_temperature_error_K = 0;
  for (size_t i = 0; i < h_km.size(); ++i) {
    double t, rho;
    // At a bound, the section above (the table row belongs to both).
    p.eval(m_of_km(h_km[i]), t, rho);
    report.max_rel_density_error = std::max(report.max_rel_density_error, std::abs(rho / density_kg_m3[i] - 1));
    report.max_temperature_error_K = std::max(report.max_temperature_error_K, std::abs(t - temperature_K[i]));
  }
}

}  // namespace marsim::atmosphere
