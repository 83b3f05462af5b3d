#include "atmosphere/report.h"

#include <cstdio>
#include <nlohmann/json.hpp>

#include "sim/text/json_text.h"

namespace marsim::atmosphere {
namespace {

void table(std::ostream& o, const char* title, const char* unit, const std::vector<FitSection>& f) {
  char line[200];
  o << title << "\n";
  std::snprintf(line, sizeof line, "  %-7s %-20s %5s %6s %14s %14s\n", "section", "range [km MOLA]",
                "order", "points", "std dev", "max diff");
  o << line;
  for (size_t i = 0; i < f.size(); ++i) {
    char range[40];
    std::snprintf(range, sizeof range, "%.1f - %.1f", f[i].h_lo_km, f[i].h_hi_km);
    std::snprintf(line, sizeof line, "  %-7zu %-20s %5d %6d %11.3e %s %11.3e %s\n", i + 1, range,
                  f[i].degree, f[i].points, f[i].std_dev, unit, f[i].max_deviation, unit);
    o << line;
  }
}

// The sections of one fit as JSON objects.
nlohmann::ordered_json json_sections(const std::vector<FitSection>& f) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const auto& s : f)
    a.push_back({{"h_lo_km", s.h_lo_km}, {"h_hi_km", s.h_hi_km}, {"order", s.degree}, {"points", s.points},
                 {"std_dev", s.std_dev}, {"max_diff", s.max_deviation}, {"mid_m", s.poly.mid_m},
                 {"half_m", s.poly.half_m}, {"coefficients", s.poly.c}});
  return a;
}

}  // namespace

void print_report(std::ostream& o, const std::string& name, const FitReport& r) {
  o << "fit of " << name << "\n";
  table(o, "temperature T(h), polynomials in scaled altitude (cf. thesis table 3.1)", "K ",
        r.temperature);
  table(o, "density ln rho(h) (cf. thesis table 3.3)", "  ", r.ln_density);
  char line[200];
  std::snprintf(line, sizeof line,
                "max relative density error %.3e, max temperature error %.3e K (against every row)\n",
                r.max_rel_density_error, r.max_temperature_error_K);
  o << line;
}

void write_report_json(std::ostream& o, const std::string& name, const FitReport& r,
                       const FitOptions& opt) {
  nlohmann::ordered_json j;
  j["schema"] = "marsim.atmosphere_fit.v1";
  j["table"] = name;
  j["criteria"] = {{"temperature", {{"max_order", opt.temperature.max_degree},
                                    {"max_diff_K", opt.temperature.max_deviation},
                                    {"max_std_dev_K", opt.temperature.max_std_dev}}},
                   {"ln_density", {{"max_order", opt.ln_density.max_degree},
                                   {"max_diff", opt.ln_density.max_deviation},
                                   {"max_std_dev", opt.ln_density.max_std_dev}}}};
  j["temperature_sections"] = json_sections(r.temperature);
  j["ln_density_sections"] = json_sections(r.ln_density);
  j["max_rel_density_error"] = r.max_rel_density_error;
  j["max_temperature_error_K"] = r.max_temperature_error_K;
  o << json_text(j) << "\n";
}

}  // namespace marsim::atmosphere
