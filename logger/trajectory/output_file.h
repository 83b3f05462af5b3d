// An output file written under a temporary name (PATH.part) and renamed to
// PATH only when it is complete: PATH then always holds a whole result,
// never a cut one or an earlier run's. Every write is checked; a failed or
// short write (full disk, permissions) throws OutputError naming the file.
#pragma once

#include <cstdio>
#include <stdexcept>
#include <string>

namespace marsim::output {

struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class OutputFile {
 public:
  // Removes an earlier PATH (a result of another run) and opens PATH.part.
  explicit OutputFile(std::string path);
  ~OutputFile();  // not committed: PATH.part is removed (keep_partial: kept)
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  std::FILE* get() const { return f_; }
  const std::string& path() const { return path_; }
  std::string part_path() const { return path_ + ".part"; }

  void write(const std::string& bytes);  // checked
  void flush();                          // checked: throws on any earlier failed write too
  void close();                          // flush, fclose (checked); PATH.part stays
  void commit();                         // close, then rename PATH.part to PATH
  void keep_partial() { keep_partial_ = true; }

 private:
  [[noreturn]] void fail(const char* what, int err) const;
  std::string path_;
  std::FILE* f_ = nullptr;
  bool committed_ = false, keep_partial_ = false;
};

// Renames PATH.part to PATH (for files another writer closed); throws on failure.
void commit_part(const std::string& path);
// Removes PATH and PATH.part if present (an earlier run's result); throws on failure.
void remove_result(const std::string& path);

}  // namespace marsim::output
