#include <cmath>
#include <nlohmann/json.hpp>

#include "sim/text/json_text.h"
#include "sim/text/number_text.h"
#include "sim/workshop/workshop.h"

namespace marsim {
namespace {

using Json = nlohmann::ordered_json;

// A non-finite double is null; json_text prints the others in the shortest
// form that reads back to them.
Json number(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

// The largest |numeric - analytic| of component i along the way.
double largest_error(const std::vector<WorkshopRow>& rows, size_t i) {
  double max_err = 0;
  for (const auto& r : rows) max_err = std::max(max_err, std::abs(r.numeric[i] - r.analytic[i]));
  return max_err;
}

double largest_error(const std::vector<WorkshopRow>& rows) {
  double max_err = 0;
  for (size_t i = 0; i < rows.front().numeric.size(); ++i) max_err = std::max(max_err, largest_error(rows, i));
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
    std::string line = significant_text(r.t, 17);  // sim/text: %.17g's digits
    for (double v : r.numeric) line += "," + significant_text(v, 17);
    for (double v : r.analytic) line += "," + significant_text(v, 17);
    std::fputs((line + "\n").c_str(), f);
  }
}

// marsim.workshop.v2 (docs/summary.md, "The workshop summary"): every key
// carries its unit; decay's time is in years (_yr), shm's in seconds (_s).
void write_workshop_json(std::ostream& out, const WorkshopProblem& p, const std::vector<WorkshopRow>& rows) {
  const bool decay = p.kind == "decay";
  const std::string t_unit = decay ? "_yr" : "_s";
  const auto& last = rows.back();
  Json j;
  j["schema"] = "marsim.workshop.v2";
  j["scenario"] = p.name;
  j["problem"] = p.kind;
  Json ig;
  ig["method"] = p.method;
  if (p.method == "tsi")
    ig["tolerance"] = number(p.tolerance);
  else
    ig["fixed_step" + t_unit] = number(p.step_s);
  j["integrator"] = ig;
  j["steps"] = rows.size() - 1;
  j["t_end" + t_unit] = number(last.t);
  // The end point's components and their names with units.
  const std::vector<std::string> names = decay ? std::vector<std::string>{"n"} : std::vector<std::string>{"x_m", "v_m_s"};
  Json end, analytic, error;
  for (size_t i = 0; i < names.size(); ++i) {
    end[names[i]] = number(last.numeric[i]);
    analytic[names[i]] = number(last.analytic[i]);
    error[names[i]] = number(largest_error(rows, i));
  }
  j["end"] = end;
  j["analytic_end"] = analytic;
  j["max_error"] = error;
  out << json_text(j) << "\n";
}

}  // namespace marsim
