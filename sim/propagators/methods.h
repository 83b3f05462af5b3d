// Every integration method marsim flies, in the one order every list of
// them (scenario keys, sweep files, messages, --help) uses.
#pragma once

#include <string>

namespace marsim {

struct MethodInfo {
  const char* name;
  bool runge_kutta;  // an explicit Runge-Kutta method (sim/rk, or Odeint's RKF78)
  bool fixed_step;   // steps by [integrator] fixed_step_s, no error control
  // A Runge-Kutta method's dense output between its step ends
  // (sim/propagators/rk_dense.h): a cubic Hermite, or a quintic one for the
  // pairs of order 5(6) and above; 0 for TSI (its own Taylor polynomial).
  int hermite_degree;
};

inline constexpr MethodInfo kMethods[] = {
    {"tsi", false, false, 0},    {"rkf45", true, false, 3}, {"rkf56", true, false, 5}, {"rkf78", true, false, 5},
    {"dopri87", true, false, 5}, {"rk4", true, true, 3},    {"euler", true, true, 3},
};

// The method of that name, or nullptr.
inline const MethodInfo* find_method(const std::string& name) {
  for (const MethodInfo& m : kMethods)
    if (name == m.name) return &m;
  return nullptr;
}

// "tsi, rkf45, rkf56, rkf78, dopri87, rk4, euler" (separator between names).
inline std::string method_names(const char* separator = ", ") {
  std::string s;
  for (const MethodInfo& m : kMethods) s += (s.empty() ? "" : separator) + std::string(m.name);
  return s;
}

}  // namespace marsim
