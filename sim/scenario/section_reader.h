// Typed reading of one INI section: numbers with ranges, choices, on/off
// flags and comma lists, each error naming the file, line and key
// ("file:line: [section] key: what"). A value that is not asked for stays
// unused, and Ini::reject_unused reports it.
#pragma once

#include <cmath>
#include <initializer_list>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sim/scenario/ini.h"

namespace marsim {

// lo <= x <= hi, or lo < x <= hi when strict_lo. The error says "must be
// in [lo, hi]" (or "(lo, hi]"), then `why` in parentheses when given.
struct Range {
  double lo = -HUGE_VAL, hi = HUGE_VAL;
  bool strict_lo = false;
  const char* why = nullptr;
};

class SectionReader {
 public:
  SectionReader(Ini& ini, std::string section) : ini_(ini), section_(std::move(section)) {}

  const std::string& section() const { return section_; }
  bool has(const std::string& key) const { return ini_.has(section_, key); }
  IniValue* raw(const std::string& key) { return ini_.find(section_, key); }
  IniValue& raw_required(const std::string& key) { return ini_.get(section_, key); }

  // A number: required, with a default, or optional; checked against r.
  double required(const std::string& key, const Range& r = {});
  double number(const std::string& key, double def, const Range& r = {});
  std::optional<double> maybe(const std::string& key, const Range& r = {});
  // A whole number in [lo, hi].
  int whole(const std::string& key, int def, int lo, int hi);
  bool flag(const std::string& key, bool def);
  // One of the named choices ("'x' is not a, b or c" otherwise).
  template <class E>
  E choice(const std::string& key, E def, std::initializer_list<std::pair<const char*, E>> choices) {
    IniValue* v = raw(key);
    if (!v) return def;
    for (const auto& c : choices)
      if (v->text == c.first) return c.second;
    std::vector<std::string> names;
    for (const auto& c : choices) names.emplace_back(c.first);
    fail(*v, key, in_quotes(v->text) + " is not " + one_of(names));
  }
  // One of the names, as written ("'x' is not a, b or c" otherwise).
  template <class Names, class NameOf>
  std::string name_of(const std::string& key, const std::string& def, const Names& names, NameOf name) {
    IniValue* v = raw(key);
    if (!v) return def;
    std::vector<std::string> all;
    for (const auto& n : names) {
      if (v->text == name(n)) return v->text;
      all.emplace_back(name(n));
    }
    fail(*v, key, in_quotes(v->text) + " is not " + one_of(all));
  }
  // "a, b, c": the items, trimmed; an empty item is an error.
  std::vector<std::string> list(const std::string& key);

  // Parses v's text (or `text`, part of it) as a finite number.
  double parse_number(const IniValue& v, const std::string& key, const std::string* text = nullptr) const;
  void check(double x, const std::string& key, const Range& r);
  [[noreturn]] void fail(const IniValue& v, const std::string& key, const std::string& what) const;
  // An error about key's value, or, when the key is absent, about the section.
  [[noreturn]] void bad(const std::string& key, const std::string& what);

  // "a or b", "a, b or c", "one of a, b, c, d".
  static std::string one_of(const std::vector<std::string>& names);

 private:
  Ini& ini_;
  std::string section_;
};

}  // namespace marsim
