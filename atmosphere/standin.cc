#include "atmosphere/standin.h"

#include <cmath>
#include <stdexcept>

namespace marsim::atmosphere {
namespace {

// Second derivatives of the natural cubic spline through (x, y).
std::vector<double> spline_second_derivatives(const std::vector<double>& x,
                                              const std::vector<double>& y) {
  const size_t n = x.size();
  std::vector<double> m(n, 0.0), c(n, 0.0), d(n, 0.0);
  // Thomas algorithm on the tridiagonal system for interior points.
  for (size_t i = 1; i + 1 < n; ++i) {
    const double h0 = x[i] - x[i - 1], h1 = x[i + 1] - x[i];
    const double a = h0, b = 2.0 * (h0 + h1), cc = h1;
    const double r = 6.0 * ((y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0);
    const double denom = b - a * c[i - 1];
    c[i] = cc / denom;
    d[i] = (r - a * d[i - 1]) / denom;
  }
  for (size_t i = n - 2; i >= 1; --i) {
    m[i] = d[i] - c[i] * m[i + 1];
    if (i == 1) break;
  }
  return m;
}

// The cubic on [x0, x1] as a ScaledPoly in s = (h - mid)/half.
ScaledPoly interval(double x0, double x1, double y0, double y1, double m0, double m1) {
  // y(u) with u in [0,1]: y0 (1-u) + y1 u + h^2/6 [(( 1-u)^3 - (1-u)) m0 + (u^3 - u) m1]
  const double h = x1 - x0;
  const double k = h * h / 6.0;
  // Express in u: coefficients of 1, u, u^2, u^3.
  const double a0 = y0;
  const double a1 = y1 - y0 + k * (-2.0 * m0 - m1);
  const double a2 = 3.0 * k * m0;
  const double a3 = k * (m1 - m0);
  // u = (s + 1)/2: substitute.
  ScaledPoly p;
  p.mid_m = 0.5 * (x0 + x1);
  p.half_m = 0.5 * h;
  p.c = {a0 + a1 / 2 + a2 / 4 + a3 / 8, a1 / 2 + a2 / 2 + 3 * a3 / 8, a2 / 4 + 3 * a3 / 8, a3 / 8};
  return p;
}

}  // namespace

Profile spline_profile(const Column& column, int stride, double mu_m3_s2, double radius_m,
                       double gas_constant_J_kgK, double gamma) {
  if (stride < 1) throw std::invalid_argument("spline_profile: stride must be >= 1");
  if (column.density_kg_m3.size() != column.height_km.size() || column.temperature_K.size() != column.height_km.size())
    throw std::invalid_argument("spline_profile: the column's heights, densities and temperatures differ in number");
  if (column.height_km.empty()) throw TableError(column.where() + ": no rows");
  for (size_t i = 0; i < column.height_km.size(); ++i)
    if (!std::isfinite(column.height_km[i]) || !(column.density_kg_m3[i] > 0) ||
        !std::isfinite(std::log(column.density_kg_m3[i])) || !(column.temperature_K[i] > 0) ||
        !std::isfinite(column.temperature_K[i]) || (i > 0 && !(column.height_km[i] > column.height_km[i - 1])))
      throw TableError(column.where_row(i) + ": the spline needs finite positive values at strictly increasing heights");
  std::vector<double> h, t, l;
  const size_t n = column.height_km.size();
  for (size_t i = 0; i < n; i += stride) {
    h.push_back(column.height_km[i] * 1e3);
    t.push_back(column.temperature_K[i]);
    l.push_back(std::log(column.density_kg_m3[i]));
  }
  if ((n - 1) % stride != 0) {
    h.push_back(column.height_km[n - 1] * 1e3);
    t.push_back(column.temperature_K[n - 1]);
    l.push_back(std::log(column.density_kg_m3[n - 1]));
  }
  if (h.size() < 3)
    throw TableError(column.where() + ": " + std::to_string(n) + " rows give " + std::to_string(h.size()) +
                     " spline knots at stride " + std::to_string(stride) + "; the spline needs at least 3");
  const auto mt = spline_second_derivatives(h, t);
  const auto ml = spline_second_derivatives(h, l);
  Profile p;
  p.mu_m3_s2 = mu_m3_s2;
  p.radius_m = radius_m;
  p.gas_constant_J_kgK = gas_constant_J_kgK;
  p.gamma = gamma;
  for (size_t i = 0; i + 1 < h.size(); ++i) {
    Section s;
    s.h_lo_m = h[i];
    s.h_hi_m = h[i + 1];
    s.temperature_K = interval(h[i], h[i + 1], t[i], t[i + 1], mt[i], mt[i + 1]);
    s.ln_density = interval(h[i], h[i + 1], l[i], l[i + 1], ml[i], ml[i + 1]);
    p.sections.push_back(s);
  }
  p.finalize();
  return p;
}

}  // namespace marsim::atmosphere
