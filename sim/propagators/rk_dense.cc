#include "sim/propagators/rk_dense.h"

#include "sim/propagators/methods.h"

#include <stdexcept>
#include <string>

namespace marsim {

int hermite_order(StepPolynomial kind) {
  switch (kind) {
    case StepPolynomial::kHermite5: return 5;
    case StepPolynomial::kHermite3: return 3;
    case StepPolynomial::kTaylor: break;
  }
  throw std::invalid_argument("hermite_order: a Taylor step has no fixed order");
}

StepPolynomial hermite_kind_for(const std::string& method) {
  const MethodInfo* m = find_method(method);
  if (m && m->runge_kutta && m->hermite_degree == 5) return StepPolynomial::kHermite5;
  if (m && m->runge_kutta && m->hermite_degree == 3) return StepPolynomial::kHermite3;
  throw std::invalid_argument("hermite_kind_for: '" + method + "' is not a Runge-Kutta method");
}

std::vector<double> hermite_coefficients(StepPolynomial kind, double h, const HermiteEnd& a,
                                         const HermiteEnd& b) {
  const int p = hermite_order(kind);
  std::vector<double> c(kStateSize * (p + 1), 0.0);
  for (int i = 0; i < kStateSize; ++i) {
    // In s = tau / h: the ends' values and derivatives scaled by h^k.
    const double y0 = a.x[i], d0 = h * a.dxdt[i], y1 = b.x[i], d1 = h * b.dxdt[i];
    double s[6] = {y0, d0, 0, 0, 0, 0};
    if (p == 5) {
      const double a0 = h * h * a.d2xdt2[i], a1 = h * h * b.d2xdt2[i];
      s[2] = 0.5 * a0;
      // What the end conditions leave to s^3..s^5: p(1), p'(1), p''(1).
      const double r0 = y1 - (y0 + d0 + s[2]), r1 = d1 - (d0 + a0), r2 = a1 - a0;
      s[3] = 10 * r0 - 4 * r1 + 0.5 * r2;
      s[4] = -15 * r0 + 7 * r1 - r2;
      s[5] = 6 * r0 - 3 * r1 + 0.5 * r2;
    } else {
      const double r0 = y1 - (y0 + d0), r1 = d1 - d0;
      s[2] = 3 * r0 - r1;
      s[3] = r1 - 2 * r0;
    }
    double scale = 1.0;  // h^-j: from s back to tau
    for (int j = 0; j <= p; ++j, scale /= h) c[i * (p + 1) + j] = s[j] * scale;
  }
  return c;
}

}  // namespace marsim
