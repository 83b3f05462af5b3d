#include "atmosphere/lcm/atmosphere_codec.h"

#include <stdexcept>
#include <string>

namespace marsim::net {

atmosphere_model_t to_message(const atmosphere::Profile& p) {
  atmosphere_model_t m{};
  m.mu_m3_s2 = p.mu_m3_s2;
  m.radius_m = p.radius_m;
  m.gas_constant_J_kgK = p.gas_constant_J_kgK;
  m.gamma = p.gamma;
  m.n_sections = p.num_sections();
  for (const auto& s : p.sections) {
    m.h_lo_m.push_back(s.h_lo_m);
    m.h_hi_m.push_back(s.h_hi_m);
    m.t_mid_m.push_back(s.temperature_K.mid_m);
    m.t_half_m.push_back(s.temperature_K.half_m);
    m.t_degree.push_back(static_cast<int32_t>(s.temperature_K.c.size()) - 1);
    m.ln_rho_mid_m.push_back(s.ln_density.mid_m);
    m.ln_rho_half_m.push_back(s.ln_density.half_m);
    m.ln_rho_degree.push_back(static_cast<int32_t>(s.ln_density.c.size()) - 1);
    m.coefficients.insert(m.coefficients.end(), s.temperature_K.c.begin(), s.temperature_K.c.end());
    m.coefficients.insert(m.coefficients.end(), s.ln_density.c.begin(), s.ln_density.c.end());
  }
  m.n_coefficients = static_cast<int32_t>(m.coefficients.size());
  return m;
}

namespace {

// Why m cannot be flown, or empty: what from_message and usable check.
std::string unusable_because(const atmosphere_model_t& m) {
  if (m.n_sections < 1) return "atmosphere model: no sections";
  size_t at = 0;
  for (int i = 0; i < m.n_sections; ++i) {
    const int dt = m.t_degree[i], dl = m.ln_rho_degree[i];
    if (dt < 0 || dl < 0 || dt > atmosphere::kMaxDegree || dl > atmosphere::kMaxDegree ||
        at + dt + dl + 2 > m.coefficients.size() || !(m.h_hi_m[i] > m.h_lo_m[i]))
      return "atmosphere model: section " + std::to_string(i) + " is malformed";
    if (i > 0 && m.h_lo_m[i] != m.h_hi_m[i - 1])
      return "atmosphere model: sections are not contiguous at " + std::to_string(i);
    at += dt + dl + 2;
  }
  return "";
}

}  // namespace

atmosphere::Profile from_message(const atmosphere_model_t& m) {
  if (const std::string why = unusable_because(m); !why.empty()) throw std::invalid_argument(why);
  atmosphere::Profile p;
  p.mu_m3_s2 = m.mu_m3_s2;
  p.radius_m = m.radius_m;
  p.gas_constant_J_kgK = m.gas_constant_J_kgK;
  p.gamma = m.gamma;
  size_t at = 0;
  for (int i = 0; i < m.n_sections; ++i) {
    atmosphere::Section s;
    s.h_lo_m = m.h_lo_m[i];
    s.h_hi_m = m.h_hi_m[i];
    const int dt = m.t_degree[i], dl = m.ln_rho_degree[i];
    s.temperature_K.mid_m = m.t_mid_m[i];
    s.temperature_K.half_m = m.t_half_m[i];
    s.temperature_K.c.assign(m.coefficients.begin() + at, m.coefficients.begin() + at + dt + 1);
    at += dt + 1;
    s.ln_density.mid_m = m.ln_rho_mid_m[i];
    s.ln_density.half_m = m.ln_rho_half_m[i];
    s.ln_density.c.assign(m.coefficients.begin() + at, m.coefficients.begin() + at + dl + 1);
    at += dl + 1;
    p.sections.push_back(s);
  }
  p.finalize();
  return p;
}

bool usable(const atmosphere_model_t& m) { return m.n_sections == 0 || unusable_because(m).empty(); }

bool same_profile(const atmosphere_model_t& a, const atmosphere_model_t& b) {
  return a.table_checksum == b.table_checksum && a.latitude_deg == b.latitude_deg &&
         a.longitude_deg == b.longitude_deg && a.clamped == b.clamped && a.mu_m3_s2 == b.mu_m3_s2 &&
         a.radius_m == b.radius_m && a.gas_constant_J_kgK == b.gas_constant_J_kgK && a.gamma == b.gamma &&
         a.h_lo_m == b.h_lo_m && a.h_hi_m == b.h_hi_m && a.t_mid_m == b.t_mid_m &&
         a.t_half_m == b.t_half_m && a.t_degree == b.t_degree && a.ln_rho_mid_m == b.ln_rho_mid_m &&
         a.ln_rho_half_m == b.ln_rho_half_m && a.ln_rho_degree == b.ln_rho_degree &&
         a.coefficients == b.coefficients;
}

}  // namespace marsim::net
