#include "sim/scenario/ini.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

namespace marsim {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

// Why `line` is not text a scenario may hold, or "": a control byte (a tab
// aside, and a CR ending the line), or bytes that are not UTF-8.
std::string bad_bytes(const std::string& line) {
  auto at = [&](size_t i, const char* what) {
    char b[96];
    std::snprintf(b, sizeof b, "%s 0x%02x at column %zu", what, static_cast<unsigned char>(line[i]), i + 1);
    return std::string(b);
  };
  const size_t n = line.size();
  for (size_t i = 0; i < n;) {
    const unsigned char c = static_cast<unsigned char>(line[i]);
    if (c < 0x80) {
      const bool final_cr = c == '\r' && i + 1 == n;
      if ((c < 0x20 && c != '\t' && !final_cr) || c == 0x7f)
        return at(i, c == 0 ? "a NUL byte" : "a control byte") + " (a scenario is plain text)";
      ++i;
      continue;
    }
    // UTF-8: the lead byte says how many continuation bytes follow, and
    // the first of them has a narrower range for E0, ED, F0 and F4
    // (no overlong forms, no surrogates, nothing above U+10FFFF).
    size_t more = 0;
    unsigned char lo = 0x80, hi = 0xBF;
    if (c >= 0xC2 && c <= 0xDF) more = 1;
    else if (c >= 0xE0 && c <= 0xEF) { more = 2; if (c == 0xE0) lo = 0xA0; if (c == 0xED) hi = 0x9F; }
    else if (c >= 0xF0 && c <= 0xF4) { more = 3; if (c == 0xF0) lo = 0x90; if (c == 0xF4) hi = 0x8F; }
    else return at(i, "a byte") + " that is not UTF-8";
    for (size_t k = 1; k <= more; ++k) {
      const unsigned char d = i + k < n ? static_cast<unsigned char>(line[i + k]) : 0;
      if (d < (k == 1 ? lo : 0x80) || d > (k == 1 ? hi : 0xBF)) return at(i, "a byte") + " that is not UTF-8";
    }
    i += more + 1;
  }
  return "";
}

// Section and key names: letters, digits and _, at most 64 of them; with
// dotted keys a key may also hold '.' (two names and the dot: 129).
bool is_name(const std::string& s, bool dotted = false) {
  if (s.empty() || s.size() > (dotted ? 129u : 64u)) return false;
  for (unsigned char c : s)
    if (!std::isalnum(c) && c != '_' && !(dotted && c == '.')) return false;
  return true;
}

const char* kNameRule = " is not a name (letters, digits and _, at most 64)";
const char* kDottedNameRule = " is not a name (letters, digits, _ and ., at most 129)";

}  // namespace

std::string excerpt(const std::string& text) {
  constexpr size_t kMax = 80;
  size_t n = std::min(kMax, text.size());
  if (n < text.size())  // not inside a UTF-8 character
    while (n > 0 && (static_cast<unsigned char>(text[n]) & 0xC0) == 0x80) --n;
  std::string out = text.substr(0, n);
  for (char& c : out)  // a control byte never reaches the terminal
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  return n < text.size() ? out + "..." : out;
}

std::string in_quotes(const std::string& text) { return "'" + excerpt(text) + "'"; }

std::optional<std::string> read_file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Ini Ini::parse_file(const std::string& path) {
  const std::optional<std::string> text = read_file_bytes(path);
  if (!text) throw ConfigError(path + ": cannot open scenario file");
  return parse_string(*text, path);
}

Ini Ini::parse_string(const std::string& text, const std::string& name, const IniSyntax& syntax) {
  Ini ini;
  ini.name_ = name;
  std::stringstream ss(text);
  std::string line, section;
  int lineno = 0;
  while (std::getline(ss, line)) {
    ++lineno;
    const std::string where = name + ":" + std::to_string(lineno);
    if (const std::string why = bad_bytes(line); !why.empty()) throw ConfigError(where + ": " + why);
    // Comments: '#' or ';' to the end of the line.
    const auto hash = line.find_first_of("#;");
    std::string s = trim(hash == std::string::npos ? line : line.substr(0, hash));
    if (s.empty()) continue;
    if (s.front() == '[') {
      if (s.back() != ']') throw ConfigError(where + ": malformed section header " + in_quotes(s));
      section = trim(s.substr(1, s.size() - 2));
      if (section.empty()) throw ConfigError(where + ": empty section name");
      if (!is_name(section)) throw ConfigError(where + ": section name " + in_quotes(section) + kNameRule);
      if (!syntax.repeated_sections && ini.data_.count(section))
        throw ConfigError(where + ": duplicate section [" + section + "] (first at " + ini.where(section) + ")");
      ini.put(section, "", {}, where);
      continue;
    }
    const auto eq = s.find('=');
    if (eq == std::string::npos)
      throw ConfigError(where + ": expected 'key = value', found " + in_quotes(s));
    if (section.empty()) throw ConfigError(where + ": key outside any [section]");
    const std::string key = trim(s.substr(0, eq));
    const std::string value = trim(s.substr(eq + 1));
    if (key.empty()) throw ConfigError(where + ": empty key");
    if (!is_name(key, syntax.dotted_keys))
      throw ConfigError(where + ": [" + section + "] key " + in_quotes(key) + (syntax.dotted_keys ? kDottedNameRule : kNameRule));
    const IniValue* first = ini.peek(section, key);
    if (first)
      throw ConfigError(where + ": [" + section + "] " + key + ": duplicate key (first at " + first->origin + ")");
    ini.put(section, key, IniValue{value, where, false}, where);
  }
  return ini;
}

void Ini::put(const std::string& section, const std::string& key, IniValue value, const std::string& section_origin) {
  if (section_origin_.emplace(section, section_origin).second) section_order_.push_back(section);
  auto& sec = data_[section];
  if (key.empty()) return;  // a section's header
  if (!sec.count(key)) key_order_[section].push_back(key);
  sec[key] = std::move(value);
}

void Ini::set(const std::string& assignment) {
  const std::string origin = "--set " + excerpt(assignment);
  if (const std::string why = bad_bytes(assignment); !why.empty()) throw ConfigError(origin + ": " + why);
  const auto eq = assignment.find('=');
  const auto dot = assignment.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot > eq)
    throw ConfigError(origin + ": expected section.key=value");
  const std::string section = trim(assignment.substr(0, dot));
  const std::string key = trim(assignment.substr(dot + 1, eq - dot - 1));
  const std::string value = trim(assignment.substr(eq + 1));
  if (!is_name(section) || !is_name(key))
    throw ConfigError(origin + ": expected section.key=value (names of letters, digits and _, at most 64)");
  put(section, key, IniValue{value, origin, false}, origin);
}

const IniValue* Ini::peek(const std::string& section, const std::string& key) const {
  auto it = data_.find(section);
  if (it == data_.end()) return nullptr;
  auto jt = it->second.find(key);
  return jt == it->second.end() ? nullptr : &jt->second;
}

std::vector<std::string> Ini::keys(const std::string& section) const {
  auto it = key_order_.find(section);
  return it == key_order_.end() ? std::vector<std::string>{} : it->second;
}

bool Ini::has(const std::string& section, const std::string& key) const {
  asked_[section].insert(key);
  auto it = data_.find(section);
  return it != data_.end() && it->second.count(key);
}

IniValue* Ini::find(const std::string& section, const std::string& key) {
  asked_[section].insert(key);
  auto it = data_.find(section);
  if (it == data_.end()) return nullptr;
  auto jt = it->second.find(key);
  if (jt == it->second.end()) return nullptr;
  jt->second.used = true;
  return &jt->second;
}

IniValue& Ini::get(const std::string& section, const std::string& key) {
  if (IniValue* v = find(section, key)) return *v;
  // A misspelling of this key is the likelier error: name it.
  if (auto it = data_.find(section); it != data_.end())
    for (const auto& [other, v] : it->second)
      if (!v.used && closest_asked(section, other) == key)
        throw ConfigError(v.origin + ": [" + section + "] " + other + ": unknown key; did you mean " + key + "?");
  throw ConfigError(where(section) + ": [" + section + "] " + key + ": missing required key");
}

std::string Ini::where(const std::string& section) const {
  auto it = section_origin_.find(section);
  return it == section_origin_.end() ? name_ : it->second;
}

void Ini::reject_unused(const std::set<std::string>& known) const {
  for (const auto& [section, keys] : data_) {
    if (!known.count(section))
      throw ConfigError(where(section) + ": [" + section + "]: unknown section");
  }
  for (const auto& [section, keys] : data_)
    for (const auto& [key, v] : keys)
      if (!v.used) {
        const std::string like = closest_asked(section, key);
        throw ConfigError(v.origin + ": [" + section + "] " + key + ": unknown key" +
                          (like.empty() ? "" : "; did you mean " + like + "?"));
      }
}

void Ini::check_asked_within(const KeyTable& table) const {
  for (const auto& [section, keys] : asked_)
    for (const auto& key : keys) {
      auto it = table.find(section);
      if (it == table.end() || !it->second.count(key))
        throw std::logic_error("internal: the reader asked for [" + section + "] " + key +
                               ", which its key table lacks");
    }
}

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Levenshtein distance, capped: stops counting past `cap`.
size_t edit_distance(const std::string& a, const std::string& b, size_t cap) {
  if (a.size() > b.size() + cap || b.size() > a.size() + cap) return cap + 1;
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string Ini::closest_asked(const std::string& section, const std::string& key) const {
  auto it = asked_.find(section);
  if (it == asked_.end()) return "";
  std::string best;
  size_t best_d = 3;
  for (const std::string& k : it->second) {
    if (k == key) continue;
    const size_t d = lower(k) == lower(key) ? 0 : edit_distance(k, key, 2);
    if (d < best_d) {
      best_d = d;
      best = k;
    }
  }
  return best;
}

}  // namespace marsim
