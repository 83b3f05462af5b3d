// The sweep's result file: '#' lines recording its inputs, a header (units
// in the names), then one row per case in case order, each flushed as
// written. Resuming checks what is there and continues after the last
// complete row.
#pragma once

#include <cstdio>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace marsim::study {

// An output that could not be written completely (exit code 5).
struct IoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A file --resume may not continue: another sweep's, made from other
// inputs, or with a row the sweep would not have written (exit code 2).
// The message names the file and line.
struct ResumeRefused : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// What a result file starts with, and what --resume keeps of one.
struct FileHead {
  std::vector<std::string> comments;  // lines before the header, each starting with '#'
  std::string header;
  // Why the file's '#' lines are not `comments` ("" when --resume may go
  // on); unset: they must be equal.
  std::function<std::string(const std::vector<std::string>& file_comments)> comments_differ;
  // Why `row` cannot be case `index` ("" when it can); unset: its first
  // field must be the index.
  std::function<std::string(long index, const std::string& row)> row_differs;
};

class CsvFile {
 public:
  // Creates (or, with resume, continues) the file at `path`. Resume: the
  // '#' lines and the header must be the head's, every row case 0, 1, ...
  // in order, each accepted by head.row_differs; a last line without its
  // newline (the run was killed while writing it) is dropped, and the case
  // run again. Throws IoError, or ResumeRefused naming the line.
  CsvFile(const std::string& path, const FileHead& head, bool resume);
  CsvFile(const std::string& path, const std::string& header, bool resume)
      : CsvFile(path, FileHead{{}, header, nullptr, nullptr}, resume) {}
  ~CsvFile();
  CsvFile(const CsvFile&) = delete;
  CsvFile& operator=(const CsvFile&) = delete;

  long rows_present() const { return rows_present_; }  // the first case still to run
  void write_row(const std::string& row);  // throws IoError
  void close();                            // throws IoError

 private:
  // Resume: checks the text against the head; returns the bytes to keep
  // (complete, checked lines) and sets rows_present_.
  std::size_t check_resumed(const std::string& text, const FileHead& head);

  std::string path_;
  std::FILE* f_ = nullptr;
  long rows_present_ = 0;
};

}  // namespace marsim::study
