#include "logger/trajectory/output_file.h"

#include <cerrno>
#include <cstring>
#include <utility>

namespace marsim::output {

void remove_result(const std::string& path) {
  for (const std::string& p : {path, path + ".part"}) {
    if (std::remove(p.c_str()) != 0 && errno != ENOENT)
      throw OutputError("cannot remove " + p + " (an earlier run's output): " + std::strerror(errno));
  }
}

void commit_part(const std::string& path) {
  if (std::rename((path + ".part").c_str(), path.c_str()) != 0)
    throw OutputError("cannot rename " + path + ".part to " + path + ": " + std::strerror(errno));
}

OutputFile::OutputFile(std::string path) : path_(std::move(path)) {
  remove_result(path_);
  f_ = std::fopen(part_path().c_str(), "w");
  if (!f_) fail("cannot create", errno);
}

OutputFile::~OutputFile() {
  if (f_) std::fclose(f_);
  if (!committed_ && !keep_partial_) std::remove(part_path().c_str());
}

void OutputFile::fail(const char* what, int err) const {
  throw OutputError(std::string(what) + " " + part_path() + " (for " + path_ + "): " +
                    (err ? std::strerror(err) : "write error"));
}

void OutputFile::write(const std::string& bytes) {
  if (bytes.empty()) return;
  errno = 0;
  if (std::fwrite(bytes.data(), 1, bytes.size(), f_) != bytes.size()) fail("short write to", errno);
}

void OutputFile::flush() {
  errno = 0;
  if (std::fflush(f_) != 0) fail("cannot write", errno);
  if (std::ferror(f_)) fail("cannot write", errno);
}

void OutputFile::close() {
  if (!f_) return;
  flush();
  std::FILE* f = f_;
  f_ = nullptr;
  errno = 0;
  if (std::fclose(f) != 0) fail("cannot close", errno);
}

void OutputFile::commit() {
  close();
  commit_part(path_);
  committed_ = true;
}

}  // namespace marsim::output
