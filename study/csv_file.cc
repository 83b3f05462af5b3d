#include "study/csv_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace marsim::study {
namespace {

std::string sys_error(const std::string& path, const char* what) {
  return path + ": " + what + ": " + std::strerror(errno);
}

const char kWriteNew[] = "; write to a new file (or remove this one)";

}  // namespace

std::size_t CsvFile::check_resumed(const std::string& text, const FileHead& head) {
  auto refuse = [&](long line, const std::string& why) {
    throw ResumeRefused(path_ + ":" + std::to_string(line) + ": --resume: " + why + kWriteNew);
  };
  std::vector<std::string> comments;
  std::size_t pos = 0, keep = 0;  // keep: bytes of complete, checked lines
  long line = 0, rows = -1;       // rows: -1 until the header is read
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) break;  // truncated last line: dropped
    const std::string l = text.substr(pos, nl - pos);
    ++line;
    if (rows < 0 && !l.empty() && l[0] == '#') {
      comments.push_back(l);
    } else if (rows < 0) {
      const std::string changed = head.comments_differ ? head.comments_differ(comments)
                                  : comments == head.comments ? std::string()
                                                              : std::string("the '#' lines differ");
      if (!changed.empty()) refuse(1, changed);
      if (l != head.header)
        refuse(line, "the header is not this sweep's columns (another sweep file, or a changed one)");
      rows = 0;
    } else {
      const std::string bad = head.row_differs ? head.row_differs(rows, l)
                              : l.substr(0, l.find(',')) == std::to_string(rows)
                                  ? std::string()
                                  : "expected case " + std::to_string(rows) + ", found '" + l.substr(0, l.find(',')) + "'";
      if (!bad.empty()) refuse(line, bad);
      ++rows;
    }
    pos = nl + 1;
    keep = pos;
  }
  if (rows < 0) return 0;  // no header yet: written anew
  rows_present_ = rows;
  return keep;
}

CsvFile::CsvFile(const std::string& path, const FileHead& head, bool resume) : path_(path) {
  std::error_code ec;
  if (resume && std::filesystem::exists(path, ec)) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw IoError(sys_error(path, "cannot read for --resume"));
    std::stringstream ss;
    ss << in.rdbuf();
    const std::size_t keep = check_resumed(ss.str(), head);
    if (keep > 0) {
      std::filesystem::resize_file(path, keep, ec);
      if (ec) throw IoError(path + ": cannot drop the truncated last line: " + ec.message());
      f_ = std::fopen(path.c_str(), "ab");
      if (!f_) throw IoError(sys_error(path, "cannot append"));
      return;
    }
  }
  f_ = std::fopen(path.c_str(), "wb");
  if (!f_) throw IoError(sys_error(path, "cannot write"));
  for (const std::string& c : head.comments) write_row(c);
  write_row(head.header);
  rows_present_ = 0;
}

CsvFile::~CsvFile() {
  if (f_) std::fclose(f_);
}

void CsvFile::write_row(const std::string& row) {
  if (std::fwrite(row.data(), 1, row.size(), f_) != row.size() || std::fputc('\n', f_) == EOF ||
      std::fflush(f_) != 0)
    throw IoError(sys_error(path_, "write failed"));
}

void CsvFile::close() {
  if (!f_) return;
  const int rc = std::fclose(f_);
  f_ = nullptr;
  if (rc != 0) throw IoError(sys_error(path_, "close failed"));
}

}  // namespace marsim::study
