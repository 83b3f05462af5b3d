// One explicit Runge-Kutta step of any tableau, for a system f(x, dxdt, t)
// over a fixed-size state, and an error-controlled driver around it.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "sim/rk/tableau.h"

namespace marsim::rk {

template <size_t N>
using Vec = std::array<double, N>;

template <size_t N>
class Stepper {
 public:
  explicit Stepper(const Tableau& tb) : tb_(tb), k_(tb.stages()) {}
  const Tableau& tableau() const { return tb_; }

  // x_out = x + h sum b_i k_i; err = h sum e_i k_i when embedded.
  // k_[0] may be supplied already as f(x, t) (first_known).
  template <class Sys>
  void step(Sys& f, double t, const Vec<N>& x, double h, Vec<N>& x_out, Vec<N>* err,
            bool first_known = false) {
    const int s = tb_.stages();
    if (!first_known) f(x, k_[0], t);
    Vec<N> y;
    for (int i = 1; i < s; ++i) {
      const auto& ai = tb_.a[i];
      for (size_t n = 0; n < N; ++n) {
        double acc = 0.0;
        for (int j = 0; j < i; ++j) acc += ai[j] * k_[j][n];
        y[n] = x[n] + h * acc;
      }
      f(y, k_[i], t + tb_.c[i] * h);
    }
    for (size_t n = 0; n < N; ++n) {
      double acc = 0.0;
      for (int j = 0; j < s; ++j) acc += tb_.b[j] * k_[j][n];
      x_out[n] = x[n] + h * acc;
    }
    if (err && tb_.embedded()) {
      for (size_t n = 0; n < N; ++n) {
        double acc = 0.0;
        for (int j = 0; j < s; ++j) acc += tb_.e[j] * k_[j][n];
        (*err)[n] = h * acc;
      }
    }
  }
  const Vec<N>& first_stage() const { return k_[0]; }
  Vec<N>& first_stage() { return k_[0]; }

 private:
  const Tableau& tb_;
  std::vector<Vec<N>> k_;
};

// Error norm of Odeint's default checker: max_i |err_i| /
// (atol + rtol (|x_i| + h |dxdt_i|)).
template <size_t N>
double error_norm(const Vec<N>& err, const Vec<N>& x, const Vec<N>& dxdt, double h, double atol,
                  double rtol) {
  double m = 0.0;
  for (size_t n = 0; n < N; ++n)
    m = std::max(m, std::abs(err[n]) / (atol + rtol * (std::abs(x[n]) + std::abs(h * dxdt[n]))));
  return m;
}

// New step after an attempt with error norm `err` (<= 1 accepted), for a
// method whose error estimate is of order q.
inline double next_step(double h, double err, int q) {
  const double expo = -1.0 / (q + 1);
  if (err > 1.0) return h * std::max(0.9 * std::pow(err, expo), 0.2);
  if (err == 0.0) return h * 5.0;
  return h * std::min(5.0, std::max(1.0, 0.9 * std::pow(err, expo)));
}

}  // namespace marsim::rk
