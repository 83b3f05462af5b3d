#include "atmosphere/report.h"

#include <cstdio>

namespace marsim::atmosphere {
namespace {

std::string g17(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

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

void json_sections(std::ostream& o, const std::vector<FitSection>& f) {
  o << "[\n";
  for (size_t i = 0; i < f.size(); ++i) {
    const auto& s = f[i];
    o << "    {\"h_lo_km\": " << g17(s.h_lo_km) << ", \"h_hi_km\": " << g17(s.h_hi_km)
      << ", \"order\": " << s.degree << ", \"points\": " << s.points
      << ", \"std_dev\": " << g17(s.std_dev) << ", \"max_diff\": " << g17(s.max_deviation)
      << ", \"mid_m\": " << g17(s.poly.mid_m) << ", \"half_m\": " << g17(s.poly.half_m)
      << ", \"coefficients\": [";
    for (size_t k = 0; k < s.poly.c.size(); ++k) o << (k ? ", " : "") << g17(s.poly.c[k]);
    o << "]}" << (i + 1 < f.size() ? ",\n" : "\n");
  }
  o << "  ]";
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
  o << "{\n  \"schema\": \"marsim.atmosphere_fit.v1\",\n  \"table\": \"" << name << "\",\n";
  o << "  \"criteria\": {\"temperature\": {\"max_order\": " << opt.temperature.max_degree
    << ", \"max_diff_K\": " << g17(opt.temperature.max_deviation)
    << ", \"max_std_dev_K\": " << g17(opt.temperature.max_std_dev)
    << "}, \"ln_density\": {\"max_order\": " << opt.ln_density.max_degree
    << ", \"max_diff\": " << g17(opt.ln_density.max_deviation)
    << ", \"max_std_dev\": " << g17(opt.ln_density.max_std_dev) << "}},\n";
  o << "  \"temperature_sections\": ";
  json_sections(o, r.temperature);
  o << ",\n  \"ln_density_sections\": ";
  json_sections(o, r.ln_density);
  o << ",\n  \"max_rel_density_error\": " << g17(r.max_rel_density_error)
    << ",\n  \"max_temperature_error_K\": " << g17(r.max_temperature_error_K) << "\n}\n";
}

}  // namespace marsim::atmosphere
