#include "sim/scenario/ini.h"

#include <algorithm>
#include <cctype>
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

}  // namespace

Ini Ini::parse_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open scenario file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_string(ss.str(), path);
}

Ini Ini::parse_string(const std::string& text, const std::string& name) {
  Ini ini;
  ini.name_ = name;
  std::stringstream ss(text);
  std::string line, section;
  int lineno = 0;
  while (std::getline(ss, line)) {
    ++lineno;
    const std::string where = name + ":" + std::to_string(lineno);
    // Comments: '#' or ';' to the end of the line.
    const auto hash = line.find_first_of("#;");
    std::string s = trim(hash == std::string::npos ? line : line.substr(0, hash));
    if (s.empty()) continue;
    if (s.front() == '[') {
      if (s.back() != ']') throw ConfigError(where + ": malformed section header '" + s + "'");
      section = trim(s.substr(1, s.size() - 2));
      if (section.empty()) throw ConfigError(where + ": empty section name");
      ini.data_[section];
      ini.section_origin_.emplace(section, where);
      continue;
    }
    const auto eq = s.find('=');
    if (eq == std::string::npos)
      throw ConfigError(where + ": expected 'key = value', found '" + s + "'");
    if (section.empty()) throw ConfigError(where + ": key outside any [section]");
    const std::string key = trim(s.substr(0, eq));
    const std::string value = trim(s.substr(eq + 1));
    if (key.empty()) throw ConfigError(where + ": empty key");
    auto& sec = ini.data_[section];
    if (sec.count(key))
      throw ConfigError(where + ": [" + section + "] " + key + ": duplicate key (first at " +
                        sec[key].origin + ")");
    sec[key] = IniValue{value, where, false};
  }
  return ini;
}

void Ini::set(const std::string& assignment) {
  const auto eq = assignment.find('=');
  const auto dot = assignment.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot > eq)
    throw ConfigError("--set " + assignment + ": expected section.key=value");
  const std::string section = trim(assignment.substr(0, dot));
  const std::string key = trim(assignment.substr(dot + 1, eq - dot - 1));
  const std::string value = trim(assignment.substr(eq + 1));
  if (section.empty() || key.empty())
    throw ConfigError("--set " + assignment + ": expected section.key=value");
  data_[section][key] = IniValue{value, "--set " + assignment, false};
  section_origin_.emplace(section, "--set " + assignment);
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
