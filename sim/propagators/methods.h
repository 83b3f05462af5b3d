// Every integration method marsim flies, in the one order every list of
// them (scenario keys, sweep files, messages, --help) uses.
#pragma once

#include <string>

namespace marsim {

struct MethodInfo {
  const char* name;
  bool runge_kutta;  // an explicit Runge-Kutta method (sim/rk, or Odeint's RKF78)
  bool fixed_step;   // steps by [integrator] fixed_step_s, no error control
};

inline constexpr MethodInfo kMethods[] = {
    {"tsi", false, false},   {"rkf45", true, false}, {"rkf56", true, false}, {"rkf78", true, false},
    {"dopri87", true, false}, {"rk4", true, true},    {"euler", true, true},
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
