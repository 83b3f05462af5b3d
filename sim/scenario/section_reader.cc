#include "sim/scenario/section_reader.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace marsim {
namespace {

// A bound as the docs write it: 90, 0.01, 1e5, 1e10, 1e-18 (not 100000,
// 1e+10 or 1e-18 with %g's exponent digits).
std::string fmt(double x) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  std::string s = buf;
  if (const auto e = s.find('e'); e != std::string::npos) {
    std::string exp = s.substr(e + 1);
    const bool neg = exp[0] == '-';
    exp = exp.substr(exp[0] == '-' || exp[0] == '+' ? 1 : 0);
    exp = exp.substr(std::min(exp.find_first_not_of('0'), exp.size() - 1));
    return s.substr(0, e) + "e" + (neg ? "-" : "") + exp;
  }
  const auto digits = s.find_first_not_of("-0123456789");
  const auto last = s.find_last_not_of('0');
  if (digits == std::string::npos && last != std::string::npos && s.size() - last - 1 >= 4) {
    const std::size_t lead = s[0] == '-' ? 1 : 0;  // the sign
    std::string mant = s.substr(0, lead + 1);
    if (last > lead) mant += "." + s.substr(lead + 1, last - lead);
    return mant + "e" + std::to_string(s.size() - lead - 1);
  }
  return s;
}

std::string trim_blanks(const std::string& s) {  // spaces and tabs (ini.cc's trim takes \r too)
  const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

// [+-] digits [. digits] [e [+-] digits], or [+-] . digits [e ...]: a
// decimal number as a scenario writes it (no hexadecimal, inf or nan).
bool is_decimal(const std::string& t) {
  size_t i = 0, digits = 0;
  auto run = [&] {
    size_t k = 0;
    while (i < t.size() && t[i] >= '0' && t[i] <= '9') ++i, ++k;
    return k;
  };
  if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
  digits += run();
  if (i < t.size() && t[i] == '.') {
    ++i;
    digits += run();
  }
  if (digits == 0) return false;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    if (run() == 0) return false;
  }
  return i == t.size();
}

}  // namespace

std::string SectionReader::one_of(const std::vector<std::string>& names) {
  std::string s;
  if (names.size() > 3) {
    s = "one of ";
    for (size_t i = 0; i < names.size(); ++i) s += (i ? ", " : "") + names[i];
    return s;
  }
  for (size_t i = 0; i < names.size(); ++i)
    s += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  return s;
}

void SectionReader::fail(const IniValue& v, const std::string& key, const std::string& what) const {
  throw ConfigError(v.origin + ": [" + section_ + "] " + key + ": " + what);
}

void SectionReader::bad(const std::string& key, const std::string& what) {
  if (IniValue* v = raw(key)) fail(*v, key, excerpt(v->text) + " " + what);
  throw ConfigError(ini_.where(section_) + ": [" + section_ + "] " + key + ": " + what);  // the header's line
}

double SectionReader::parse_number(const IniValue& v, const std::string& key, const std::string* text) const {
  const std::string& t = text ? *text : v.text;
  const char* b = t.c_str();
  char* e = nullptr;
  errno = 0;
  if (!is_decimal(t)) fail(v, key, in_quotes(t) + " is not a number");
  const double x = std::strtod(b, &e);
  // ERANGE: beyond a double, or below its normal range (1e-308).
  if (errno == ERANGE || !std::isfinite(x)) fail(v, key, in_quotes(t) + " is out of a double's range");
  return x;
}

// The message states the range checked, always (a hand-written bound went
// stale: ground_speed_m_s said "must be > 0" up to 1e5); `why` only adds.
void SectionReader::check(double x, const std::string& key, const Range& r) {
  const bool ok = (r.strict_lo ? x > r.lo : x >= r.lo) && x <= r.hi;
  if (!ok)
    bad(key, "must be in " + std::string(r.strict_lo ? "(" : "[") + fmt(r.lo) + ", " + fmt(r.hi) + "]" +
                 (r.why ? std::string(" (") + r.why + ")" : std::string()));
}

double SectionReader::required(const std::string& key, const Range& r) {
  const double x = parse_number(raw_required(key), key);
  check(x, key, r);
  return x;
}

double SectionReader::number(const std::string& key, double def, const Range& r) {
  IniValue* v = raw(key);
  const double x = v ? parse_number(*v, key) : def;
  check(x, key, r);
  return x;
}

std::optional<double> SectionReader::maybe(const std::string& key, const Range& r) {
  IniValue* v = raw(key);
  if (!v) return std::nullopt;
  const double x = parse_number(*v, key);
  check(x, key, r);
  return x;
}

int SectionReader::whole(const std::string& key, int def, int lo, int hi) {
  const double x = number(key, def);
  if (x != std::floor(x) || x < lo || x > hi)
    bad(key, "must be a whole number from " + std::to_string(lo) + " to " + std::to_string(hi));
  return static_cast<int>(x);
}

bool SectionReader::flag(const std::string& key, bool def) {
  IniValue* v = raw(key);
  if (!v) return def;
  if (v->text == "on" || v->text == "true" || v->text == "yes" || v->text == "1") return true;
  if (v->text == "off" || v->text == "false" || v->text == "no" || v->text == "0") return false;
  fail(*v, key, in_quotes(v->text) + " is not on/off");
}

std::vector<std::string> SectionReader::list(const std::string& key) {
  std::vector<std::string> out;
  IniValue* v = raw(key);
  if (!v) return out;
  std::stringstream ss(v->text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    item = trim_blanks(item);
    if (item.empty()) fail(*v, key, "an empty item in the list");
    out.push_back(item);
  }
  return out;
}

}  // namespace marsim
