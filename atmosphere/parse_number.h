// Strict number parsing for the atmosphere tools and tables: the whole text
// must be one finite decimal number ("-12", "0.5", "1.466E-02"), nothing
// before or after it. std::atof and a bare std::strtod accept "abc" (as 0),
// "5 km", " 5", hexadecimal ("0x1p3"), "inf" and "nan"; this does not.
#pragma once

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>
#include <string_view>

namespace marsim::atmosphere {

// Why a text is not a number, for the caller's message.
enum class NumberError { kNone, kNotANumber, kNonFinite, kOutOfRange };

// Parses `text` into `out`. A number is: an optional sign, digits with at
// most one decimal point (at least one digit), and an optional exponent
// (e or E, an optional sign, at least one digit). Values that overflow a
// double, or underflow to zero or a denormal, are kOutOfRange; "inf" and
// "nan" (any case) are kNonFinite.
inline NumberError parse_number(std::string_view text, double& out) {
  const size_t n = text.size();
  size_t i = 0;
  auto digit = [&](size_t k) { return k < n && text[k] >= '0' && text[k] <= '9'; };
  if (i < n && (text[i] == '+' || text[i] == '-')) ++i;
  {
    // inf, infinity, nan (strtod's spellings): named apart from "not a number".
    std::string rest;
    for (size_t k = i; k < n && k < i + 9; ++k) rest += static_cast<char>(std::tolower(static_cast<unsigned char>(text[k])));
    if (n - i == rest.size() && (rest == "inf" || rest == "infinity" || rest == "nan"))
      return NumberError::kNonFinite;
  }
  size_t digits = 0;
  while (digit(i)) { ++i; ++digits; }
  if (i < n && text[i] == '.') {
    ++i;
    while (digit(i)) { ++i; ++digits; }
  }
  if (digits == 0) return NumberError::kNotANumber;
  if (i < n && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < n && (text[i] == '+' || text[i] == '-')) ++i;
    if (!digit(i)) return NumberError::kNotANumber;
    while (digit(i)) ++i;
  }
  if (i != n) return NumberError::kNotANumber;  // trailing text, NUL bytes included
  // The syntax is strtod's decimal form, so strtod reads exactly these bytes.
  const std::string copy(text);
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(copy.c_str(), &end);
  if (end != copy.c_str() + copy.size()) return NumberError::kNotANumber;
  if (errno == ERANGE || !std::isfinite(v) || (v != 0.0 && !std::isnormal(v)))
    return NumberError::kOutOfRange;
  out = v;
  return NumberError::kNone;
}

// A value as a message may show it: cut to 40 characters ("..." after),
// control bytes, NULs and non-ASCII bytes shown as '?', so that a hostile
// value (a 20 MB line, a NUL, escape sequences) cannot flood or garble it.
inline std::string printable(std::string_view text) {
  std::string shown;
  for (size_t k = 0; k < text.size() && k < 40; ++k) {
    const unsigned char c = static_cast<unsigned char>(text[k]);
    shown += (c < 0x20 || c >= 0x7f) ? '?' : static_cast<char>(c);
  }
  if (text.size() > 40) shown += "...";
  return shown;
}

// The reason as words: "'abc' is not a number", "'1e999' is out of range".
inline std::string number_error_text(NumberError e, std::string_view text) {
  const std::string shown = printable(text);
  switch (e) {
    case NumberError::kNone: return "'" + shown + "' is a number";
    case NumberError::kNotANumber: return "'" + shown + "' is not a number";
    case NumberError::kNonFinite: return "'" + shown + "' is not finite";
    case NumberError::kOutOfRange: return "'" + shown + "' is out of range";
  }
  return "'" + shown + "' is not a number";
}

}  // namespace marsim::atmosphere
