// A small INI reader that remembers where every value came from, so that
// every error names the file, the line and the key.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace marsim {

struct ConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Text from the input as an error message shows it: at most ~80 bytes
// (cut at a character boundary, "..." added), so a huge line is not echoed
// back whole.
std::string excerpt(const std::string& text);
// The same in single quotes: 'text'.
std::string in_quotes(const std::string& text);

// The bytes of a file, or nullopt when it cannot be opened.
std::optional<std::string> read_file_bytes(const std::string& path);

struct IniValue {
  std::string text;
  std::string origin;  // "file:line" or "--set"
  bool used = false;
};

// Every key a reader accepts, by section: its whole vocabulary (the flight's
// in scenario.h, the workshop's in workshop.h; docs/scenarios.md is checked
// against them both ways by scenario_docs_test).
using KeyTable = std::map<std::string, std::set<std::string>>;

// What a file may hold beyond a scenario's syntax (a sweep file's keys are
// scenario keys, "section.key", and each of its sections comes once).
struct IniSyntax {
  bool dotted_keys = false;        // a key may hold '.' between its names
  bool repeated_sections = true;   // a second [x] header adds to [x]; false: an error naming both lines
};

class Ini {
 public:
  // Throws ConfigError for a malformed line, a duplicate key, a control
  // byte (NUL included; a tab and a line's final CR are fine), text that
  // is not UTF-8, and a section or key name that is not letters, digits and _.
  static Ini parse_file(const std::string& path);
  static Ini parse_string(const std::string& text, const std::string& name, const IniSyntax& syntax = {});

  // Applies "section.key=value"; the key must name a known section.
  void set(const std::string& assignment);

  bool has(const std::string& section, const std::string& key) const;
  // The value, marked as used; throws if missing.
  IniValue& get(const std::string& section, const std::string& key);
  IniValue* find(const std::string& section, const std::string& key);
  // The value as it stands, neither marked as used nor recorded as asked
  // for; nullptr when missing.
  const IniValue* peek(const std::string& section, const std::string& key) const;
  // The sections, and a section's keys, in the order the text (then set())
  // first gave them.
  const std::vector<std::string>& sections() const { return section_order_; }
  std::vector<std::string> keys(const std::string& section) const;
  bool has_section(const std::string& section) const { return data_.count(section) > 0; }
  std::string where(const std::string& section) const;
  const std::string& name() const { return name_; }

  // Throws for a section not in `known` and for any key no getter asked
  // for, suggesting the asked-for key it is most like ("did you mean").
  void reject_unused(const std::set<std::string>& known) const;
  // Throws std::logic_error for a key a getter asked for that `table`
  // lacks: a reader that asks outside its own table is a bug, not bad input.
  void check_asked_within(const KeyTable& table) const;

 private:
  std::string name_;
  std::map<std::string, std::map<std::string, IniValue>> data_;
  std::map<std::string, std::string> section_origin_;
  std::vector<std::string> section_order_;
  std::map<std::string, std::vector<std::string>> key_order_;
  // Records a value of a new or an old key, its section and their order.
  void put(const std::string& section, const std::string& key, IniValue value, const std::string& section_origin);
  // The keys asked for, by section: what a misspelt key may have meant.
  mutable std::map<std::string, std::set<std::string>> asked_;
  // The asked-for key of `section` most like `key` (case aside, or at most
  // two edits away), or "".
  std::string closest_asked(const std::string& section, const std::string& key) const;
};

}  // namespace marsim
