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

}  // namespace

CsvFile::CsvFile(const std::string& path, const std::string& header, bool resume) : path_(path) {
  std::error_code ec;
  if (resume && std::filesystem::exists(path, ec)) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw IoError(sys_error(path, "cannot read for --resume"));
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    std::size_t pos = 0, keep = 0;  // keep: bytes of complete, checked lines
    long line = 0;
    while (pos < text.size()) {
      const std::size_t nl = text.find('\n', pos);
      if (nl == std::string::npos) break;  // truncated last line: dropped
      const std::string l = text.substr(pos, nl - pos);
      if (line == 0) {
        if (l != header)
          throw std::runtime_error(path + ":1: --resume: the header is not this sweep's (another sweep file, or a "
                                   "changed one); write to a new file");
      } else {
        const std::string first = l.substr(0, l.find(','));
        if (first != std::to_string(line - 1))
          throw std::runtime_error(path + ":" + std::to_string(line + 1) + ": --resume: expected case " +
                                   std::to_string(line - 1) + ", found '" + first + "'");
      }
      ++line;
      pos = nl + 1;
      keep = pos;
    }
    if (line > 0) {
      std::filesystem::resize_file(path, keep, ec);
      if (ec) throw IoError(path + ": cannot drop the truncated last line: " + ec.message());
      f_ = std::fopen(path.c_str(), "ab");
      if (!f_) throw IoError(sys_error(path, "cannot append"));
      rows_present_ = line - 1;
      return;
    }
  }
  f_ = std::fopen(path.c_str(), "wb");
  if (!f_) throw IoError(sys_error(path, "cannot write"));
  write_row(header);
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
