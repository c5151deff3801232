// Where a command writes its result: the --out file, or standard output.
#pragma once

#include <fstream>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>

namespace eslam::cli {

class Output {
 public:
  explicit Output(const std::optional<std::string>& path) {
    if (!path) return;
    file_.open(*path);
    if (!file_) throw std::runtime_error("cannot write " + *path + ": check the folder exists");
    path_ = *path;
  }
  std::ostream& stream() { return path_.empty() ? std::cout : file_; }
  // Flushes and reports a failed write (a full disk) as an error.
  void close() {
    stream().flush();
    if (!stream()) throw std::runtime_error("write failed: " + (path_.empty() ? "stdout" : path_));
  }

 private:
  std::ofstream file_;
  std::string path_;
};

}  // namespace eslam::cli
