#include "sim/text/json_text.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "sim/text/number_text.h"

namespace marsim {
namespace {

void write(std::string& out, const nlohmann::ordered_json& j, int indent) {
  const std::string pad(indent + 2, ' ');
  if (j.is_object() && !j.empty()) {
    out += "{\n";
    bool first = true;
    for (auto it = j.begin(); it != j.end(); ++it) {
      out += (first ? "" : ",\n") + pad + nlohmann::ordered_json(it.key()).dump() + ": ";
      write(out, it.value(), indent + 2);
      first = false;
    }
    out += "\n" + std::string(indent, ' ') + "}";
  } else if (j.is_array() && !j.empty()) {
    out += "[\n";
    for (size_t i = 0; i < j.size(); ++i) {
      out += (i ? ",\n" : "") + pad;
      write(out, j[i], indent + 2);
    }
    out += "\n" + std::string(indent, ' ') + "]";
  } else if (j.is_number_float()) {
    out += shortest_number(j.get<double>());
  } else {
    out += j.dump();  // strings escaped, integers, booleans, null, {} and []
  }
}

}  // namespace

std::string shortest_number(double x) {
  if (!std::isfinite(x)) return "null";
  // The fewest characters, which for a large whole number is its fixed
  // form with digits past the shortest; then scientific has fewer digits.
  std::string s = shortest_text(x);
  if (s.find_first_of(".e") == std::string::npos) {
    const std::string sci = shortest_text(x, std::chars_format::scientific);
    const std::string mantissa = sci.substr(0, sci.find('e'));
    const size_t sci_digits = mantissa.size() - (mantissa.find('.') == std::string::npos ? 0 : 1) - (x < 0 ? 1 : 0);
    const size_t fixed_digits = s.find_last_not_of('0') + 1 - (x < 0 ? 1 : 0);
    return fixed_digits > sci_digits ? sci : s + ".0";
  }
  return s;
}

std::string json_text(const nlohmann::ordered_json& j) {
  std::string out;
  write(out, j, 0);
  return out;
}

}  // namespace marsim
