#include "support/temp_dir.h"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <system_error>

namespace eslam::test {

namespace fs = std::filesystem;

namespace {

// The next number for a TempDir of this process.
int next_number() {
  static std::atomic<int> count{0};
  return count++;
}

}  // namespace

TempDir::TempDir(const std::string& tag)
    : path_(fs::temp_directory_path() / ("eslam_test_" + tag + "_" + std::to_string(::getpid()) +
                                         "_" + std::to_string(next_number()))) {
  fs::remove_all(path_);
  fs::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;  // a destructor must not throw; a leftover folder is harmless
  fs::remove_all(path_, ec);
}

std::string TempDir::file(const std::string& name) const { return (path_ / name).string(); }

std::string TempDir::write(const std::string& name, const std::string& bytes) const {
  const std::string p = file(name);
  std::ofstream(p, std::ios::binary) << bytes;
  return p;
}

}  // namespace eslam::test
