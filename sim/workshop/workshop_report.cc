#include <cmath>

#include "sim/workshop/workshop.h"

namespace marsim {
namespace {

// Shortest round trip ("%.17g"), null for a non-finite value (JSON).
std::string json_number(double x) {
  if (!std::isfinite(x)) return "null";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

// A JSON string: quotes, backslashes and control bytes escaped (the name
// is UTF-8: the scenario reader refuses anything else).
std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      o += '\\';
      o += c;
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", static_cast<unsigned char>(c));
      o += b;
    } else {
      o += c;
    }
  }
  return o + "\"";
}

double largest_error(const std::vector<WorkshopRow>& rows) {
  double max_err = 0;
  for (const auto& r : rows)
    for (size_t i = 0; i < r.numeric.size(); ++i) max_err = std::max(max_err, std::abs(r.numeric[i] - r.analytic[i]));
  return max_err;
}

}  // namespace

void print_workshop(const WorkshopProblem& p, const std::vector<WorkshopRow>& rows) {
  const auto& last = rows.back();
  std::printf("%s: %s, %zu steps to t = %g\n", p.name.c_str(), p.method.c_str(), rows.size() - 1, last.t);
  for (size_t i = 0; i < last.numeric.size(); ++i)
    std::printf("  %s = %.15g (analytic %.15g, error %.3e)\n", i == 0 ? (p.kind == "decay" ? "N" : "x") : "v",
                last.numeric[i], last.analytic[i], last.numeric[i] - last.analytic[i]);
  std::printf("  largest error along the way %.3e\n", largest_error(rows));
}

void write_workshop_csv(std::FILE* f, const WorkshopProblem& p, const std::vector<WorkshopRow>& rows) {
  std::fprintf(f, p.kind == "decay" ? "t,n,n_analytic\n" : "t,x,v,x_analytic,v_analytic\n");
  for (const auto& r : rows) {
    std::fprintf(f, "%.17g", r.t);
    for (double v : r.numeric) std::fprintf(f, ",%.17g", v);
    for (double v : r.analytic) std::fprintf(f, ",%.17g", v);
    std::fprintf(f, "\n");
  }
}

void write_workshop_json(std::ostream& out, const WorkshopProblem& p, const std::vector<WorkshopRow>& rows) {
  const auto& last = rows.back();
  out << "{\n  \"schema\": \"marsim.workshop.v1\",\n  \"scenario\": " << json_string(p.name) << ",\n  \"integrator\": \""
      << p.method << "\",\n  \"steps\": " << rows.size() - 1 << ",\n  \"t_end\": " << json_number(last.t)
      << ",\n  \"final\": [";
  for (size_t i = 0; i < last.numeric.size(); ++i) out << (i ? ", " : "") << json_number(last.numeric[i]);
  out << "],\n  \"analytic\": [";
  for (size_t i = 0; i < last.analytic.size(); ++i) out << (i ? ", " : "") << json_number(last.analytic[i]);
  out << "],\n  \"max_error\": " << json_number(largest_error(rows)) << "\n}\n";
}

}  // namespace marsim
