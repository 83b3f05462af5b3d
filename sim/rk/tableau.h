// Butcher tableaus of the explicit Runge-Kutta methods, from their
// published coefficients. Embedded pairs propagate their higher-order
// solution (local extrapolation) and estimate the error by the difference.
#pragma once

#include <string>
#include <vector>

namespace marsim::rk {

struct Tableau {
  std::string name;
  std::vector<double> c;               // nodes
  std::vector<std::vector<double>> a;  // a[i][j], j < i
  std::vector<double> b;               // weights of the propagated solution
  std::vector<double> e;               // b - b_hat (empty: no error estimate)
  int order = 0;                       // order of b
  int error_order = 0;                 // order of b_hat
  int stages() const { return static_cast<int>(c.size()); }
  bool embedded() const { return !e.empty(); }
};

const Tableau& euler();
const Tableau& rk4();
const Tableau& rkf45();    // Fehlberg 1969, 4(5)
const Tableau& rkf56();    // Fehlberg 1968, 5(6)
const Tableau& dopri87();  // Prince and Dormand 1981, RK8(7)13M

}  // namespace marsim::rk
