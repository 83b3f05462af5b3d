#include "sim/text/number_text.h"

#include <cmath>
#include <system_error>

namespace marsim {
namespace {

// Room for any double in any form: 17 digits, sign, point, exponent, or a
// fixed form of up to 309 digits before the point.
constexpr int kRoom = 400;

}  // namespace

std::string shortest_text(double x) {
  char buf[kRoom];
  return std::string(buf, std::to_chars(buf, buf + kRoom, x).ptr);
}

std::string shortest_text(double x, std::chars_format format) {
  char buf[kRoom];
  return std::string(buf, std::to_chars(buf, buf + kRoom, x, format).ptr);
}

std::string significant_text(double x, int digits, std::chars_format format) {
  char buf[kRoom];
  return std::string(buf, std::to_chars(buf, buf + kRoom, x, format, digits).ptr);
}

std::string round_trip_text(double x) {
  if (std::isnan(x)) return "nan";
  std::string s;
  for (int digits = 15; digits <= 17; ++digits) {
    s = significant_text(x, digits);
    double back = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), back);
    if (r.ec == std::errc() && back == x) break;
  }
  return s;
}

}  // namespace marsim
