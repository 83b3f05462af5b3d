// The sweep's result file: a header (units in the names), then one row per
// case in case order, each flushed as written. Resuming reads the rows
// already there and continues after the last complete one.
#pragma once

#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace marsim::study {

// An output that could not be written completely (exit code 5).
struct IoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class CsvFile {
 public:
  // Creates (or, with resume, continues) the file at `path` with `header`.
  // Resume: the header must match; rows must be cases 0, 1, ... in order
  // (as this class writes them); a last line without its newline (the run
  // was killed while writing it) is dropped, and the case run again.
  // Throws IoError, or std::runtime_error for a file that is not this
  // sweep's.
  CsvFile(const std::string& path, const std::string& header, bool resume);
  ~CsvFile();
  CsvFile(const CsvFile&) = delete;
  CsvFile& operator=(const CsvFile&) = delete;

  long rows_present() const { return rows_present_; }  // the first case still to run
  void write_row(const std::string& row);  // throws IoError
  void close();                            // throws IoError

 private:
  std::string path_;
  std::FILE* f_ = nullptr;
  long rows_present_ = 0;
};

}  // namespace marsim::study
