// A FILE* that is closed on every path and whose write errors become
// exceptions (a full disk must not leave a silently truncated mesh). Shared
// by the writers.
#pragma once

#include <nicemesh/nicemesh.hpp>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

namespace nicemesh::io {

class OutputFile {
 public:
  explicit OutputFile(const std::string& path) : path_(path), file_(std::fopen(path.c_str(), "wb")) {
    if (file_ == nullptr) throw Error("cannot open '" + path + "' for writing: " + std::strerror(errno));
  }
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile() {
    if (file_ != nullptr) std::fclose(file_);
  }
  std::FILE* get() const { return file_; }
  void close() {
    const bool failed = std::ferror(file_) != 0;
    const int rc = std::fclose(file_);
    file_ = nullptr;
    if (failed || rc != 0) throw Error("error writing '" + path_ + "': " + std::strerror(errno));
  }

 private:
  std::string path_;
  std::FILE* file_;
};

}  // namespace nicemesh::io
