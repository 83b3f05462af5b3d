// Whole text files and their lines, for tests (not installed; every test
// executable sees it, through the marsim_testing target).
#pragma once

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace marsim::test {

// The file's bytes; empty if it cannot be read.
inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// The text's lines, each with its '\n' (the last one without, if the text
// does not end in one): join(lines_of(t)) == t.
inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  for (size_t at = 0; at < text.size();) {
    const size_t nl = text.find('\n', at);
    const size_t end = nl == std::string::npos ? text.size() : nl + 1;
    out.push_back(text.substr(at, end - at));
    at = end;
  }
  return out;
}

inline std::string join(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l;
  return s;
}

}  // namespace marsim::test
